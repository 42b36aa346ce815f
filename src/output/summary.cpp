#include "output/summary.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "base/number_text.hpp"
#include "figure/naming.hpp"
#include "output/map_output.hpp"
#include "output/results_json.hpp"
#include "pipeline/cache.hpp"
#include "report/bifurcation_text.hpp"
#include "report/status.hpp"
#include "study/map_study.hpp"
#include "study/run_settings.hpp"

namespace whirl {

std::vector<ParameterRow> parameter_rows(const Study& study) {
  const RotorParams& r = study.rotor;
  // The paper states U, Kc, μ, W and c; α and the gains are never given (docs/model.md, docs/calibration.md).
  std::vector<ParameterRow> rows{
      {"U", "model.U", decimal_text(r.U), "paper"},
      {"Kc", "model.Kc", decimal_text(r.Kc), "paper"},
      {"μ", "model.mu", decimal_text(r.mu), "paper"},
      {"W", "model.W", decimal_text(r.W), "paper"},
      {"c", "model.clearance", decimal_text(r.clearance), "paper"},
      {"α", "model.alpha", decimal_text(r.alpha), "calibrated (ours)"},
      {"saturation", "model.saturation", r.saturation.enabled ? "i_max = " + decimal_text(r.saturation.i_max) : "off",
       r.saturation.enabled ? "study option" : "paper (none)"},
  };
  for (const ControllerSpec& c : study.controllers) {
    const std::string source = c.calibrated ? "calibrated (ours)" : "paper";
    const std::string prefix = "controller." + c.name + ".";
    for (const StudyGain& g : study_gains(c.gains))
      rows.push_back({c.label + " " + g.name, prefix + g.name, decimal_text(g.value), source});
  }
  return rows;
}

namespace {

using nlohmann::json;

json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(); }

// Onset per direction (null when none was found, "up" and "down" always present).
json onsets_json(const ControllerResults& r) {
  json onset = json::object();
  for (std::size_t i = 0; i < r.chains.size(); ++i)
    onset[to_string(r.chains[i].spec.direction)] = r.onsets[i].found ? json(r.onsets[i].refined) : json();
  for (const char* d : {"up", "down"})
    if (!onset.contains(d)) onset[d] = nullptr;
  return onset;
}

json onset_grid_json(const ControllerResults& r) {
  json g = json::object();
  for (std::size_t i = 0; i < r.chains.size(); ++i) g[to_string(r.chains[i].spec.direction)] = onset_json(r.onsets[i]);
  return g;
}

json intervals_by_direction_json(const ControllerResults& r) {
  json by_direction = json::object();
  for (const ChainResult& chain : r.chains)
    by_direction[to_string(chain.spec.direction)] = intervals_json(regime_intervals(chain));
  return by_direction;
}

// The intervals of the upward chain, else of the first one.
json intervals_first_json(const ControllerResults& r, const json& by_direction) {
  json intervals = json::array();
  for (std::size_t i = 0; i < r.chains.size(); ++i)
    if (i == 0 || r.chains[i].spec.direction == Direction::up)
      intervals = by_direction[to_string(r.chains[i].spec.direction)];
  return intervals;
}

json gains_json(const ControllerGains& g) {
  json out = json::object();
  for (const StudyGain& gain : study_gains(g)) out[gain.name] = gain.value;
  return out;
}

json mathieu_json(const MathieuSweep& m) {
  json unstable = json::array();
  for (const OmegaRange& u : m.unstable_ranges) unstable.push_back({{"from", u.lo}, {"to", u.hi}});
  return {{"stable", m.stable},
          {"max_multiplier", m.max_multiplier},
          {"omega_at_max", m.Omega_at_max},
          {"unstable_ranges", unstable}};
}

json bifurcations_json(const ControllerResults& r) {
  json list = json::array();
  if (r.stability)
    for (const Bifurcation& b : r.stability->bifurcations)
      list.push_back({{"omega", b.Omega},
                      {"type", to_string(b.type)},
                      {"multiplier", {b.multiplier.real(), b.multiplier.imag()}},
                      {"angle", b.angle},
                      {"note", bifurcation_note(b)},
                      {"bracket", b.bracket}});
  return list;
}

json stability_json(const ControllerResults& r) {
  if (!r.stability || !r.stability->ran) return json();
  const StabilityPass& s = *r.stability;
  return {{"from", s.start_Omega},
          {"to", s.end_Omega},
          {"branch_points", s.branch.points.size()},
          {"branch_stop", to_string(s.branch.stop)},
          {"branch_stop_omega", s.branch.stop_Omega},
          {"doubled_branches", s.doubled.size()},
          {"rhs_evaluations", s.stats.rhs_evaluations}};
}

json details_json(const ControllerResults& r) {
  json list = json::array();
  for (const DetailResult& d : r.details) {
    const json speed = speed_json(d.speed);  // what `whirl orbit` prints for the same speed
    list.push_back({{"omega", d.speed.Omega},
                    {"class", d.speed.classification.response.label()},
                    {"period", speed["period"]},
                    {"multipliers", speed["multipliers"]},
                    {"max_radius", speed["max_radius"]},
                    {"struck_tau", speed["struck_tau"]},
                    {"evidence", d.speed.classification.evidence},
                    {"peaks", peaks_json(d.peaks)}});
  }
  return list;
}

json controller_json(const ControllerResults& r) {
  const json by_direction = intervals_by_direction_json(r);
  return {{"kind", to_string(r.spec.gains.kind)},
          {"label", r.spec.label},
          {"gains", gains_json(r.spec.gains)},
          {"calibrated", r.spec.calibrated},
          {"onset", onsets_json(r)},
          {"onset_grid", onset_grid_json(r)},
          {"intervals", intervals_first_json(r, by_direction)},
          {"intervals_by_direction", by_direction},
          {"mathieu", mathieu_json(r.mathieu)},
          {"bifurcations", bifurcations_json(r)},
          {"stability", stability_json(r)},
          {"details", details_json(r)}};
}

json controllers_json(const StudyResults& results) {
  json controllers = json::object();
  for (const ControllerResults& r : results.controllers) controllers[r.spec.name] = controller_json(r);
  return controllers;
}

// What the paper states: its onsets and delay.
json paper_json(const Study& study) {
  json onsets = json::object();
  for (const auto& [name, value] : study.paper.onset) onsets[name] = value;
  return {{"onset", onsets}, {"delay", optional_json(study.paper.delay)}};
}

json differences_json(const Comparison& comparison) {
  json onsets = json::object();
  for (const OnsetComparison& o : comparison.onsets)
    if (o.difference) onsets[o.controller] = *o.difference;
  return {{"onset", onsets}, {"delay", optional_json(comparison.delay_difference)}};
}

json claims_json(const Comparison& comparison, const StatusReport& status) {
  json claims = json::array();
  for (const ClaimVerdict& v : comparison.claims) {
    std::string claim_status = to_string(CheckStatus::not_compared);
    for (const Check& c : status.checks)
      if (c.id == regime_check_id(v.claim)) claim_status = to_string(c.status);
    claims.push_back({{"controller", v.claim.controller},
                      {"from", v.claim.from},
                      {"to", v.claim.to},
                      {"class", v.claim.cls.label()},
                      {"source", v.claim.source},
                      {"verdict", to_string(v.verdict)},
                      {"fraction", v.fraction},
                      {"speeds", v.speeds},
                      {"found", v.found},
                      {"status", claim_status}});
  }
  return claims;
}

json split_json(const Comparison& comparison) {
  if (!comparison.split) return nullptr;
  return {{"controller", comparison.split->mean_gain_controller},
          {"onset", comparison.split->mean_gain_onset},
          {"share_mean_gain", comparison.split->share_mean_gain},
          {"share_modulation", 1.0 - comparison.split->share_mean_gain}};
}

json comparison_json(const Study& study, const Comparison& comparison, const StatusReport& status) {
  return {{"baseline", comparison.baseline},
          {"modulated", comparison.modulated},
          {"delay", optional_json(comparison.delay)},
          {"paper", paper_json(study)},
          {"differences", differences_json(comparison)},
          {"claims", claims_json(comparison, status)},
          {"mean_gain_split", split_json(comparison)},
          {"sentences", comparison.sentences}};
}

json parameters_json(const Study& study) {
  json parameters = json::array();
  for (const ParameterRow& p : parameter_rows(study))
    parameters.push_back({{"symbol", p.symbol}, {"key", p.key}, {"value", p.value}, {"source", p.source}});
  return parameters;
}

json figures_json(const FigureSet& figures) {
  json list = json::array();
  for (const ReportFigure& f : figures.figures) list.push_back(f.id);
  return list;
}

json missing_figures_json(const FigureSet& figures) {
  json missing = json::array();
  for (const MissingFigure& m : figures.missing) missing.push_back({{"file", m.file}, {"reason", m.reason}});
  return missing;
}

json findings_json(const Comparison& comparison) {
  json findings = json::array();
  for (const Finding& f : comparison.findings)
    findings.push_back(
        {{"id", f.id}, {"status", to_string(f.status)}, {"sentence", f.sentence}, {"numbers", f.numbers}});
  return findings;
}

// Per regime, the speed bands a direction's sweep found in it.
json direction_envelope_json(const DirectionEnvelope& d) {
  json regimes = json::object();
  for (Regime regime : {Regime::synchronous, Regime::non_synchronous, Regime::struck}) {
    json bands = json::array();
    for (const SpeedBand& b : d.bands(regime)) bands.push_back({{"from", b.from}, {"to", b.to}, {"speeds", b.speeds}});
    regimes[to_string(regime)] = bands;
  }
  return regimes;
}

// The attractor census's verdict bands, with the worst unsafe basin fraction of each and where it is.
json census_envelope_json(const CensusEnvelope& c) {
  json bands = json::array();
  for (const EnvelopeBand& b : c.bands)
    bands.push_back({{"from", b.from},
                     {"to", b.to},
                     {"verdict", to_string(b.verdict)},
                     {"speeds", b.speeds},
                     {"unsafe_fraction", b.worst_unsafe.fraction},
                     {"unsafe_low", b.worst_unsafe.low},
                     {"unsafe_high", b.worst_unsafe.high},
                     {"unsafe_omega", b.worst_unsafe_omega}});
  return {{"starts", c.starts},
          {"position_radius", c.position_radius},
          {"velocity_bound", c.velocity_bound},
          {"radius_limit", c.limits.radius_limit},
          {"contact_limit", c.limits.contact_limit},
          {"bands", bands}};
}

json envelope_json(const Comparison& comparison) {
  json envelope = json::object();
  for (const ControllerEnvelope& e : comparison.envelope) {
    json by_direction = json::object();
    for (const DirectionEnvelope& d : e.directions) by_direction[to_string(d.direction)] = direction_envelope_json(d);
    json hysteresis = json::array();
    for (const HysteresisBand& h : e.hysteresis)
      hysteresis.push_back({{"from", h.from}, {"to", h.to}, {"up", to_string(h.up)}, {"down", to_string(h.down)}});
    envelope[e.controller] = {{"directions", by_direction}, {"hysteresis", hysteresis}};
    if (e.census) envelope[e.controller]["census"] = census_envelope_json(*e.census);
  }
  return envelope;
}

bool drawn(const FigureSet& figures, const std::string& id) {
  return std::any_of(figures.figures.begin(), figures.figures.end(), [&](const ReportFigure& f) { return f.id == id; });
}

json paper_figures_json(const Comparison& comparison, const FigureSet& figures) {
  json list = json::array();
  for (const PaperFigureAnswer& a : comparison.paper_figures) {
    json ids = json::array();
    for (const std::string& id : a.figure_ids)
      if (drawn(figures, id)) ids.push_back(id);
    list.push_back({{"number", a.figure.number},
                    {"shows", to_string(a.figure.shows)},
                    {"controller", a.figure.controller},
                    {"omega", optional_json(a.figure.omega)},
                    {"paper_class", a.figure.cls ? a.figure.cls->label() : ""},
                    {"our_class", a.our_class ? a.our_class->label() : ""},
                    {"verdict", to_string(a.verdict)},
                    {"found", a.found},
                    {"figures", ids},
                    {"strike_tau", optional_json(a.strike_tau)}});
  }
  return list;
}

// The study's [[map]]s (docs/maps.md): each as `whirl map --format json` prints it, with its figure's id.
json maps_json(const StudyResults& results, const FigureSet& figures) {
  json maps = json::array();
  for (const MapResult& m : results.maps) {
    json entry = map_json(m);
    const std::string id = map_stem(m.spec.controller, m.spec.param.field);
    entry["figure"] = drawn(figures, id) ? json(id) : json();
    entry["study_value"] = optional_json(m.study_value);
    maps.push_back(entry);
  }
  return maps;
}

// What moves the onset, computed from the maps.
json attribution_json(const Comparison& comparison) {
  if (!comparison.map_attribution) return nullptr;
  const MapAttribution& a = *comparison.map_attribution;
  // Shifts, share and verdict only for steps inside the fits' values (NaN is written as null).
  return {{"mean_map", a.mean_map},
          {"modulation_map", a.modulation_map},
          {"verdict", a.result.steps_inside ? json(to_string(a.result.verdict)) : json()},
          {"steps_inside", a.result.steps_inside},
          {"mean_range", {a.result.mean_fit.value_from, a.result.mean_fit.value_to}},
          {"modulation_range", {a.result.modulation_fit.value_from, a.result.modulation_fit.value_to}},
          {"mean_slope", a.result.mean_slope},
          {"modulation_slope", a.result.modulation_slope},
          {"mean_step", a.result.mean_step},
          {"modulation_step", a.result.modulation_step},
          {"mean_shift", a.result.mean_shift},
          {"modulation_shift", a.result.modulation_shift},
          {"mean_share", a.result.mean_share},
          {"sentence", a.result.sentence}};
}

json study_json(const Study& study) {
  return {{"name", study.name},
          {"title", study.title},
          {"file", study.path.filename().string()},
          {"overrides", study.overrides}};
}

json sweep_json(const SweepSpec& sweep) {
  return {{"from", sweep.from},
          {"to", sweep.to},
          {"count", sweep.count},
          {"directions", direction_names(sweep.directions)},
          {"section_points", sweep.section_points},
          {"onset_tol", sweep.onset_tol}};
}

// The wall time of the sweeps (chains and onset bisection) that decided each check: a controller's onset
// and regimes its chains, the delay both controllers'. 0 for a chain reused from the cache is what it cost.
json check_seconds_json(const StatusReport& status, const StudyResults& results, const Comparison& comparison) {
  const auto chain_seconds = [&](const std::string& controller) {
    double total = 0.0;
    for (const ControllerResults& r : results.controllers)
      if (r.spec.name == controller)
        for (const ChainResult& chain : r.chains) total += chain.seconds;
    return total;
  };
  json seconds = json::object();
  for (const Check& c : status.checks) {
    double s = 0.0;
    if (c.kind == CheckKind::delay) {
      s = chain_seconds(comparison.baseline) + chain_seconds(comparison.modulated);
    } else {
      for (const ControllerResults& r : results.controllers)
        if (c.id == "onset." + r.spec.name || c.id.rfind("regime." + r.spec.name + ".", 0) == 0)
          s = chain_seconds(r.spec.name);
    }
    seconds[c.id] = s;
  }
  return seconds;
}

json provenance_json(const Provenance& provenance, json check_seconds) {
  json seconds = json::object();
  for (const auto& [stage, s] : provenance.seconds) seconds[stage] = s;
  return {{"version", provenance.version},
          {"commit", provenance.commit},
          {"numerics_revision", numerics_revision},
          {"date", provenance.date},
          {"machine", provenance.machine},
          {"threads", provenance.threads},
          {"seconds", seconds},
          {"check_seconds", std::move(check_seconds)}};
}

}  // namespace

json summary_json(const Study& study, const StudyResults& results, const Comparison& comparison,
                  const FigureSet& figures, const Provenance& provenance, int handout_pages) {
  const StatusReport& status = comparison.status;
  return {{"findings", findings_json(comparison)},
          {"schema_version", summary_schema_version},
          {"status", status_json(status)},
          {"study", study_json(study)},
          {"controllers", controllers_json(results)},
          {"comparison", comparison_json(study, comparison, status)},
          {"envelope", envelope_json(comparison)},
          {"paper_figures", paper_figures_json(comparison, figures)},
          {"maps", maps_json(results, figures)},
          {"onset_attribution", attribution_json(comparison)},
          {"parameters", parameters_json(study)},
          {"sweep", sweep_json(study.sweep)},
          {"figures", figures_json(figures)},
          {"missing_figures", missing_figures_json(figures)},
          {"handout_pages", handout_pages},
          {"provenance", provenance_json(provenance, check_seconds_json(status, results, comparison))}};
}

}  // namespace whirl
