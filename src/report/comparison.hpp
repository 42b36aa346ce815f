// The honest comparison with the paper (docs/calibration.md): our onsets and delay next to the paper's, each of
// the paper's stated regimes judged against our sweep, and the split of the onset delay into what the
// higher mean gain explains (the pd-mean control case) and what the modulation adds. Everything here is
// computed from the run; nothing states a result that the run did not produce.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pipeline/map_stage.hpp"
#include "pipeline/runs.hpp"
#include "report/envelope.hpp"
#include "report/findings.hpp"
#include "report/onset_attribution.hpp"
#include "report/paper_figures.hpp"
#include "report/status_report.hpp"
#include "report/transients.hpp"
#include "report/verdict.hpp"
#include "study/study.hpp"

namespace whirl {

struct OnsetComparison {
  std::string controller, label;
  std::optional<double> up, down;    // our refined onsets (none: synchronous over the whole sweep)
  std::optional<double> paper;       // the paper's claim, if any
  std::optional<double> difference;  // ours (up, else down) − paper
  std::string class_after;           // what the response becomes at the onset
  std::string beyond;                // the regimes that follow the onset, with their speed ranges

  // The onset we compare: the upward sweep's, else the downward's (the paper's diagrams are upward sweeps).
  std::optional<double> ours() const { return up ? up : down; }
};

// A stated regime's verdict from the share of our grid speeds in its range that have the claimed class
// (docs/interfaces.md, summary.json `comparison.claims`): reproduced at a share ≥ reproduced_share, partly
// reproduced at ≥ partly_reproduced_share, else (and with no grid speed in the range) not found. Both limits
// are inclusive: 4 of 5 speeds is reproduced, 1 of 5 partly.
inline constexpr double reproduced_share = 0.8;
inline constexpr double partly_reproduced_share = 0.2;
Verdict claim_verdict(double fraction, int speeds);

struct ClaimVerdict {
  PaperInterval claim;
  std::string label;                     // the controller's display label
  Verdict verdict = Verdict::not_found;  // reproduced, partly_reproduced or not_found
  double fraction = 0.0;                 // share of our grid speeds in the claimed range with the claimed class
  int speeds = 0;                        // grid speeds inside the claimed range
  std::string found;                     // what we found there instead, e.g. "quasi-periodic 92%, period-5 4%"
};

struct DelaySplit {  // from the control case: PD with p = the TVS mean gain P1
  std::string mean_gain_controller, mean_gain_label;
  double mean_gain = 0.0;         // its p (= the TVS P1)
  double mean_gain_onset = 0.0;   // its onset (upward, else downward)
  double share_mean_gain = 0.0;   // (onset_pd-mean − onset_pd) / (onset_tvs − onset_pd)
  double modulation_shift = 0.0;  // onset_tvs − onset_pd-mean: what the modulation adds at the same mean gain
  std::string sentence;           // the split in words (also among Comparison::sentences)
};

struct Comparison {                     // filled by report/comparison.cpp
  std::vector<OnsetComparison> onsets;  // one per controller, study order
  std::string baseline, modulated;      // the PD and TVS controllers the delay is measured between
  std::optional<double> delay, paper_delay, delay_difference;
  std::optional<DelaySplit> split;
  std::vector<ClaimVerdict> claims;               // one per paper interval
  std::vector<std::string> sentences;             // the summary's verdicts, in words
  std::vector<ControllerEnvelope> envelope;       // one per controller, study order
  std::vector<PaperFigureAnswer> paper_figures;   // one per [[paper.figures]] entry
  std::optional<MapAttribution> map_attribution;  // what moves the onset, from the study's [[map]]s
  std::optional<MarginFact> margin;               // ISO 14839-3 per controller, from the machine view when given
  TransientReport transients;                     // the run-ups and the drop, in words (report/transients.cpp)
  std::vector<Finding> findings;                  // ranked, at most six
  StatusReport status;  // the checks against the study's claims (report/status.cpp), computed once, last
};

struct MachineReport;
// `machine` (output/machine.hpp), when given, supplies each controller's ISO 14839-3 zone to the findings.
Comparison compare_with_paper(const Study& study, const StudyResults& results, const MachineReport* machine = nullptr);

}  // namespace whirl
