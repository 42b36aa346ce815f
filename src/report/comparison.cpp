#include "report/comparison.hpp"

#include "report/status.hpp"
#include "study/comparison_roles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "base/check.hpp"
#include "base/number_text.hpp"
#include "pipeline/machine_report.hpp"
#include "report/bifurcation_text.hpp"
#include "report/status.hpp"
#include "report/units_text.hpp"

namespace whirl {

namespace {

std::optional<double> refined_onset(const Onset* onset) {
  if (!onset || !onset->found) return std::nullopt;
  return onset->refined;
}

ClaimVerdict judge(const PaperInterval& claim, const ControllerResults& r) {
  ClaimVerdict v;
  v.claim = claim;
  v.label = r.spec.label;
  const ChainResult* chain = r.main_chain();  // the paper's diagrams are upward sweeps
  std::map<std::string, int> counts;
  int matching = 0;
  if (chain) {
    for (const SpeedResult& s : chain->speeds) {
      if (s.Omega < claim.from || s.Omega > claim.to) continue;
      ++v.speeds;
      ++counts[s.classification.response.label()];
      if (s.classification.response == claim.cls) ++matching;
    }
  }
  v.fraction = v.speeds > 0 ? static_cast<double>(matching) / v.speeds : 0.0;
  v.verdict = claim_verdict(v.fraction, v.speeds);
  std::vector<std::pair<int, std::string>> ranked;
  for (const auto& [label, n] : counts) ranked.push_back({-n, label});
  std::sort(ranked.begin(), ranked.end());
  for (std::size_t i = 0; i < ranked.size() && i < 3; ++i) {
    if (!v.found.empty()) v.found += ", ";
    v.found += ranked[i].second + " " + fixed(100.0 * -ranked[i].first / v.speeds, 0) + "%";
  }
  // The claimed class may be there at a few speeds without ranking among the commonest.
  if (matching > 0 && std::none_of(ranked.begin(), ranked.begin() + std::min<std::size_t>(3, ranked.size()),
                                   [&](const auto& entry) { return entry.second == claim.cls.label(); })) {
    double first = 0.0;
    for (const SpeedResult& s : chain->speeds)
      if (s.Omega >= claim.from && s.Omega <= claim.to && s.classification.response == claim.cls) {
        first = s.Omega;
        break;
      }
    v.found += "; " + claim.cls.label() + " at " + std::to_string(matching) + " speed" + (matching > 1 ? "s" : "") +
               " from Ω = " + fixed(first, 4);
  }
  if (v.speeds == 0) v.found = "no sweep speed in this range";
  return v;
}

// ---- What the run found, as data ----

OnsetComparison compare_onset(const Study& study, const ControllerResults& r) {
  OnsetComparison o;
  o.controller = r.spec.name;
  o.label = r.spec.label;
  o.up = refined_onset(r.onset(Direction::up));
  o.down = refined_onset(r.onset(Direction::down));
  const Onset* first = r.onset(Direction::up) ? r.onset(Direction::up) : (r.onsets.empty() ? nullptr : &r.onsets[0]);
  if (first && first->found) {
    o.class_after = first->after.label();
    if (const ChainResult* chain = r.main_chain()) {
      // What follows the onset along the sweep: the next two regimes with their ranges, not one grid point.
      int shown = 0;
      for (const RegimeInterval& iv : regime_intervals(*chain)) {
        if (iv.to < first->first_grid) continue;
        if (iv.response.synchronous() || shown == 2) break;
        o.beyond += (shown++ ? ", then " : "") + iv.response.label() + " " +
                    (iv.from == iv.to ? "at " + fixed(iv.from, 3) : fixed(iv.from, 3) + "–" + fixed(iv.to, 3));
      }
    }
  }
  if (auto it = study.paper.onset.find(r.spec.name); it != study.paper.onset.end()) o.paper = it->second;
  if (o.ours() && o.paper) o.difference = *o.ours() - *o.paper;
  return o;
}

// The control case, the study's mean-gain controller (study.roles: PD at the TVS mean gain P1 and the same d),
// splits the delay into what the higher mean gain explains and what the modulation adds.
std::optional<DelaySplit> split_delay(const Study& study, const Comparison& cmp, double baseline_onset,
                                      double modulated_onset) {
  const auto o = std::find_if(cmp.onsets.begin(), cmp.onsets.end(),
                              [&](const OnsetComparison& c) { return c.controller == study.roles.mean_gain; });
  if (study.roles.mean_gain.empty() || o == cmp.onsets.end()) return std::nullopt;
  const ControllerSpec* mean = study.find_controller(o->controller);
  const ControllerSpec* modulated = study.find_controller(study.roles.modulated);
  if (!mean || !modulated || !is_mean_gain_of(mean->gains, modulated->gains)) return std::nullopt;
  const std::optional<double> m = o->ours();
  if (!m || std::abs(*cmp.delay) < 1e-12) return std::nullopt;
  DelaySplit split;
  split.mean_gain_controller = o->controller;
  split.mean_gain_label = o->label;
  split.mean_gain = mean->gains.p;
  split.mean_gain_onset = *m;
  split.share_mean_gain = (*m - baseline_onset) / *cmp.delay;
  split.modulation_shift = modulated_onset - *m;
  return split;
}

// The delay is measured from the study's baseline to its modulated controller (study.roles), when the paper
// gives onsets for both.
void compare_delay(const Study& study, Comparison& cmp) {
  const OnsetComparison* pd = nullptr;
  const OnsetComparison* tvs = nullptr;
  for (const OnsetComparison& o : cmp.onsets) {
    if (!study.paper.onset.count(o.controller)) continue;
    if (o.controller == study.roles.baseline) pd = &o;
    if (o.controller == study.roles.modulated) tvs = &o;
  }
  cmp.paper_delay = study.paper.delay;
  if (!pd || !tvs) return;
  cmp.baseline = pd->controller;
  cmp.modulated = tvs->controller;
  if (!pd->ours() || !tvs->ours()) return;
  cmp.delay = *tvs->ours() - *pd->ours();
  if (cmp.paper_delay) cmp.delay_difference = *cmp.delay - *cmp.paper_delay;
  cmp.split = split_delay(study, cmp, *pd->ours(), *tvs->ours());
}

// ---- The same in words: every sentence of the comparison is made here ----

std::string range_text(const PaperInterval& c, const std::optional<PhysicalUnits>& u) {
  return speed_interval_text(c.from, c.to, u);
}

const OnsetComparison& onset_of(const Comparison& cmp, const std::string& controller) {
  const auto o = std::find_if(cmp.onsets.begin(), cmp.onsets.end(),
                              [&](const OnsetComparison& c) { return c.controller == controller; });
  WHIRL_ASSERT(o != cmp.onsets.end(), "no onset comparison for controller " + controller);
  return *o;
}

std::string onset_sentence(const OnsetComparison& o, const SweepSpec& sweep, const std::optional<PhysicalUnits>& u) {
  std::string sentence = o.label + ": ";
  if (const std::optional<double> ours = o.ours()) {
    sentence += "the response stops being synchronous at Ω = " + speed_text(*ours, u, 4) + " (" +
                (o.up ? "upward" : "downward") + " sweep, refined to " + fixed(sweep.onset_tol, 4) + "), becoming " +
                o.class_after;
    if (o.up && o.down && std::abs(*o.up - *o.down) > sweep.onset_tol)
      sentence += "; the downward sweep keeps the period-1 response only up to " + fixed(*o.down, 4) + " (hysteresis)";
    if (o.paper)
      sentence += "; the paper states " + fixed(*o.paper, 2) + " (difference " + signed_fixed(*o.difference, 4) + ")";
  } else {
    sentence += "synchronous over the whole sweep " + fixed(sweep.from, 2) + "–" + fixed(sweep.to, 2);
    if (o.paper) sentence += ", whereas the paper states an onset at " + fixed(*o.paper, 2);
  }
  return sentence + ".";
}

std::string delay_sentence(const Comparison& cmp) {
  std::string sentence = "Onset delay " + onset_of(cmp, cmp.modulated).label + " − " +
                         onset_of(cmp, cmp.baseline).label + ": " + fixed(*cmp.delay, 3);
  if (cmp.paper_delay)
    sentence += " against the paper's " + fixed(*cmp.paper_delay, 2) + " (difference " +
                signed_fixed(*cmp.delay_difference, 3) + ")";
  return sentence + ".";
}

std::string split_sentence(const DelaySplit& split, double onset_tol, const std::optional<PhysicalUnits>& u) {
  const double share = 100.0 * split.share_mean_gain;
  const double modulation = split.modulation_shift;
  return split.mean_gain_label + " (PD at the TVS mean gain p = P1 = " + fixed(split.mean_gain, 3) +
         ") loses synchrony at Ω = " + speed_text(split.mean_gain_onset, u, 4) +
         ": the higher mean gain alone accounts for " + fixed(share, 1) + "% of the delay; the modulation P2 cos Ωτ " +
         (std::abs(modulation) < onset_tol
              ? "changes the onset by less than the bisection tolerance (" + signed_fixed(modulation, 4) + ")."
              : std::string(modulation > 0 ? "delays the onset by a further " : "advances the onset by ") +
                    fixed(std::abs(modulation), 4) + " (" + signed_fixed(100.0 - share, 1) + "% of the delay).");
}

// A detail speed, as the paper reads its orbit and spectrum figures: the class and its strong spectral lines
// (analysis/spectrum.hpp strong_lines: less than strong_line_db below the strongest).
std::string detail_sentence(const Study& study, const StudyResults& results, std::size_t k) {
  std::string s = "At Ω = " + speed_text(study.detail.speeds[k], study.units, 3) + ": ";
  for (std::size_t i = 0; i < results.controllers.size(); ++i) {
    const ControllerResults& r = results.controllers[i];
    if (k >= r.details.size()) continue;
    const DetailResult& d = r.details[k];
    s += (i ? "; " : "") + r.spec.label + " " + d.speed.classification.response.label();
    if (d.speed.classification.response.kind == ResponseKind::struck_stator) {
      s += " (τ = " + fixed(d.speed.end_tau, 1) + ")";
    } else if (!d.peaks.empty()) {
      const std::vector<Peak> strong = strong_lines(d.peaks);
      std::string lines;
      for (const Peak& p : strong) lines += (lines.empty() ? "" : ", ") + p.label;
      s += " with " + std::to_string(strong.size()) + " spectral line" + (strong.size() > 1 ? "s" : "") + " within " +
           fixed(strong_line_db, 0) + " dB of the strongest (" + lines + ")";
    }
  }
  return s + ".";
}

// Why the onset happens: the type of the bifurcation the continued period-1 orbit goes through.
std::string bifurcation_sentence(const std::string& label, const Bifurcation& b,
                                 const std::optional<PhysicalUnits>& u) {
  const std::string type =
      b.type == BifurcationType::fold ? "a fold" : "a " + bifurcation_type_name(b.type) + " bifurcation";
  return label + ": the period-1 orbit, continued by pseudo-arclength, " + bifurcation_direction(b) +
         " at Ω = " + speed_text(b.Omega, u, 4) + " by " + type + " (crossing multiplier " +
         fixed(b.multiplier.real(), 4) + (b.multiplier.imag() < 0 ? " − " : " ± ") +
         fixed(std::abs(b.multiplier.imag()), 4) + "i).";
}

// The paper's claim that the TVS gains keep the linearised contact-free system (a Mathieu equation) stable.
std::string mathieu_sentence(const std::string& label, const MathieuSweep& m, const std::optional<PhysicalUnits>& u) {
  std::string s = label + " Mathieu check (linearised, contact-free): ";
  if (m.stable)
    return s + "stable at every sweep speed, largest |multiplier| " + fixed(m.max_multiplier, 4) +
           " at Ω = " + speed_text(m.Omega_at_max, u, 3) + " — the paper's stability claim holds for these gains.";
  s += "unstable over ";
  for (std::size_t i = 0; i < m.unstable_ranges.size(); ++i)
    s += (i ? ", " : "") + fixed(m.unstable_ranges[i].lo, 4) + "–" + fixed(m.unstable_ranges[i].hi, 4);
  return s + " — the paper's stability claim fails there for these gains.";
}

std::string claim_sentence(const ClaimVerdict& v, const std::optional<PhysicalUnits>& u) {
  const PaperInterval& claim = v.claim;
  return "Paper (" + (claim.source.empty() ? std::string("claim") : claim.source) + "): " + v.label + " " +
         claim.cls.label() + " for " + range_text(claim, u) + " — " + to_string(v.verdict) +
         " (our upward sweep: " + v.found + ").";
}

// The comparison's sentences, in the order the summary lists them.
std::vector<std::string> comparison_sentences(const Study& study, const StudyResults& results, const Comparison& cmp) {
  std::vector<std::string> sentences;
  for (const OnsetComparison& o : cmp.onsets) sentences.push_back(onset_sentence(o, study.sweep, study.units));
  if (cmp.delay) sentences.push_back(delay_sentence(cmp));
  if (cmp.split) sentences.push_back(cmp.split->sentence);
  for (std::size_t k = 0; k < study.detail.speeds.size(); ++k) sentences.push_back(detail_sentence(study, results, k));
  for (const ControllerResults& r : results.controllers)
    if (r.stability && !r.stability->bifurcations.empty())
      sentences.push_back(bifurcation_sentence(r.spec.label, r.stability->bifurcations.front(), study.units));
  for (const ControllerResults& r : results.controllers)
    if (time_varying(r.spec.gains.kind) && !r.mathieu.points.empty())
      sentences.push_back(mathieu_sentence(r.spec.label, r.mathieu, study.units));
  for (const ClaimVerdict& v : cmp.claims) sentences.push_back(claim_sentence(v, study.units));
  return sentences;
}

}  // namespace

Verdict claim_verdict(double fraction, int speeds) {
  if (speeds == 0) return Verdict::not_found;
  if (fraction >= reproduced_share) return Verdict::reproduced;
  if (fraction >= partly_reproduced_share) return Verdict::partly_reproduced;
  return Verdict::not_found;
}

Comparison compare_with_paper(const Study& study, const StudyResults& results, const MachineReport* machine) {
  Comparison cmp;
  for (const ControllerResults& r : results.controllers) cmp.onsets.push_back(compare_onset(study, r));
  compare_delay(study, cmp);
  if (cmp.split) cmp.split->sentence = split_sentence(*cmp.split, study.sweep.onset_tol, study.units);
  for (const PaperInterval& claim : study.paper.intervals)
    for (const ControllerResults& r : results.controllers)
      if (r.spec.name == claim.controller) {
        cmp.claims.push_back(judge(claim, r));
        break;
      }
  cmp.sentences = comparison_sentences(study, results, cmp);
  for (const ControllerResults& r : results.controllers) {
    cmp.envelope.push_back(controller_envelope(r.spec.name, r.spec.label, r.chains));
    if (r.census)
      cmp.envelope.back().census =
          census_envelope(r.census->speeds, r.census->bands, r.census->settings, r.census->limits);
  }
  cmp.paper_figures = answer_paper_figures(study, results, cmp.claims);
  cmp.map_attribution = attribute_from_maps(study, results.maps);
  cmp.transients = transient_report(study, results);
  if (machine && !machine->sensitivity.empty()) {
    MarginFact margin;
    for (const ControllerSensitivity& s : machine->sensitivity) {
      const bool harmonic = s.periodic && !s.omega.empty();
      margin.entries.push_back({s.label, s.zone, harmonic ? s.lifted_max : s.mean.peak, harmonic});
    }
    cmp.margin = margin;
  }
  cmp.findings = word_findings(gather_facts(study, cmp));
  cmp.status = assess_claims(study, cmp);
  return cmp;
}

}  // namespace whirl
