// What the report says about its run-ups, coast-downs and drop (docs/interfaces.md, "Run-up, coast-down and
// drop"): per ramp whether it passes or strikes and where, the largest radius, the time in contact, the largest
// contact force and whether it left its branch (against the report's own sweep in the ramp's direction); per
// controller and direction the critical rate the rates run bracket; the drop's outcome. Each sentence is made
// once here and read by the findings, the page, the handout and summary.json.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pipeline/runs.hpp"
#include "render/pdf_document.hpp"

namespace whirl {

// How one ramp ended, for the critical rate: it struck the stator (or its start already did), it got through
// following its steady branch, or it got through off the branch (on inertia). Unresolved ramps count as none.
enum class RampFate { strikes, follows, inertia, through, unresolved };  // through: no sweep to compare with
const char* to_string(RampFate fate);  // "strikes", "follows the branch", "through on inertia", "through", "unresolved"

struct RampRow {
  std::string controller, label;
  std::string direction;  // "run-up" or "coast-down"
  RampOutcome ramp;       // with its branch comparison against the report's sweep (when it has that direction)
  bool compared = false;  // the report has a sweep in the ramp's direction to compare with
  RampFate fate = RampFate::unresolved;
};

// The rates of one controller and direction, sorted, and what they bracket.
struct CriticalRate {
  std::string controller, label, direction;
  double from = 0.0, to = 0.0;            // the ramps' speed range (the widest of the tables)
  std::vector<double> rates;              // ascending
  std::vector<RampFate> fates;            // per rate
  std::vector<double> all_strike_omegas;  // per rate: Ω* of its strike (NaN: none, or struck at the start)
  std::vector<double> strike_omegas;      // those of the striking rates, in rate order
  // The bracket: the fastest striking rate below the slowest rate that gets through above every strike (the
  // rotor gets through on inertia from `through_from`), and the slowest striking rate above the fastest rate
  // that follows the branch below every strike (`follows_to`). NaN where the rates show no such bracket.
  double strikes_to = 0.0, through_from = 0.0;  // NaN when absent
  double follows_to = 0.0, strikes_from = 0.0;  // NaN when absent
  bool monotone = true;                         // strikes form one contiguous run of rates
  std::string sentence;                         // the statement, made once
  std::string clause;  // its short form for the findings: "PD strikes at … (critical rate …)"
};

struct DropReport {
  std::string controller, label;
  double W = 0.0;  // the gravity it ran under
  bool W_from_drop = false;
  DropOutcome outcome;
  std::string sentence;
};

struct TransientReport {
  std::optional<PhysicalUnits> units;
  std::vector<RampRow> ramps;  // table order, rate order within a table
  std::vector<CriticalRate> critical;
  std::optional<DropReport> drop;
  std::string finding;       // the run-up finding: every controller's clause in one sentence (empty: no ramps)
  std::string finding_lead;  // its short form for the first screen: the run-ups' critical rates (empty: none bracketed)
  bool empty() const { return ramps.empty() && !drop; }
};

TransientReport transient_report(const Study& study, const StudyResults& results);

// Sorts c's rates (with their fates and strike speeds) and fills the bracket and `monotone` from them.
void bracket_rates(CriticalRate& c);
// The critical-rate sentence for a filled CriticalRate (everything but `sentence`), exposed for tests.
std::string critical_rate_sentence(const CriticalRate& c, const std::optional<PhysicalUnits>& units);
std::string critical_rate_clause(const CriticalRate& c, const std::optional<PhysicalUnits>& units);

// The page's "transients" context (templates/partials/transients.mustache), summary.json's "transients" object and
// the handout's front-sheet block.
nlohmann::json transient_context(const TransientReport& report);
nlohmann::json transient_summary(const TransientReport& report);
std::optional<SheetBlock> transient_sheet_block(const TransientReport& report);

}  // namespace whirl
