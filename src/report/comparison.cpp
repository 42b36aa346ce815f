#include "report/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "report/bifurcation_text.hpp"

namespace whirl {

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string signed_fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%+.*f", decimals, value);
  return text;
}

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
      const std::string label = s.classification.response.label();
      ++counts[label];
      if (label == claim.cls) ++matching;
    }
  }
  v.fraction = v.speeds > 0 ? static_cast<double>(matching) / v.speeds : 0.0;
  v.verdict = v.speeds == 0       ? "not found"
              : v.fraction >= 0.8 ? "reproduced"
              : v.fraction >= 0.2 ? "partly reproduced"
                                  : "not found";
  std::vector<std::pair<int, std::string>> ranked;
  for (const auto& [label, n] : counts) ranked.push_back({-n, label});
  std::sort(ranked.begin(), ranked.end());
  for (std::size_t i = 0; i < ranked.size() && i < 3; ++i) {
    if (!v.found.empty()) v.found += ", ";
    v.found += ranked[i].second + " " + fixed(100.0 * -ranked[i].first / v.speeds, 0) + "%";
  }
  // The claimed class may be there at a few speeds without ranking among the commonest.
  if (matching > 0 && std::none_of(ranked.begin(), ranked.begin() + std::min<std::size_t>(3, ranked.size()),
                                   [&](const auto& entry) { return entry.second == claim.cls; })) {
    double first = 0.0;
    for (const SpeedResult& s : chain->speeds)
      if (s.Omega >= claim.from && s.Omega <= claim.to && s.classification.response.label() == claim.cls) {
        first = s.Omega;
        break;
      }
    v.found += "; " + claim.cls + " at " + std::to_string(matching) + " speed" + (matching > 1 ? "s" : "") +
               " from Ω = " + fixed(first, 4);
  }
  if (v.speeds == 0) v.found = "no sweep speed in this range";
  return v;
}

std::string range_text(const PaperInterval& c) { return fixed(c.from, 2) + " < Ω < " + fixed(c.to, 2); }

}  // namespace

Comparison compare_with_paper(const Study& study, const StudyResults& results) {
  Comparison cmp;
  std::map<std::string, const ControllerResults*> by_name;
  for (const ControllerResults& r : results.controllers) {
    by_name[r.spec.name] = &r;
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
    const std::optional<double> ours = o.up ? o.up : o.down;
    if (ours && o.paper) o.difference = *ours - *o.paper;
    cmp.onsets.push_back(o);
    std::string sentence = r.spec.label + ": ";
    if (ours) {
      sentence += "the response stops being synchronous at Ω = " + fixed(*ours, 4) + " (" +
                  (o.up ? "upward" : "downward") + " sweep, refined to " + fixed(study.sweep.onset_tol, 4) +
                  "), becoming " + o.class_after;
      if (o.up && o.down && std::abs(*o.up - *o.down) > study.sweep.onset_tol)
        sentence +=
            "; the downward sweep keeps the period-1 response only up to " + fixed(*o.down, 4) + " (hysteresis)";
      if (o.paper)
        sentence += "; the paper states " + fixed(*o.paper, 2) + " (difference " + signed_fixed(*o.difference, 4) + ")";
    } else {
      sentence += "synchronous over the whole sweep " + fixed(study.sweep.from, 2) + "–" + fixed(study.sweep.to, 2);
      if (o.paper) sentence += ", whereas the paper states an onset at " + fixed(*o.paper, 2);
    }
    cmp.sentences.push_back(sentence + ".");
  }

  // The delay is measured between the first PD and the first TVS controller that the paper gives onsets for.
  const OnsetComparison* pd = nullptr;
  const OnsetComparison* tvs = nullptr;
  for (const OnsetComparison& o : cmp.onsets) {
    const ControllerResults* r = by_name[o.controller];
    if (!study.paper.onset.count(o.controller)) continue;
    if (!pd && r->spec.gains.kind == ControllerKind::pd) pd = &o;
    if (!tvs && r->spec.gains.kind == ControllerKind::tvs) tvs = &o;
  }
  cmp.paper_delay = study.paper.delay;
  if (pd && tvs) {
    cmp.baseline = pd->controller;
    cmp.modulated = tvs->controller;
    const auto a = pd->up ? pd->up : pd->down;
    const auto b = tvs->up ? tvs->up : tvs->down;
    if (a && b) {
      cmp.delay = *b - *a;
      std::string sentence = "Onset delay " + tvs->label + " − " + pd->label + ": " + fixed(*cmp.delay, 3);
      if (cmp.paper_delay) {
        cmp.delay_difference = *cmp.delay - *cmp.paper_delay;
        sentence += " against the paper's " + fixed(*cmp.paper_delay, 2) + " (difference " +
                    signed_fixed(*cmp.delay_difference, 3) + ")";
      }
      cmp.sentences.push_back(sentence + ".");
      // The control case: a PD controller whose gain equals the TVS mean gain P1.
      const ControllerResults* modulated = by_name[tvs->controller];
      for (const OnsetComparison& o : cmp.onsets) {
        const ControllerResults* r = by_name[o.controller];
        if (r->spec.gains.kind != ControllerKind::pd || r->spec.gains.p != modulated->spec.gains.P1) continue;
        if (r->spec.gains.d != modulated->spec.gains.d) continue;
        const auto m = o.up ? o.up : o.down;
        if (!m || std::abs(*cmp.delay) < 1e-12) break;
        DelaySplit split{o.controller, *m, (*m - *a) / *cmp.delay, ""};
        const double share = 100.0 * split.share_mean_gain;
        const double modulation = *b - *m;  // what the modulation moves the onset, at the same mean gain
        std::string s =
            o.label + " (PD at the TVS mean gain p = P1 = " + fixed(r->spec.gains.p, 3) +
            ") loses synchrony at Ω = " + fixed(*m, 4) + ": the higher mean gain alone accounts for " +
            fixed(share, 1) + "% of the delay; the modulation P2 cos Ωτ " +
            (std::abs(modulation) < study.sweep.onset_tol
                 ? "changes the onset by less than the bisection tolerance (" + signed_fixed(modulation, 4) + ")."
                 : std::string(modulation > 0 ? "delays the onset by a further " : "advances the onset by ") +
                       fixed(std::abs(modulation), 4) + " (" + signed_fixed(100.0 - share, 1) + "% of the delay).");
        split.sentence = s;
        cmp.split = split;
        cmp.sentences.push_back(s);
        break;
      }
    }
  }

  // The detail speeds, as the paper reads its orbit and spectrum figures: the class and how many spectral
  // lines stand within 20 dB of the strongest.
  for (std::size_t k = 0; k < study.detail.speeds.size(); ++k) {
    std::string s = "At Ω = " + fixed(study.detail.speeds[k], 3) + ": ";
    for (std::size_t i = 0; i < results.controllers.size(); ++i) {
      const ControllerResults& r = results.controllers[i];
      if (k >= r.details.size()) continue;
      const DetailResult& d = r.details[k];
      s += (i ? "; " : "") + r.spec.label + " " + d.speed.classification.response.label();
      if (d.speed.classification.response.kind == ResponseKind::struck_stator) {
        s += " (τ = " + fixed(d.speed.end_tau, 1) + ")";
      } else if (!d.peaks.empty()) {
        int strong = 0;
        std::string lines;
        for (const Peak& p : d.peaks)
          if (p.power_db > d.peaks.front().power_db - 20.0) {
            ++strong;
            lines += (lines.empty() ? "" : ", ") + p.label;
          }
        s += " with " + std::to_string(strong) + " spectral line" + (strong > 1 ? "s" : "") +
             " within 20 dB of the strongest (" + lines + ")";
      }
    }
    cmp.sentences.push_back(s + ".");
  }

  // Why the onset happens: the type of the bifurcation the continued period-1 orbit goes through.
  for (const ControllerResults& r : results.controllers) {
    if (!r.stability || r.stability->bifurcations.empty()) continue;
    const Bifurcation& b = r.stability->bifurcations.front();
    const std::string type =
        b.type == BifurcationType::fold ? "a fold" : "a " + bifurcation_type_name(b.type) + " bifurcation";
    cmp.sentences.push_back(
        r.spec.label + ": the period-1 orbit, continued by pseudo-arclength, " + bifurcation_direction(b) +
        " at Ω = " + fixed(b.Omega, 4) + " by " + type + " (crossing multiplier " + fixed(b.multiplier.real(), 4) +
        (b.multiplier.imag() < 0 ? " − " : " ± ") + fixed(std::abs(b.multiplier.imag()), 4) + "i).");
  }
  // The paper's claim that the TVS gains keep the linearised contact-free system (a Mathieu equation) stable.
  for (const ControllerResults& r : results.controllers) {
    if (r.spec.gains.kind != ControllerKind::tvs || r.mathieu.points.empty()) continue;
    std::string s = r.spec.label + " Mathieu check (linearised, contact-free): ";
    if (r.mathieu.stable) {
      s += "stable at every sweep speed, largest |multiplier| " + fixed(r.mathieu.max_multiplier, 4) +
           " at Ω = " + fixed(r.mathieu.Omega_at_max, 3) + " — the paper's stability claim holds for these gains.";
    } else {
      s += "unstable over ";
      for (std::size_t i = 0; i < r.mathieu.unstable_ranges.size(); ++i)
        s += (i ? ", " : "") + fixed(r.mathieu.unstable_ranges[i].lo, 4) + "–" +
             fixed(r.mathieu.unstable_ranges[i].hi, 4);
      s += " — the paper's stability claim fails there for these gains.";
    }
    cmp.sentences.push_back(s);
  }

  for (const PaperInterval& claim : study.paper.intervals) {
    auto it = by_name.find(claim.controller);
    if (it == by_name.end()) continue;
    ClaimVerdict v = judge(claim, *it->second);
    cmp.sentences.push_back("Paper (" + (claim.source.empty() ? std::string("claim") : claim.source) + "): " + v.label +
                            " " + claim.cls + " for " + range_text(claim) + " — " + v.verdict +
                            " (our upward sweep: " + v.found + ").");
    cmp.claims.push_back(std::move(v));
  }
  for (const ControllerResults& r : results.controllers)
    cmp.envelope.push_back(controller_envelope(r.spec.name, r.spec.label, r.chains));
  cmp.paper_figures = answer_paper_figures(study, results, cmp.claims);
  cmp.map_attribution = attribute_from_maps(study, results.maps);
  cmp.findings = word_findings(gather_facts(study, cmp));
  return cmp;
}

}  // namespace whirl
