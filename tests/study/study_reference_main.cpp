// Prints the study-key reference generated from the schema (scripts/update-study-reference writes it to
// docs/study.md).
#include <iostream>

#include "study/study_reference.hpp"

int main() { std::cout << whirl::study_reference_markdown(); }
