// The findings a report opens with: at most six, ranked, each one sentence with a status, every number
// computed from the run. First the facts as data (gather_facts), then the words, in one place
// (word_findings), so a test can feed known facts and read the sentences and the ranking.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/response_class.hpp"
#include "model/units.hpp"
#include "report/envelope.hpp"
#include "report/onset_attribution.hpp"  // OnsetDriver, OnsetAttribution

namespace whirl {

struct Comparison;
struct Study;

enum class FindingStatus { reproduced, partly, differs, beyond_paper };
const char* to_string(FindingStatus status);  // "reproduced", "partly reproduced", "not reproduced", "beyond the paper"

struct Finding {
  // stable: "operating-envelope", "onset-delay", "mean-gain", "onset-maps", "strike-band", "detail-speed",
  // "claims", "hysteresis", "runup", "drop"
  std::string id;
  FindingStatus status = FindingStatus::beyond_paper;
  std::string sentence;
  nlohmann::json numbers;  // the numbers in the sentence, by name
  // The quantities the sentence states, under names shared by every finding ("onset.PD", "delay",
  // "onset_shift.mean_gain", "onset_shift.modulation"): two findings that state one quantity state one value
  // (conflicting_quantities finds those that do not; word_findings asserts there are none).
  std::map<std::string, double> quantities;
  // The finding in one short sentence, what the first screen shows of it (the whole sentence is below it, folded):
  // empty when the sentence is short enough to be its own lead.
  std::string lead;
};

// "onset_shift.mean_gain: 0.303 (mean-gain) against 0.205 (onset-maps)" for every quantity two findings state
// with different values (beyond 1e-9); empty when the findings agree.
std::vector<std::string> conflicting_quantities(const std::vector<Finding>& findings);

struct DelayFact {                  // TVS against PD onsets
  std::string baseline, modulated;  // display labels
  double baseline_onset = 0.0, modulated_onset = 0.0, delay = 0.0;
  std::optional<double> paper_baseline, paper_modulated, paper_delay;
  double tolerance = 0.01;     // agreement with the paper's two-decimal delay
  double rpm_per_omega = 0.0;  // > 0 with the study's [units]: the sentence gives the onsets in rpm too
};

struct MeanGainFact {      // the pd-mean control case
  std::string label;       // "PD-mean"
  double mean_gain = 0.0;  // p = P1
  double onset = 0.0;
  double share = 0.0;             // of the delay the mean gain alone explains (1 = all)
  double modulation_shift = 0.0;  // onset_tvs − onset_pd-mean
};

struct StrikeFact {  // the widest struck-stator band of each controller that strikes, one direction
  struct Entry {
    std::string label;
    SpeedBand band;
    double width = 0.0;  // of the widest band (grid speeds × step)
    int bands = 0;       // struck bands in all
  };
  Direction direction = Direction::up;
  std::vector<Entry> entries;             // widest first
  std::vector<std::string> never_struck;  // labels of controllers with no struck speed
};

struct HysteresisFact {  // the widest band where up and down sweeps differ, over all controllers
  std::string label;
  HysteresisBand band;
  int controllers = 0;  // controllers with any hysteresis
  // The census found a safe attractor in the band (so a struck sweep there is the start rule, not the machine).
  std::optional<SpeedBand> safe_census;
};

struct EnvelopeFact {  // where each controller may run, from the attractor census (the machine, not the sweep)
  struct Entry {
    std::string label;
    std::vector<EnvelopeBand> bands;  // ascending Ω
  };
  int starts = 0;
  double position_radius = 0.0, velocity_bound = 0.0;
  double from = 0.0, to = 0.0;  // the census speeds' range
  std::vector<Entry> entries;   // study order
};

struct ClaimTally {
  int reproduced = 0, partly = 0, not_found = 0;
};

struct DetailFact {  // the paper's detail speed, per controller it shows there
  struct Entry {
    std::string label;                  // the controller's
    ResponseClass expected;             // the paper's class there
    std::optional<ResponseClass> ours;  // none: no detail run at that speed
    std::optional<double> strike_tau;
  };
  double omega = 0.0;
  std::vector<std::string> paper_figures;  // the paper's figure numbers at this speed
  std::vector<Entry> entries;
};

struct MapFact {          // what moves the onset, from a map over the mean gain and one over P2
  std::string mean_name;  // the mean-gain key's last part: "P1" (TVS) or "p" (PD)
  double mean_slope = 0.0, modulation_slope = 0.0;  // dΩ_onset per unit of mean gain, of P2
  double mean_step = 0.0, modulation_step = 0.0;    // PD's p → TVS's P1, and P2
  double mean_shift = 0.0, modulation_shift = 0.0;  // slope × step (only when steps_inside)
  double mean_share = 0.0;                          // of the combined shift, from the mean gain
  int mean_rows = 0, modulation_rows = 0;           // map rows with an onset, used by the fits
  OnsetDriver verdict = OnsetDriver::both;          // only when steps_inside
  // The values each fit used (its range of validity) and whether both steps lie inside them: a slope is
  // stated only over its range, a shift only for a step inside it.
  double mean_from = 0.0, mean_to = 0.0, modulation_from = 0.0, modulation_to = 0.0;
  bool steps_inside = true;
};

struct MarginFact {  // ISO 14839-3, per controller: the zone the machine view states (output/machine.cpp)
  struct Entry {
    std::string label;
    char zone = 'A';
    double peak = 0.0;      // the peak |S| the zone is read from (∞: unstable linearised loop)
    bool harmonic = false;  // read from the harmonic (lifted) sensitivity of a periodic loop
  };
  std::vector<Entry> entries;
};

struct TransientFact {      // the run-ups' critical rates and the drop, worded once in report/transients.cpp
  std::string runup, drop;  // empty: the study ran none
  std::string runup_lead;   // the run-up finding's lead (empty: the finding is its own lead)
};

struct FindingFacts {                    // filled by gather_facts; any may be absent for a study that lacks it
  std::optional<EnvelopeFact> envelope;  // with it, the sweep's strike band is not a finding (it is the start rule's)
  std::optional<DelayFact> delay;
  std::optional<MeanGainFact> mean_gain;
  std::optional<MapFact> maps;
  std::optional<StrikeFact> strike;
  std::optional<DetailFact> detail;
  std::optional<ClaimTally> claims;
  std::optional<HysteresisFact> hysteresis;
  std::optional<TransientFact> transients;
  std::optional<MarginFact> margin;    // with it the envelope finding states each controller's ISO 14839-3 zone
  std::optional<PhysicalUnits> units;  // with it every speed in a sentence has its rpm beside it
};

FindingFacts gather_facts(const Study& study, const Comparison& comparison);

// Ranked: where the machine may not run (the census envelope) first, because a design decision hinges on it;
// then the headline (the onset delay); then whether a run-up gets through (the critical rates); then whatever
// contradicts the paper, because a review must see disagreements before agreements; then the mean-gain split, what the
// maps say moves the onset, the strike band, the detail speed, the drop, the claims and the hysteresis, in that order.
// At most max_findings. One source per quantity: with the direct comparison (the PD-mean control case) the map
// finding states its slopes over their ranges only, never a second value of the shift the control case measures.
std::vector<Finding> word_findings(const FindingFacts& facts, std::size_t max_findings = 6);

}  // namespace whirl
