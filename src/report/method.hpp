// The report's Method section: what was computed and how, with the settings and tolerances the run used,
// as plain rows built from the very settings structs the analysis is given. docs/numerics.md carries the
// same rows for reports/paper.toml, and tests/report/method_test.cpp fails if the two differ: one set of
// facts for the page and the documentation.
#pragma once

#include <string>
#include <vector>

#include "study/study.hpp"

namespace whirl {

struct MethodFact {
  std::string id;       // stable key, e.g. "settle_tol": the row's name in docs/numerics.md
  std::string stage;    // "integration", "section", "classification", …: the page groups rows by it
  std::string setting;  // what it is, for people
  std::string value;    // the value as printed, with its unit or study key where it has one
};

// In page order. Every value comes from the settings the report's runs use (study/run_settings.hpp).
std::vector<MethodFact> method_facts(const Study& study);

// A tolerance for people: "1e-9", "2.5e-4", "0.01", "0.2", "60" (12 significant digits; below 0.001 as m·1eN).
std::string tolerance_text(double value);

}  // namespace whirl
