#include "report/status.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "base/number_text.hpp"

namespace whirl {

const char* to_string(CheckStatus status) {
  switch (status) {
    case CheckStatus::pass: return "pass";
    case CheckStatus::fail: return "fail";
    case CheckStatus::not_compared: return "not-compared";
    case CheckStatus::expected_fail: return "expected-fail";
    case CheckStatus::unexpected_pass: return "unexpected-pass";
  }
  return "not-compared";
}

const char* to_string(CheckKind kind) {
  switch (kind) {
    case CheckKind::onset: return "onset";
    case CheckKind::delay: return "delay";
    case CheckKind::regime: return "regime";
  }
  return "onset";
}

int StatusReport::count(CheckStatus status) const {
  int n = 0;
  for (const Check& c : checks) n += c.status == status;
  return n;
}

std::string regime_check_id(const std::string& controller, const std::string& cls, double from, double to) {
  return regime_claim_id(controller, cls, from, to);
}

std::string regime_check_id(const PaperInterval& claim) {
  return regime_check_id(claim.controller, claim.cls.label(), claim.from, claim.to);
}

bool within_tolerance(double difference, double tolerance) {
  return std::abs(difference) <= tolerance * (1.0 + tolerance_slack);
}

namespace {

// Ours against the paper's within a tolerance; no value of ours (nothing happened in the sweep) fails.
Check tolerance_check(std::string id, CheckKind kind, std::string name, std::optional<double> ours, double paper,
                      double tolerance, const std::string& missing) {
  Check c;
  c.id = std::move(id);
  c.kind = kind;
  c.name = std::move(name);
  c.ours = ours;
  c.paper = paper;
  c.tolerance = tolerance;
  if (!ours) {
    c.status = CheckStatus::fail;
    c.detail = missing + "; the paper states " + fixed(paper, 4) + ", tolerance " + fixed(tolerance, 4);
    return c;
  }
  c.difference = *ours - paper;
  c.status = within_tolerance(*c.difference, tolerance) ? CheckStatus::pass : CheckStatus::fail;
  c.detail = "ours " + fixed(*ours, 4) + ", paper " + fixed(paper, 4) + ", difference " +
             signed_fixed(*c.difference, 4) + (c.status == CheckStatus::pass ? " within" : " beyond") +
             " the tolerance " + fixed(tolerance, 4);
  return c;
}

}  // namespace

StatusReport assess_claims(const Study& study, const Comparison& comparison) {
  StatusReport report;
  report.onset_tolerance = study.paper.onset_tolerance;
  report.delay_tolerance = study.paper.delay_tolerance;
  for (const OnsetComparison& o : comparison.onsets) {
    if (!o.paper) continue;
    const std::optional<double> ours = o.ours();
    report.checks.push_back(tolerance_check(
        "onset." + o.controller, CheckKind::onset,
        o.label + " onset within " + fixed(report.onset_tolerance, 4) + " of the paper's " + fixed(*o.paper, 2), ours,
        *o.paper, report.onset_tolerance, "ours: synchronous over the whole sweep"));
  }
  if (comparison.paper_delay) {
    report.checks.push_back(tolerance_check(
        "delay", CheckKind::delay,
        "onset delay within " + fixed(report.delay_tolerance, 4) + " of the paper's " +
            fixed(*comparison.paper_delay, 2),
        comparison.delay, *comparison.paper_delay, report.delay_tolerance,
        comparison.baseline.empty()
            ? "ours: no PD and TVS controller with paper onsets to measure it between"
            : "ours: not measurable (" + comparison.baseline + " or " + comparison.modulated + " has no onset)"));
  }
  for (const ClaimVerdict& v : comparison.claims) {
    Check c;
    c.id = regime_check_id(v.claim);
    c.kind = CheckKind::regime;
    c.name = v.label + " " + v.claim.cls.label() + " for " + fixed(v.claim.from, 2) + " < Ω < " + fixed(v.claim.to, 2) +
             (v.claim.source.empty() ? "" : " (" + v.claim.source + ")");
    c.status = v.speeds == 0                      ? CheckStatus::not_compared
               : v.verdict == Verdict::reproduced ? CheckStatus::pass
                                                  : CheckStatus::fail;
    c.detail = to_string(v.verdict) + std::string(": ") + fixed(100.0 * v.fraction, 0) + "% of " +
               std::to_string(v.speeds) + " sweep speeds in the range are " + v.claim.cls.label() +
               " (found: " + v.found + ")";
    if (v.speeds == 0) c.detail = "not compared: " + v.found;
    report.checks.push_back(std::move(c));
  }
  for (Check& c : report.checks)
    for (const ExpectedFailure& e : study.paper.expected_failures) {
      if (e.id != c.id) continue;
      c.expected_reason = e.reason;
      if (c.status == CheckStatus::fail) {
        c.status = CheckStatus::expected_fail;
      } else if (c.status == CheckStatus::pass) {
        c.status = CheckStatus::unexpected_pass;
        c.detail = "fixed: remove it from expected_failures (" + c.detail + ")";
      }
    }
  const bool failed = report.count(CheckStatus::fail) + report.count(CheckStatus::unexpected_pass) > 0;
  report.overall = failed ? CheckStatus::fail
                   : report.count(CheckStatus::pass) + report.count(CheckStatus::expected_fail) > 0
                       ? CheckStatus::pass
                       : CheckStatus::not_compared;
  return report;
}

StatusLine status_line(const StatusReport& report) {
  StatusLine line;
  line.word = report.overall == CheckStatus::not_compared ? "not compared" : to_string(report.overall);
  line.css = report.overall == CheckStatus::pass   ? "reproduced"
             : report.overall == CheckStatus::fail ? "not-found"
                                                   : "beyond";
  const auto part = [&](CheckStatus status, const std::string& words) {
    const int n = report.count(status);
    if (n > 0) line.counts += (line.counts.empty() ? "" : ", ") + std::to_string(n) + " " + words;
  };
  part(CheckStatus::pass, "passed");
  part(CheckStatus::fail, "failed");
  part(CheckStatus::expected_fail, "failed as expected");
  part(CheckStatus::unexpected_pass, "expected to fail but passed");
  part(CheckStatus::not_compared, "not compared");
  if (line.counts.empty()) line.counts = "no checks";
  for (const CheckStatus status : {CheckStatus::fail, CheckStatus::unexpected_pass})
    for (const Check& c : report.checks)
      if (c.status == status && line.reason.empty())
        line.reason =
            (status == CheckStatus::fail ? "Failed: " : "Passed unexpectedly: ") + c.name + " — " + c.detail + ".";
  if (line.reason.empty()) {
    std::vector<std::string> expected;
    for (const Check& c : report.checks)
      if (c.status == CheckStatus::expected_fail) expected.push_back(c.name);
    if (!expected.empty())
      line.reason = expected.size() == 1
                        ? "The one failure is one the study expects, with its reason (Expected failures, below)."
                        : "The " + std::to_string(expected.size()) +
                              " failures are those the study expects, with its reasons (Expected failures, below).";
    else if (report.overall == CheckStatus::pass)
      line.reason = "Every onset, the delay and every stated regime agree with the paper within the tolerances.";
    else
      line.reason = "The study states no paper values to check against.";
  }
  return line;
}

nlohmann::json status_json(const StatusReport& report) {
  const auto number = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); };
  nlohmann::json checks = nlohmann::json::array();
  for (const Check& c : report.checks)
    checks.push_back(
        {{"id", c.id},
         {"kind", to_string(c.kind)},
         {"name", c.name},
         {"status", to_string(c.status)},
         {"ours", number(c.ours)},
         {"paper", number(c.paper)},
         {"difference", number(c.difference)},
         {"tolerance", number(c.tolerance)},
         {"detail", c.detail},
         {"expected_failure", c.expected_reason.empty() ? nlohmann::json() : nlohmann::json(c.expected_reason)}});
  return {{"overall", to_string(report.overall)},
          {"onset_tolerance", report.onset_tolerance},
          {"delay_tolerance", report.delay_tolerance},
          {"counts",
           {{"pass", report.count(CheckStatus::pass)},
            {"fail", report.count(CheckStatus::fail)},
            {"not-compared", report.count(CheckStatus::not_compared)},
            {"expected-fail", report.count(CheckStatus::expected_fail)},
            {"unexpected-pass", report.count(CheckStatus::unexpected_pass)}}},
          {"checks", checks}};
}

}  // namespace whirl
