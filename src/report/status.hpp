// Whether a report holds up against the claims its study states: one check per paper onset (against
// paper.onset_tolerance), one for the onset delay (paper.delay_tolerance) and one per stated regime
// (reproduced or not). A check the study lists in [[paper.expected_failures]] that fails is an expected
// failure; one that passes is an unexpected pass ("fixed: remove it from expected_failures"), which fails the
// report like a strict xfail. `whirl report --check` exits 3 when the overall status is fail; summary.json,
// summary.md and junit.xml carry every check with its numbers.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "report/comparison.hpp"
#include "report/status_report.hpp"
#include "study/study.hpp"

namespace whirl {

// The version of summary.json's layout; raised when a key changes meaning or moves (not when one is added).
inline constexpr int summary_schema_version = 1;

// A difference is within a tolerance T when |difference| ≤ T·(1 + tolerance_slack): a difference equal to T
// passes (inclusive), and so does one that is T as printed but not in its last binary digits (0.4353 − 0.4253
// is 0.010000000000000009). The claims' checks and `whirl diff` both judge by it (docs/interfaces.md).
inline constexpr double tolerance_slack = 1e-9;
bool within_tolerance(double difference, double tolerance);

StatusReport assess_claims(const Study& study, const Comparison& comparison);

// The status as the page and the handout open with it (summary.md's first line in other words):
// word "pass" | "fail" | "not compared"; counts "4 passed, 5 failed as expected"; reason one sentence: the first
// failing check (or unexpected pass) with its numbers, else what the expected failures are, else that every
// check holds. `css` is the badge class of the word ("reproduced", "not-found", "beyond").
struct StatusLine {
  std::string word, counts, reason, css;
};
StatusLine status_line(const StatusReport& report);

// summary.json's "status": {"overall", "onset_tolerance", "delay_tolerance", "counts", "checks": [...]}.
nlohmann::json status_json(const StatusReport& report);

// The id a regime claim's check carries (also used by `whirl diff` to pair claims of two reports):
// "regime.pd.period-2.0.420-0.460". The second form takes the parts as a summary.json lists them.
std::string regime_check_id(const PaperInterval& claim);
std::string regime_check_id(const std::string& controller, const std::string& cls, double from, double to);

}  // namespace whirl
