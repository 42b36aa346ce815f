// The study-key reference, docs/study.md, generated from the schema (study/study_schema.hpp): one table per
// study table, then the numeric command-line options. tests/study/study_reference_test.cpp fails when
// docs/study.md differs; scripts/update-study-reference rewrites it.
#pragma once

#include <string>

namespace whirl {

std::string study_reference_markdown();

}  // namespace whirl
