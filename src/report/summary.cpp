#include "report/summary.hpp"

#include <algorithm>

#include "base/number_text.hpp"
#include "figure/naming.hpp"
#include "report/bifurcation_text.hpp"
#include "report/map_study.hpp"
#include "report/results_json.hpp"
#include "report/status.hpp"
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
    if (c.gains.kind == ControllerKind::pd) {
      rows.push_back({c.label + " p", prefix + "p", decimal_text(c.gains.p), source});
    } else {
      rows.push_back({c.label + " P1", prefix + "P1", decimal_text(c.gains.P1), source});
      rows.push_back({c.label + " P2", prefix + "P2", decimal_text(c.gains.P2), source});
    }
    rows.push_back({c.label + " d", prefix + "d", decimal_text(c.gains.d), source});
  }
  return rows;
}

nlohmann::json summary_json(const Study& study, const StudyResults& results, const Comparison& comparison,
                            const FigureSet& figures, const Provenance& provenance, int handout_pages) {
  nlohmann::json controllers = nlohmann::json::object();
  for (const ControllerResults& r : results.controllers) {
    nlohmann::json onset = nlohmann::json::object();
    nlohmann::json by_direction = nlohmann::json::object();
    nlohmann::json intervals = nlohmann::json::array();
    for (std::size_t i = 0; i < r.chains.size(); ++i) {
      const std::string d = to_string(r.chains[i].spec.direction);
      onset[d] = r.onsets[i].found ? nlohmann::json(r.onsets[i].refined) : nlohmann::json();
      by_direction[d] = intervals_json(regime_intervals(r.chains[i]));
      if (i == 0 || r.chains[i].spec.direction == Direction::up) intervals = by_direction[d];
    }
    for (const char* d : {"up", "down"})
      if (!onset.contains(d)) onset[d] = nullptr;
    nlohmann::json unstable = nlohmann::json::array();
    for (const OmegaRange& u : r.mathieu.unstable_ranges) unstable.push_back({{"from", u.lo}, {"to", u.hi}});
    controllers[r.spec.name] = {
        {"kind", to_string(r.spec.gains.kind)},
        {"label", r.spec.label},
        {"gains", r.spec.gains.kind == ControllerKind::pd
                      ? nlohmann::json{{"p", r.spec.gains.p}, {"d", r.spec.gains.d}}
                      : nlohmann::json{{"P1", r.spec.gains.P1}, {"P2", r.spec.gains.P2}, {"d", r.spec.gains.d}}},
        {"calibrated", r.spec.calibrated},
        {"onset", onset},
        {"onset_grid", [&] {
           nlohmann::json g = nlohmann::json::object();
           for (std::size_t i = 0; i < r.chains.size(); ++i)
             g[to_string(r.chains[i].spec.direction)] = onset_json(r.onsets[i]);
           return g;
         }()},
        {"intervals", intervals},
        {"intervals_by_direction", by_direction},
        {"mathieu", {{"stable", r.mathieu.stable}, {"max_multiplier", r.mathieu.max_multiplier},
                     {"omega_at_max", r.mathieu.Omega_at_max}, {"unstable_ranges", unstable}}},
        {"bifurcations", [&] {
           nlohmann::json list = nlohmann::json::array();
           if (r.stability)
             for (const Bifurcation& b : r.stability->bifurcations)
               list.push_back({{"omega", b.Omega}, {"type", to_string(b.type)}, {"multiplier", {b.multiplier.real(), b.multiplier.imag()}},
                               {"angle", b.angle}, {"note", bifurcation_note(b)}, {"bracket", b.bracket}});
           return list;
         }()},
        {"stability", r.stability && r.stability->ran
                          ? nlohmann::json{{"from", r.stability->start_Omega}, {"to", r.stability->end_Omega},
                                           {"branch_points", r.stability->branch.points.size()},
                                           {"branch_stop", to_string(r.stability->branch.stop)},
                                           {"branch_stop_omega", r.stability->branch.stop_Omega},
                                           {"doubled_branches", r.stability->doubled.size()},
                                           {"rhs_evaluations", r.stability->stats.rhs_evaluations}}
                          : nlohmann::json()},
        {"details", [&] {
           nlohmann::json list = nlohmann::json::array();
           for (const DetailResult& d : r.details)
             list.push_back({{"omega", d.speed.Omega}, {"class", d.speed.classification.response.label()},
                             {"evidence", d.speed.classification.evidence},
                             {"peaks", peaks_json(d.peaks)}});
           return list;
         }()}};
  }
  nlohmann::json paper = nlohmann::json::object();
  nlohmann::json differences = nlohmann::json::object();
  nlohmann::json paper_onsets = nlohmann::json::object();
  for (const auto& [name, value] : study.paper.onset) paper_onsets[name] = value;
  paper["onset"] = paper_onsets;
  paper["delay"] = study.paper.delay ? nlohmann::json(*study.paper.delay) : nlohmann::json();
  nlohmann::json onset_differences = nlohmann::json::object();
  for (const OnsetComparison& o : comparison.onsets)
    if (o.difference) onset_differences[o.controller] = *o.difference;
  differences["onset"] = onset_differences;
  differences["delay"] = comparison.delay_difference ? nlohmann::json(*comparison.delay_difference) : nlohmann::json();
  const StatusReport status = assess_claims(study, comparison);
  nlohmann::json claims = nlohmann::json::array();
  for (const ClaimVerdict& v : comparison.claims) {
    std::string claim_status = to_string(CheckStatus::not_compared);
    for (const Check& c : status.checks)
      if (c.id == regime_check_id(v.claim)) claim_status = to_string(c.status);
    claims.push_back({{"controller", v.claim.controller},
                      {"from", v.claim.from},
                      {"to", v.claim.to},
                      {"class", v.claim.cls},
                      {"source", v.claim.source},
                      {"verdict", to_string(v.verdict)},
                      {"fraction", v.fraction},
                      {"speeds", v.speeds},
                      {"found", v.found},
                      {"status", claim_status}});
  }
  nlohmann::json split = nullptr;
  if (comparison.split)
    split = {{"controller", comparison.split->mean_gain_controller},
             {"onset", comparison.split->mean_gain_onset},
             {"share_mean_gain", comparison.split->share_mean_gain},
             {"share_modulation", 1.0 - comparison.split->share_mean_gain}};
  nlohmann::json parameters = nlohmann::json::array();
  for (const ParameterRow& p : parameter_rows(study))
    parameters.push_back({{"symbol", p.symbol}, {"key", p.key}, {"value", p.value}, {"source", p.source}});
  nlohmann::json figure_list = nlohmann::json::array();
  for (const ReportFigure& f : figures.figures) figure_list.push_back(f.id);
  nlohmann::json missing = nlohmann::json::array();
  for (const MissingFigure& m : figures.missing) missing.push_back({{"file", m.file}, {"reason", m.reason}});
  nlohmann::json findings = nlohmann::json::array();
  for (const Finding& f : comparison.findings)
    findings.push_back(
        {{"id", f.id}, {"status", to_string(f.status)}, {"sentence", f.sentence}, {"numbers", f.numbers}});
  nlohmann::json envelope = nlohmann::json::object();
  for (const ControllerEnvelope& e : comparison.envelope) {
    nlohmann::json by_direction = nlohmann::json::object();
    for (const DirectionEnvelope& d : e.directions) {
      nlohmann::json regimes = nlohmann::json::object();
      for (Regime regime : {Regime::synchronous, Regime::non_synchronous, Regime::struck}) {
        nlohmann::json bands = nlohmann::json::array();
        for (const SpeedBand& b : d.bands(regime))
          bands.push_back({{"from", b.from}, {"to", b.to}, {"speeds", b.speeds}});
        regimes[to_string(regime)] = bands;
      }
      by_direction[to_string(d.direction)] = regimes;
    }
    nlohmann::json hysteresis = nlohmann::json::array();
    for (const HysteresisBand& h : e.hysteresis)
      hysteresis.push_back({{"from", h.from}, {"to", h.to}, {"up", to_string(h.up)}, {"down", to_string(h.down)}});
    envelope[e.controller] = {{"directions", by_direction}, {"hysteresis", hysteresis}};
  }
  nlohmann::json paper_figures = nlohmann::json::array();
  for (const PaperFigureAnswer& a : comparison.paper_figures) {
    nlohmann::json ids = nlohmann::json::array();
    for (const std::string& id : a.figure_ids)
      for (const ReportFigure& f : figures.figures)
        if (f.id == id) ids.push_back(id);
    paper_figures.push_back({{"number", a.figure.number},
                             {"shows", to_string(a.figure.shows)},
                             {"controller", a.figure.controller},
                             {"omega", a.figure.omega ? nlohmann::json(*a.figure.omega) : nlohmann::json()},
                             {"paper_class", a.figure.cls},
                             {"our_class", a.our_class},
                             {"verdict", to_string(a.verdict)},
                             {"found", a.found},
                             {"figures", ids},
                             {"strike_tau", a.strike_tau ? nlohmann::json(*a.strike_tau) : nlohmann::json()}});
  }
  // The study's [[map]]s (docs/maps.md): each as `whirl map --format json` prints it, with its figure's id,
  // and what moves the onset, computed from them.
  nlohmann::json maps = nlohmann::json::array();
  for (const MapResult& m : results.maps) {
    nlohmann::json entry = map_json(m);
    const std::string id = map_stem(m.spec.controller, map_param_name(m.spec.key));
    const bool drawn =
        std::any_of(figures.figures.begin(), figures.figures.end(), [&](const ReportFigure& f) { return f.id == id; });
    entry["figure"] = drawn ? nlohmann::json(id) : nlohmann::json();
    entry["study_value"] = m.study_value ? nlohmann::json(*m.study_value) : nlohmann::json();
    maps.push_back(entry);
  }
  nlohmann::json attribution = nullptr;
  if (comparison.map_attribution) {
    const MapAttribution& a = *comparison.map_attribution;
    attribution = {{"mean_map", a.mean_map},
                   {"modulation_map", a.modulation_map},
                   {"verdict", a.result.verdict},
                   {"mean_slope", a.result.mean_slope},
                   {"modulation_slope", a.result.modulation_slope},
                   {"mean_step", a.result.mean_step},
                   {"modulation_step", a.result.modulation_step},
                   {"mean_shift", a.result.mean_shift},
                   {"modulation_shift", a.result.modulation_shift},
                   {"mean_share", a.result.mean_share},
                   {"sentence", a.result.sentence}};
  }
  nlohmann::json seconds = nlohmann::json::object();
  for (const auto& [stage, s] : provenance.seconds) seconds[stage] = s;
  return {{"findings", findings},
          {"schema_version", summary_schema_version},
          {"status", status_json(status)},
          {"study",
           {{"name", study.name},
            {"title", study.title},
            {"file", study.path.filename().string()},
            {"overrides", study.overrides}}},
          {"controllers", controllers},
          {"comparison",
           {{"baseline", comparison.baseline},
            {"modulated", comparison.modulated},
            {"delay", comparison.delay ? nlohmann::json(*comparison.delay) : nlohmann::json()},
            {"paper", paper},
            {"differences", differences},
            {"claims", claims},
            {"mean_gain_split", split},
            {"sentences", comparison.sentences}}},
          {"envelope", envelope},
          {"paper_figures", paper_figures},
          {"maps", maps},
          {"onset_attribution", attribution},
          {"parameters", parameters},
          {"sweep",
           {{"from", study.sweep.from},
            {"to", study.sweep.to},
            {"count", study.sweep.count},
            {"directions", direction_names(study.sweep.directions)},
            {"section_points", study.sweep.section_points},
            {"onset_tol", study.sweep.onset_tol}}},
          {"figures", figure_list},
          {"missing_figures", missing},
          {"handout_pages", handout_pages},
          {"provenance",
           {{"version", provenance.version},
            {"commit", provenance.commit},
            {"date", provenance.date},
            {"machine", provenance.machine},
            {"threads", provenance.threads},
            {"seconds", seconds}}}};
}

}  // namespace whirl
