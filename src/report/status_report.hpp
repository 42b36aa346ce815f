// The checks of a report against the claims its study states, as plain data (report/status.hpp computes them):
// the comparison carries one StatusReport, which every output that states a status reads.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace whirl {

enum class CheckStatus { pass, fail, not_compared, expected_fail, unexpected_pass };
// "pass", "fail", "not-compared", "expected-fail", "unexpected-pass"
const char* to_string(CheckStatus status);

enum class CheckKind { onset, delay, regime };
const char* to_string(CheckKind kind);  // "onset", "delay", "regime"

struct Check {     // filled by assess_claims(), one per claim the study states
  std::string id;  // stable across runs: "onset.pd", "delay", "regime.pd.period-2.0.42-0.46"
  CheckKind kind = CheckKind::onset;
  std::string name;  // for people: "PD onset within 0.01 of the paper's 0.42"
  CheckStatus status = CheckStatus::not_compared;
  std::optional<double> ours, paper, difference, tolerance;  // onset and delay checks
  std::string detail;           // the numbers in words, e.g. "ours 0.4410, paper 0.42, difference +0.0210"
  std::string expected_reason;  // the study's reason when it lists this check in expected_failures
};

struct StatusReport {  // filled by assess_claims()
  // fail if any check fails or passes unexpectedly, else pass if any passes or fails as expected
  CheckStatus overall = CheckStatus::not_compared;
  double onset_tolerance = 0.0, delay_tolerance = 0.0;
  std::vector<Check> checks;  // onsets (study order), delay, regimes (file order)
  int count(CheckStatus status) const;
};

}  // namespace whirl
