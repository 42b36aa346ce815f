#include "report/findings.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "base/check.hpp"
#include "base/number_text.hpp"
#include "report/comparison.hpp"
#include "report/json_number.hpp"
#include "report/status.hpp"
#include "report/units_text.hpp"
#include "study/map_study.hpp"
#include "study/study.hpp"

namespace whirl {

const char* to_string(FindingStatus status) {
  switch (status) {
    case FindingStatus::reproduced: return "reproduced";
    case FindingStatus::partly: return "partly reproduced";
    case FindingStatus::differs: return "not reproduced";
    case FindingStatus::beyond_paper: break;
  }
  return "beyond the paper";
}

namespace {

const OnsetComparison* onset_of(const Comparison& c, const std::string& name) {
  for (const OnsetComparison& o : c.onsets)
    if (o.controller == name) return &o;
  return nullptr;
}

// With the study's units the rpm follow (report/units_text.hpp): "0.73–1.51 (2,205–4,560 rpm)"; one speed when both
// ends print the same.
std::optional<PhysicalUnits> units_of(const PhysicalUnits* u) {
  return u ? std::optional<PhysicalUnits>(*u) : std::nullopt;
}
std::string band_text(double from, double to, const PhysicalUnits* u = nullptr) {
  return speed_band_text(from, to, units_of(u), 2);
}
std::string speed_or_band(double from, double to, const PhysicalUnits* u) { return band_text(from, to, u); }

std::string join_labels(const std::vector<std::string>& labels) {
  std::string out;
  for (std::size_t i = 0; i < labels.size(); ++i)
    out += (i == 0 ? "" : i + 1 == labels.size() ? " and " : ", ") + labels[i];
  return out;
}

// "the paper's Figs 4–6, 8–9": runs of consecutive figure numbers joined by a dash.
std::string figures_text(const std::vector<std::string>& numbers) {
  if (numbers.empty()) return "";
  auto as_int = [](const std::string& s) {
    int n = 0;
    for (char c : s) {
      if (c < '0' || c > '9') return -1;
      n = 10 * n + (c - '0');
    }
    return s.empty() ? -1 : n;
  };
  std::string out = numbers.size() == 1 ? "the paper's Fig. " : "the paper's Figs ";
  for (std::size_t i = 0; i < numbers.size();) {
    std::size_t j = i;
    while (j + 1 < numbers.size() && as_int(numbers[j]) >= 0 && as_int(numbers[j + 1]) == as_int(numbers[j]) + 1) ++j;
    out += (i ? ", " : "") + numbers[i] + (j > i ? "–" + numbers[j] : std::string());
    i = j + 1;
  }
  return out;
}

std::optional<StrikeFact> strike_fact(const Comparison& c) {
  if (c.envelope.empty()) return std::nullopt;
  StrikeFact fact;
  // The paper's diagrams are upward sweeps: judge that direction where it was swept.
  const bool any_up = std::any_of(c.envelope.begin(), c.envelope.end(),
                                  [](const ControllerEnvelope& e) { return e.direction(Direction::up) != nullptr; });
  fact.direction = any_up ? Direction::up : Direction::down;
  for (const ControllerEnvelope& e : c.envelope) {
    const DirectionEnvelope* d = e.direction(fact.direction);
    if (!d) continue;
    const SpeedBand* widest = d->widest(Regime::struck);
    if (!widest) {
      fact.never_struck.push_back(e.label);
      continue;
    }
    fact.entries.push_back({e.label, *widest, widest->speeds * d->grid_step, static_cast<int>(d->struck.size())});
  }
  std::stable_sort(fact.entries.begin(), fact.entries.end(),
                   [](const StrikeFact::Entry& a, const StrikeFact::Entry& b) { return a.width > b.width; });
  return fact;
}

std::optional<HysteresisFact> hysteresis_fact(const Comparison& c) {
  std::optional<HysteresisFact> best;
  int with = 0;
  for (const ControllerEnvelope& e : c.envelope) {
    if (!e.direction(Direction::up) || !e.direction(Direction::down)) continue;
    if (!e.hysteresis.empty()) ++with;
    for (const HysteresisBand& b : e.hysteresis)
      if (!best || b.to - b.from > best->band.to - best->band.from) {
        best = HysteresisFact{e.label, b, 0, std::nullopt};
        const bool struck = b.up == Regime::struck || b.down == Regime::struck;
        if (struck && e.census)
          if (const auto safe = e.census->safe_within(b.from, b.to); !safe.empty()) best->safe_census = safe.front();
      }
  }
  const bool both = std::any_of(c.envelope.begin(), c.envelope.end(), [](const ControllerEnvelope& e) {
    return e.direction(Direction::up) && e.direction(Direction::down);
  });
  if (!both) return std::nullopt;
  if (!best) best = HysteresisFact{};
  best->controllers = with;
  return best;
}

std::optional<EnvelopeFact> envelope_fact(const Comparison& c) {
  std::optional<EnvelopeFact> fact;
  for (const ControllerEnvelope& e : c.envelope) {
    if (!e.census || e.census->bands.empty()) continue;
    if (!fact) {
      fact = EnvelopeFact{};
      fact->starts = e.census->starts;
      fact->position_radius = e.census->position_radius;
      fact->velocity_bound = e.census->velocity_bound;
      fact->from = e.census->bands.front().from;
      fact->to = e.census->bands.back().to;
    }
    fact->entries.push_back({e.label, e.census->bands});
  }
  return fact;
}

std::optional<DetailFact> detail_fact(const Comparison& c) {
  // The paper's detail speed: the speed of its first detail figure.
  std::optional<DetailFact> fact;
  for (const PaperFigureAnswer& a : c.paper_figures) {
    if (!a.figure.omega) continue;
    if (!fact) {
      fact = DetailFact{};
      fact->omega = *a.figure.omega;
    }
    if (*a.figure.omega != fact->omega) continue;
    fact->paper_figures.push_back(a.figure.number);
    if (!a.figure.cls) continue;
    const bool seen = std::any_of(fact->entries.begin(), fact->entries.end(),
                                  [&](const DetailFact::Entry& e) { return e.label == a.label; });
    if (!seen) fact->entries.push_back({a.label, *a.figure.cls, a.our_class, a.strike_tau});
  }
  if (fact && fact->entries.empty()) return std::nullopt;
  return fact;
}

}  // namespace

FindingFacts gather_facts(const Study& study, const Comparison& c) {
  FindingFacts facts;
  const OnsetComparison* pd = onset_of(c, c.baseline);
  const OnsetComparison* tvs = onset_of(c, c.modulated);
  if (pd && tvs && c.delay && pd->ours() && tvs->ours()) {
    DelayFact d;
    d.baseline = pd->label;
    d.modulated = tvs->label;
    d.baseline_onset = *pd->ours();
    d.modulated_onset = *tvs->ours();
    d.delay = *c.delay;
    d.paper_baseline = pd->paper;
    d.paper_modulated = tvs->paper;
    d.paper_delay = c.paper_delay;
    // The study's tolerance for the delay check (paper.delay_tolerance), as report --check uses it.
    d.tolerance = study.paper.delay_tolerance;
    d.rpm_per_omega = study.units ? study.units->rpm_scale() : 0.0;
    facts.delay = d;
  }
  if (c.split)
    facts.mean_gain = MeanGainFact{c.split->mean_gain_label, c.split->mean_gain, c.split->mean_gain_onset,
                                   c.split->share_mean_gain, c.split->modulation_shift};
  if (c.map_attribution) {
    const OnsetAttribution& a = c.map_attribution->result;
    facts.maps = MapFact{a.mean_param.field,
                         a.mean_slope,
                         a.modulation_slope,
                         a.mean_step,
                         a.modulation_step,
                         a.mean_shift,
                         a.modulation_shift,
                         a.mean_share,
                         a.mean_fit.rows,
                         a.modulation_fit.rows,
                         a.verdict,
                         a.mean_fit.value_from,
                         a.mean_fit.value_to,
                         a.modulation_fit.value_from,
                         a.modulation_fit.value_to,
                         a.steps_inside};
  }
  facts.envelope = envelope_fact(c);
  if (!facts.envelope) facts.strike = strike_fact(c);
  facts.detail = detail_fact(c);
  if (!c.claims.empty()) {
    ClaimTally t;
    for (const ClaimVerdict& v : c.claims)
      (v.verdict == Verdict::reproduced          ? t.reproduced
       : v.verdict == Verdict::partly_reproduced ? t.partly
                                                 : t.not_found)++;
    facts.claims = t;
  }
  facts.hysteresis = hysteresis_fact(c);
  facts.units = study.units;
  facts.margin = c.margin;
  if (!c.transients.empty())
    facts.transients = TransientFact{c.transients.finding, c.transients.drop ? c.transients.drop->sentence : "",
                                     c.transients.finding_lead};
  return facts;
}

namespace {

Finding delay_finding(const DelayFact& d, const std::optional<PhysicalUnits>& u) {
  Finding f;
  f.id = "onset-delay";
  f.sentence = d.modulated + " keeps the response synchronous up to Ω = " + fixed(d.modulated_onset, 3) + ", " +
               d.baseline + " only up to " + fixed(d.baseline_onset, 3) + ": an onset delay of " + fixed(d.delay, 3);
  if (d.rpm_per_omega > 0)  // the machine of the study's [units]
    f.sentence += " (" + digit_groups(std::llround(d.modulated_onset * d.rpm_per_omega)) + " rpm against " +
                  digit_groups(std::llround(d.baseline_onset * d.rpm_per_omega)) + " rpm, " +
                  digit_groups(std::llround(d.delay * d.rpm_per_omega)) + " rpm more)";
  f.numbers = {{"baseline_onset", d.baseline_onset}, {"modulated_onset", d.modulated_onset}, {"delay", d.delay}};
  f.quantities = {
      {"onset." + d.baseline, d.baseline_onset}, {"onset." + d.modulated, d.modulated_onset}, {"delay", d.delay}};
  if (d.paper_delay) {
    const double diff = d.delay - *d.paper_delay;
    // The check's rule (report/status.hpp), so that the finding and `--check` agree at the tolerance.
    f.status = within_tolerance(diff, d.tolerance)         ? FindingStatus::reproduced
               : within_tolerance(diff, 3.0 * d.tolerance) ? FindingStatus::partly
                                                           : FindingStatus::differs;
    f.sentence += " against the paper's " + fixed(*d.paper_delay, 2);
    if (d.paper_baseline && d.paper_modulated)
      f.sentence += " (" + fixed(*d.paper_baseline, 2) + " to " + fixed(*d.paper_modulated, 2) + ")";
    f.numbers["paper_delay"] = *d.paper_delay;
    f.numbers["difference"] = diff;
    f.numbers["tolerance"] = d.tolerance;
  } else {
    f.status = FindingStatus::beyond_paper;
  }
  f.sentence += ".";
  f.lead = d.modulated + " delays the onset of non-synchronous whirl by " + speed_text(d.delay, u, 3) + " over " +
           d.baseline + (d.paper_delay ? ", against the paper's " + fixed(*d.paper_delay, 2) : std::string()) + ".";
  return f;
}

// The slopes over the values their fits used; the shifts only for steps inside them, and only when no direct
// comparison measures the same shifts (`direct`): one value per quantity.
Finding map_finding(const MapFact& m, bool direct) {
  Finding f;
  f.id = "onset-maps";
  f.status = FindingStatus::beyond_paper;  // the paper maps neither gain
  const auto per_unit = [](double slope) { return signed_fixed(std::abs(slope) < 5e-4 ? 0.0 : slope, 3); };
  const auto shift = [](double v) { return signed_fixed(std::abs(v) < 5e-4 ? 0.0 : v, 3); };
  const std::string mean = m.mean_name == "P1" ? "P1" : "PD's p";
  const std::string slopes = per_unit(m.mean_slope) + " per unit of " + mean + " over " + mean + " = " +
                             decimal_text(m.mean_from) + "–" + decimal_text(m.mean_to) + " (" +
                             std::to_string(m.mean_rows) + " map rows) and " + per_unit(m.modulation_slope) +
                             " per unit of P2 over P2 = " + decimal_text(m.modulation_from) + "–" +
                             decimal_text(m.modulation_to) + " (" + std::to_string(m.modulation_rows) + " rows)";
  f.numbers = {{"mean_slope", m.mean_slope},
               {"modulation_slope", m.modulation_slope},
               {"mean_key", m.mean_name},
               {"mean_range", {m.mean_from, m.mean_to}},
               {"modulation_range", {m.modulation_from, m.modulation_to}},
               {"steps_inside", m.steps_inside}};
  f.quantities = {{"onset_slope." + m.mean_name, m.mean_slope}, {"onset_slope.P2", m.modulation_slope}};
  if (m.steps_inside && !direct) {
    f.sentence = "The gain maps say the onset follows " + follows_text(m.verdict) + ": it moves " + slopes +
                 ", so the mean-gain step from PD to TVS (" + decimal_text(m.mean_step) + ") shifts it by " +
                 shift(m.mean_shift) + " and the modulation (P2 = " + decimal_text(m.modulation_step) + ") by " +
                 shift(m.modulation_shift) + ".";
    f.numbers["mean_shift"] = m.mean_shift;
    f.numbers["modulation_shift"] = m.modulation_shift;
    f.numbers["mean_share"] = m.mean_share;
    f.numbers["verdict"] = to_string(m.verdict);
    f.quantities["onset_shift.mean_gain"] = m.mean_shift;
    f.quantities["onset_shift.modulation"] = m.modulation_shift;
    return f;
  }
  f.sentence = "Inside the gain maps the onset moves " + slopes + ".";
  f.lead = "Inside the gain maps the onset moves " + per_unit(m.mean_slope) + " per unit of " + mean + " and " +
           per_unit(m.modulation_slope) + " per unit of P2 (over the mapped ranges only).";
  if (!m.steps_inside)
    f.sentence +=
        " The step from PD to TVS leaves these ranges and the onset is not linear in the gain, so the "
        "maps do not measure it" +
        std::string(direct ? "; the PD-mean control case does." : ".");
  return f;
}

Finding mean_gain_finding(const MeanGainFact& m, const std::optional<DelayFact>& d,
                          const std::optional<PhysicalUnits>& u) {
  Finding f;
  f.id = "mean-gain";
  f.status = FindingStatus::beyond_paper;  // the paper changes mean gain and modulation together
  const std::string baseline = d ? d->baseline : std::string("PD");
  const std::string modulated = d ? d->modulated : std::string("TVS");
  const double share = 100.0 * m.share;
  f.sentence = "The higher mean gain alone explains " + fixed(share, 0) + "% of the delay: " + m.label + " (" +
               baseline + " at the " + modulated + " mean gain p = P1 = " + fixed(m.mean_gain, 2) +
               ") stays synchronous up to Ω = " + speed_text(m.onset, u, 3) + "; the modulation P2 cos Ωτ " +
               (std::abs(m.modulation_shift) < 5e-4
                    ? std::string("adds almost nothing (") + signed_fixed(m.modulation_shift, 4) + ")."
                    : std::string(m.modulation_shift > 0 ? "adds " : "takes away ") +
                          fixed(std::abs(m.modulation_shift), 3) + ".");
  f.numbers = {{"share_mean_gain", m.share},
               {"mean_gain_onset", m.onset},
               {"modulation_shift", m.modulation_shift},
               {"mean_gain", m.mean_gain}};
  f.quantities = {{"onset." + m.label, m.onset}, {"onset_shift.modulation", m.modulation_shift}};
  f.lead = "The higher mean gain alone explains " + fixed(share, 0) + "% of the delay (" + m.label + ": " + baseline +
           " at the " + modulated + " mean gain).";
  if (d) {
    f.quantities["onset_shift.mean_gain"] = m.onset - d->baseline_onset;
    f.quantities["onset." + d->modulated] = m.onset + m.modulation_shift;
  }
  return f;
}

Finding strike_finding(const StrikeFact& s, const PhysicalUnits* u) {
  Finding f;
  f.id = "strike-band";
  f.status = FindingStatus::beyond_paper;  // the paper never says where the rotor strikes the stator
  const std::string sweep = std::string("In the ") + (s.direction == Direction::up ? "upward" : "downward") + " sweep ";
  nlohmann::json bands = nlohmann::json::array();
  for (const StrikeFact::Entry& e : s.entries)
    bands.push_back(
        {{"controller", e.label}, {"from", e.band.from}, {"to", e.band.to}, {"width", e.width}, {"bands", e.bands}});
  f.numbers = {{"direction", to_string(s.direction)}, {"bands", bands}};
  if (s.entries.empty()) {
    f.sentence = sweep + "no controller strikes the stator.";
    return f;
  }
  // Controllers whose widest bands coincide are named together.
  std::vector<std::pair<std::vector<std::string>, const StrikeFact::Entry*>> groups;
  for (const StrikeFact::Entry& e : s.entries) {
    auto same = std::find_if(groups.begin(), groups.end(), [&](const auto& g) {
      return std::abs(g.second->band.from - e.band.from) < 1e-9 && std::abs(g.second->band.to - e.band.to) < 1e-9;
    });
    if (same != groups.end())
      same->first.push_back(e.label);
    else
      groups.push_back({{e.label}, &e});
  }
  const auto& first = groups.front();
  f.sentence = sweep + join_labels(first.first) + (first.first.size() > 1 ? " strike" : " strikes") +
               " the stator over Ω ≈ " + band_text(first.second->band.from, first.second->band.to, u);
  if (groups.size() > 1) {
    const auto& last = groups.back();
    const double ratio = last.second->width > 0 ? first.second->width / last.second->width : 0.0;
    f.sentence += std::string(", a band ") + (ratio >= 1.05 ? fixed(ratio, 1) + " times as wide as " : "as wide as ") +
                  join_labels(last.first) + "'s " + band_text(last.second->band.from, last.second->band.to, u);
    f.numbers["width_ratio"] = ratio;
    for (std::size_t i = 1; i + 1 < groups.size(); ++i)
      f.sentence += "; " + join_labels(groups[i].first) + " over " +
                    band_text(groups[i].second->band.from, groups[i].second->band.to, u);
  } else if (!s.never_struck.empty()) {
    f.sentence +=
        ", while " + join_labels(s.never_struck) + (s.never_struck.size() > 1 ? " never strike" : " never strikes");
  }
  int more = 0;
  for (const StrikeFact::Entry& e : s.entries) more += e.bands - 1;
  if (more > 0)
    f.sentence +=
        " (widest bands; " + std::to_string(more) + " narrower struck band" + (more > 1 ? "s" : "") + " elsewhere)";
  f.sentence += ".";
  return f;
}

Finding detail_finding(const DetailFact& d, const std::optional<PhysicalUnits>& u) {
  Finding f;
  f.id = "detail-speed";
  std::vector<std::string> agree, disagree;
  nlohmann::json entries = nlohmann::json::array();
  for (const DetailFact::Entry& e : d.entries) {
    const bool same = e.ours == e.expected;
    const std::string ours = e.ours ? e.ours->label() : "";
    entries.push_back({{"controller", e.label},
                       {"paper", e.expected.label()},
                       {"ours", ours},
                       {"strike_tau", e.strike_tau ? nlohmann::json(*e.strike_tau) : nlohmann::json()}});
    if (same) {
      agree.push_back(e.label);
      continue;
    }
    std::string what =
        e.label + (e.strike_tau ? " strikes the stator at τ = " + time_text(*e.strike_tau, u, 1) : " is " + ours) +
        " where the paper shows " +
        (e.expected.synchronous() ? std::string("a synchronous response") : "a " + e.expected.label() + " response");
    disagree.push_back(what);
  }
  f.status = disagree.empty() ? FindingStatus::reproduced
             : agree.empty()  ? FindingStatus::differs
                              : FindingStatus::partly;
  f.sentence = "At the paper's detail speed Ω = " + speed_text(d.omega, u, 2);
  const std::string figs = figures_text(d.paper_figures);
  if (!figs.empty()) f.sentence += " (" + figs + ")";
  f.sentence += ", ";
  if (!agree.empty()) {
    f.sentence += join_labels(agree) + (agree.size() > 1 ? " respond" : " responds") + " as the paper shows";
    if (!disagree.empty()) f.sentence += ", but ";
  }
  f.sentence += join_labels(disagree) + ".";
  f.numbers = {{"omega", d.omega}, {"controllers", entries}};
  return f;
}

Finding claims_finding(const ClaimTally& t) {
  Finding f;
  f.id = "claims";
  const int total = t.reproduced + t.partly + t.not_found;
  f.status = t.reproduced == total          ? FindingStatus::reproduced
             : t.reproduced + t.partly == 0 ? FindingStatus::differs
                                            : FindingStatus::partly;
  f.sentence = "Of the paper's " + std::to_string(total) + " stated regimes, " + std::to_string(t.reproduced) +
               " reproduced, " + std::to_string(t.partly) + " partly, " + std::to_string(t.not_found) +
               " not found in our upward sweeps (the claims table says which).";
  f.numbers = {{"reproduced", t.reproduced}, {"partly", t.partly}, {"not_found", t.not_found}, {"total", total}};
  return f;
}

// "Stability margin (ISO 14839-3): PD zone D (peak |S| 65.1, 36.3 dB), …": each controller's zone as the
// machine view states it (output/machine.cpp), from the harmonic sensitivity for a periodic (TVS) loop.
std::string margin_text(const MarginFact& m) {
  std::string s = "Stability margin (ISO 14839-3): ";
  for (std::size_t i = 0; i < m.entries.size(); ++i) {
    const MarginFact::Entry& e = m.entries[i];
    s += (i ? ", " : "") + e.label + " zone " + std::string(1, e.zone) + " (peak |S| " +
         (std::isfinite(e.peak) ? fixed(e.peak, 1) + ", " + fixed(20.0 * std::log10(e.peak), 1) + " dB"
                                : std::string("∞: the linearised loop is unstable at a sweep speed")) +
         (e.harmonic ? ", harmonic" : "") + ")";
  }
  return s;
}

// "0.50–0.66, 0.70 and 2 more": at most three bands, the rest counted.
std::string bands_list(const std::vector<const EnvelopeBand*>& bands, const PhysicalUnits* u) {
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < bands.size() && i < 3; ++i)
    parts.push_back(speed_or_band(bands[i]->from, bands[i]->to, u));
  if (bands.size() > 3) parts.push_back(std::to_string(bands.size() - 3) + " more");
  return join_labels(parts);
}

Finding envelope_finding(const EnvelopeFact& e, const PhysicalUnits* u, const std::optional<MarginFact>& margin) {
  Finding f;
  f.id = "operating-envelope";
  f.status = FindingStatus::beyond_paper;  // the paper sweeps; it never asks which attractors coexist
  std::vector<std::string> parts, nowhere;
  nlohmann::json controllers = nlohmann::json::array();
  for (const EnvelopeFact::Entry& entry : e.entries) {
    std::vector<const EnvelopeBand*> none, partly;
    const EnvelopeBand* worst = nullptr;
    for (const EnvelopeBand& b : entry.bands) {
      if (b.verdict == EnvelopeVerdict::no_safe_attractor) none.push_back(&b);
      if (b.verdict == EnvelopeVerdict::safe_if_reached) {
        partly.push_back(&b);
        if (!worst || b.worst_unsafe.fraction > worst->worst_unsafe.fraction) worst = &b;
      }
    }
    if (!none.empty()) nowhere.push_back(entry.label + " at Ω ≈ " + bands_list(none, u));
    std::string text = entry.label;
    if (none.empty())
      text += " has a safe attractor at every census speed";
    else
      text += " has no safe attractor at Ω ≈ " + bands_list(none, u);
    if (worst)
      text += std::string(none.empty() ? ", " : "; ") + "over " + bands_list(partly, u) +
              " some starts strike (at worst " + basin_text(worst->worst_unsafe) +
              ", at Ω = " + speed_text(worst->worst_unsafe_omega, units_of(u), 3) + ")";
    else if (!none.empty())
      text += " and is safe elsewhere";
    parts.push_back(text);
    nlohmann::json bands = nlohmann::json::array();
    for (const EnvelopeBand& b : entry.bands)
      bands.push_back({{"from", b.from},
                       {"to", b.to},
                       {"verdict", to_string(b.verdict)},
                       {"unsafe_fraction", b.worst_unsafe.fraction}});
    controllers.push_back({{"controller", entry.label}, {"bands", bands}});
  }
  f.sentence = "Where the machine may run (" + std::to_string(e.starts) + " starts per speed, r ≤ " +
               length_text(e.position_radius, units_of(u), 2) + ", |v| ≤ " + fixed(e.velocity_bound, 2) +
               ", Ω = " + band_text(e.from, e.to, u) + "): ";
  for (std::size_t i = 0; i < parts.size(); ++i) f.sentence += (i ? "; " : "") + parts[i];
  if (margin) f.sentence += ". " + margin_text(*margin);
  f.sentence += ".";
  f.lead = nowhere.empty() ? "Every controller has a safe attractor at every census speed."
                           : "The machine may not run where no start settles safely: " + join_labels(nowhere) + ".";
  if (nowhere.size() < e.entries.size() && !nowhere.empty())
    f.lead.insert(f.lead.size() - 1, "; the others have a safe attractor at every census speed");
  f.numbers = {{"starts", e.starts},
               {"position_radius", e.position_radius},
               {"velocity_bound", e.velocity_bound},
               {"from", e.from},
               {"to", e.to},
               {"controllers", controllers}};
  return f;
}

Finding hysteresis_finding(const HysteresisFact& h, const PhysicalUnits* u) {
  Finding f;
  f.id = "hysteresis";
  f.status = FindingStatus::beyond_paper;
  if (h.controllers == 0) {
    f.sentence = "Sweeping up and down gives the same regimes at every speed: no hysteresis.";
    f.numbers = {{"controllers", 0}};
    return f;
  }
  f.sentence = "The regime depends on the sweep direction: " + h.label + " over Ω ≈ " +
               band_text(h.band.from, h.band.to, u) + " is " + to_string(h.band.up) + " sweeping up and " +
               to_string(h.band.down) + " sweeping down" +
               (h.controllers > 1 ? " (the widest of " + std::to_string(h.controllers) + " controllers with hysteresis)"
                                  : std::string());
  if (h.safe_census)
    f.sentence +=
        "; the strike there is the sweep's start rule, not the machine: the census finds a safe attractor "
        "at Ω ≈ " +
        speed_or_band(h.safe_census->from, h.safe_census->to, u);
  f.sentence += ".";
  f.numbers = {
      {"controller", h.label},          {"from", h.band.from},         {"to", h.band.to}, {"up", to_string(h.band.up)},
      {"down", to_string(h.band.down)}, {"controllers", h.controllers}};
  return f;
}

}  // namespace

std::vector<Finding> word_findings(const FindingFacts& facts, std::size_t max_findings) {
  std::vector<Finding> in_order;  // kind order: the review's reading order when nothing contradicts the paper
  const PhysicalUnits* units = facts.units ? &*facts.units : nullptr;
  if (facts.envelope) in_order.push_back(envelope_finding(*facts.envelope, units, facts.margin));
  if (facts.delay) in_order.push_back(delay_finding(*facts.delay, facts.units));
  if (facts.transients && !facts.transients->runup.empty())
    in_order.push_back({"runup",
                        FindingStatus::beyond_paper,
                        facts.transients->runup,
                        nlohmann::json::object(),
                        {},
                        facts.transients->runup_lead});
  if (facts.mean_gain) in_order.push_back(mean_gain_finding(*facts.mean_gain, facts.delay, facts.units));
  if (facts.maps) in_order.push_back(map_finding(*facts.maps, facts.mean_gain.has_value()));
  if (facts.strike) in_order.push_back(strike_finding(*facts.strike, units));
  if (facts.margin && !facts.envelope) {  // without a census envelope the margin is a finding of its own
    Finding margin{"stability-margin",
                   FindingStatus::beyond_paper,
                   margin_text(*facts.margin) + ".",
                   nlohmann::json::object(),
                   {},
                   {}};
    for (const MarginFact::Entry& e : facts.margin->entries)
      margin.numbers[e.label] = {{"zone", std::string(1, e.zone)}, {"peak", number_or_null(e.peak)}};
    in_order.push_back(std::move(margin));
  }
  if (facts.detail) in_order.push_back(detail_finding(*facts.detail, facts.units));
  if (facts.transients && !facts.transients->drop.empty())
    in_order.push_back({"drop", FindingStatus::beyond_paper, facts.transients->drop, nlohmann::json::object(), {}, {}});
  if (facts.claims) in_order.push_back(claims_finding(*facts.claims));
  if (facts.hysteresis) in_order.push_back(hysteresis_finding(*facts.hysteresis, units));
  std::vector<Finding> ranked;
  auto take = [&](auto&& which) {
    for (Finding& f : in_order)
      if (!f.id.empty() && which(f)) {
        ranked.push_back(std::move(f));
        f.id.clear();
      }
  };
  take([](const Finding& f) { return f.id == "operating-envelope"; });
  take([](const Finding& f) { return f.id == "onset-delay"; });
  take([](const Finding& f) { return f.id == "runup"; });
  take([](const Finding& f) { return f.status == FindingStatus::differs; });
  take([](const Finding&) { return true; });
  if (ranked.size() > max_findings) ranked.resize(max_findings);
  const std::vector<std::string> conflicts = conflicting_quantities(ranked);
  WHIRL_ASSERT(conflicts.empty(), "two findings state different values of one quantity: " + conflicts.front());
  return ranked;
}

std::vector<std::string> conflicting_quantities(const std::vector<Finding>& findings) {
  std::map<std::string, std::pair<double, std::string>> first;  // quantity → (value, finding id)
  std::vector<std::string> out;
  for (const Finding& f : findings)
    for (const auto& [name, value] : f.quantities) {
      const auto [at, fresh] = first.try_emplace(name, value, f.id);
      if (fresh) continue;
      const double scale = std::max({1.0, std::abs(value), std::abs(at->second.first)});
      if (std::abs(value - at->second.first) > 1e-9 * scale)
        out.push_back(name + ": " + round_trip_text(at->second.first) + " (" + at->second.second + ") against " +
                      round_trip_text(value) + " (" + f.id + ")");
    }
  return out;
}

}  // namespace whirl
