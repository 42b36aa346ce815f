// One small figure of every 2D kind, named by its kind_name (comparison figures compare-<kind>), for checks that must
// hold whatever the kind (journal presets, legends). FigureKinds.Every2DKindHasASampleFigure checks that every 2D kind
// of figure/figure_kinds.hpp's table is here.
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "figure/builders.hpp"
#include "figure/census_figures.hpp"
#include "figure/machine_figures.hpp"
#include "figure/strike_figures.hpp"
#include "figure/transient_figures.hpp"

namespace whirl::test {

inline std::vector<std::pair<std::string, Figure>> every_2d_figure(Preset preset, const std::string& label = "PD") {
  const ControllerLook pd = controller_look(0, label), tvs = controller_look(1, "TVS");
  std::vector<std::pair<std::string, Figure>> out;
  BifurcationInput bif{.controller = pd, .onset = 0.42};
  for (int i = 0; i <= 120; ++i) {
    const double w = 0.1 + 1.9 * i / 120.0;  // ends exactly on a tick (2.0), as sweeps do
    const int points = w < 0.42 ? 1 : 12;
    for (int k = 0; k < points; ++k) {
      bif.omega.push_back(w);
      bif.value.push_back(w < 0.42 ? 0.1 + 0.2 * w : 0.3 * std::sin(1.7 * k + 3 * w));
      bif.response_class.push_back(parse_response_class(w < 0.42 ? "period-1" : "quasi-periodic"));
    }
  }
  bif.bifurcations = {{0.4203, "Neimark–Sacker"}};
  out.emplace_back("bifurcation-x", bifurcation_figure(bif, preset, {{0.38, 0.8}}));
  BifurcationInput bif_y = bif;
  bif_y.coordinate = SectionCoordinate::y;
  bif_y.branches = {{{0.1, 0.42}, {0.12, 0.184}, true, 1}, {{0.42, 0.8}, {0.184, 0.26}, false, 1}};
  out.emplace_back("bifurcation-y", bifurcation_figure(bif_y, preset));
  BifurcationInput bif2 = bif;
  bif2.controller = tvs;
  out.emplace_back("compare-bifurcation-x", comparison_bifurcation_figure({bif, bif2}, preset));
  OrbitInput orbit{.controller = pd, .omega = 0.475, .clearance = 0.5};
  for (int i = 0; i < 400; ++i)
    orbit.x.push_back(0.49 * std::cos(i * 0.05)), orbit.y.push_back(0.49 * std::sin(i * 0.05));
  orbit.section_x = {0.49}, orbit.section_y = {0};
  out.emplace_back("orbit", orbit_figure(orbit, preset));
  StrikeInput strike{.controller = pd, .omega = 0.55, .strike_tau = 40};
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.1 * i, r = 0.02 + 0.96 * t / 40;
    strike.tau.push_back(t), strike.x.push_back(r * std::cos(t)), strike.y.push_back(r * std::sin(t));
  }
  out.emplace_back("radius", strike_radius_figure(strike, preset));
  SpectrumInput spec{.controller = pd, .omega = 0.475};
  for (int i = 0; i <= 600; ++i)
    spec.frequency.push_back(3.0 * i / 600), spec.power_db.push_back(-90 + 5 * std::sin(i));
  spec.peaks = {{0.475, -4, "Ω"}, {0.19, -30, "2Ω/5"}, {2.375, -60, "5Ω"}};
  out.emplace_back("spectrum", spectrum_figure(spec, preset));
  SpectrumInput full = spec;
  full.frequency.clear(), full.power_db.clear();
  for (int i = -600; i <= 600; ++i) full.frequency.push_back(3.0 * i / 600), full.power_db.push_back(-90);
  full.peaks = {{0.475, -4, "Ω"}, {-0.475, -40, "−Ω"}};
  out.emplace_back("full-spectrum", full_spectrum_figure(full, preset));
  WaterfallInput waterfall{.controller = pd, .levels = 4, .bins = 60};
  for (int i = 0; i < 6; ++i) {
    const double w = 0.3 + 0.1 * i;
    waterfall.slices.push_back({w, {-1.0, -w, 0.0, w, 1.0}, {-90.0, -40.0, -80.0, -5.0, -90.0}});
  }
  out.emplace_back("waterfall", waterfall_figure(waterfall, preset));
  PoincareInput poincare{.controller = pd, .omega = 0.475, .plane = PoincarePlane::both, .clearance = 0.5};
  for (int k = 0; k < 300; ++k)
    poincare.x.push_back(0.3 * std::cos(k)), poincare.y.push_back(0.3 * std::sin(k)),
        poincare.xdot.push_back(0.2 * std::sin(k));
  out.emplace_back("poincare", poincare_figure(poincare, preset));
  RegimeStripInput regimes{
      .rows = {{pd,
                Direction::up,
                {{0.1, 0.42, parse_response_class("period-1")}, {0.42, 2.0, parse_response_class("quasi-periodic")}},
                0.42},
               {tvs,
                Direction::up,
                {{0.1, 0.7, parse_response_class("period-1")}, {0.7, 2.0, parse_response_class("chaotic")}},
                0.7}},
      .paper = {{{0.42, 0.46, parse_response_class("period-2")}}},
      .omega_range = Extent{0.1, 2.0}};
  out.emplace_back("regimes", regime_strip_figure(regimes, preset));
  ContactInput contact{.curves = {{pd, {0.2, 0.5, 0.8}, {0.3, 0.52, 0.6}, {0, 0.3, 0.5}},
                                  {tvs, {0.2, 0.5, 0.8}, {0.2, 0.4, 0.55}, {0, 0, 0.2}}},
                       .clearance = 0.5};
  out.emplace_back("contact", contact_figure(contact, preset));
  MathieuInput mathieu{.controller = tvs,
                       .omega = {1.0, 1.5, 2.0},
                       .p2 = {0, 0.1},
                       .max_multiplier = {0.9, 1.1, 0.9, 0.9, 1.2, 0.9},
                       .study_p2 = 0.05};
  out.emplace_back("mathieu", mathieu_figure(mathieu, preset));
  MultipliersInput multipliers{.curves = {{pd, false, {0.2, 0.3, 0.4}, {0.5, 0.7, 0.95}},
                                          {pd, true, {0.2, 0.3, 0.4, 0.5}, {0.5, 0.7, 0.95, 1.2}}}};
  out.emplace_back("multipliers", multipliers_figure(multipliers, preset));
  const ResponseClass p1 = parse_response_class("period-1"), qp = parse_response_class("quasi-periodic");
  BasinChartInput basins{.controller = pd,
                         .omegas = {0.3, 0.4, 0.5},
                         .layers = {{"struck the stator", parse_response_class("struck-stator"), 0, {0, 0.25, 0.5}},
                                    {"period-1", p1, 0, {1, 0.5, 0.25}},
                                    {"quasi-periodic", qp, 0, {0, 0.25, 0.25}}},
                         .onset = 0.42};
  out.emplace_back("basins", basin_chart_figure(basins, preset));
  BasinSliceInput slice{.controller = pd, .Omega = 0.55, .x = {-0.3, -0.1, 0.1, 0.3}, .y = {-0.3, -0.1, 0.1, 0.3}};
  slice.layers = {basins.layers[1], basins.layers[2]};
  slice.panels = {{0, 0, {0, 0, 1, 1, 0, 0, 1, 1, 0, 1, 1, -1, 0, 0, 0, 1}}};
  out.emplace_back("basin-slice", basin_slice_figure(slice, preset));
  SensitivityInput sensitivity;
  for (const auto& [look, peak] : {std::pair{pd, 1.2}, std::pair{tvs, 1.5}}) {
    SensitivityCurve curve{.controller = look, .label = look.label, .style = look.line};
    for (int i = 1; i <= 100; ++i) {
      const double w = 0.03 * i;
      curve.omega.push_back(w), curve.gain.push_back(1.0 + 2.0 / (1.0 + 25 * (w - peak) * (w - peak)));
    }
    sensitivity.curves.push_back(curve);
  }
  out.emplace_back("sensitivity", sensitivity_figure(sensitivity, preset));
  LoadsInput loads{
      .curves = {{pd, {0.2, 0.4, 0.6}, {0, 0.02, std::nan("")}, {1.1, 1.8, std::nan("")}, {0.55}, {1.6}, {0.01}},
                 {tvs, {0.2, 0.4, 0.6}, {0, 0, 0.01}, {1.2, 1.5, 2.1}, {0.55}, {1.4}, {0}}}};
  out.emplace_back("loads", loads_figure(loads, preset));
  CurrentHistoryInput currents{.controller = pd, .omega = 0.55};
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.1 * i, ix = 0.4 * std::cos(0.55 * t), iy = 0.4 * std::sin(0.55 * t);
    currents.tau.push_back(t);
    currents.coil[0].push_back(1 - ix), currents.coil[1].push_back(1 + ix);
    currents.coil[2].push_back(1 - iy), currents.coil[3].push_back(1 + iy);
  }
  out.emplace_back("currents", current_history_figure(currents, preset));
  RunupRadiusInput runup{.controller = pd};
  runup.steady = {{"up", {0.2, 0.4, 0.6}, {0.05, 0.3, std::nan("")}}, {"down", {0.6, 0.4, 0.2}, {0.4, 0.3, 0.05}}};
  runup.ramps = {{1e-3, {0.2, 0.4, 0.55}, {0.05, 0.35, 1.0}, 0.55, false},
                 {1e-3, {0.6, 0.4}, {0.4, 0.2}, std::nan(""), true}};
  out.emplace_back("runup", runup_radius_figure(runup, preset));
  SpectrogramInput spectrogram{.controller = pd, .rate = 1e-3};
  for (int i = 0; i < 8; ++i) {
    const double mid = 0.3 + 0.05 * i;
    spectrogram.columns.push_back({.omega_from = mid - 0.04,
                                   .omega_to = mid + 0.04,
                                   .omega_mid = mid,
                                   .bin_width = 0.05,
                                   .frequency = {-mid, 0.0, 0.5, mid, 2 * mid},
                                   .power_db = {-60.0, -75.0, -40.0, -20.0, -45.0}});
  }
  out.emplace_back("runup-spectrogram", runup_spectrogram_figure(spectrogram, preset));
  DropInput drop{.controller = pd, .omega = 0.55, .tau_drop = 5};
  for (int i = 0; i < 200; ++i) {
    const double t = 0.1 * i, r = t < 5 ? 0.1 : std::min(0.52, 0.1 + 0.1 * (t - 5));
    drop.tau.push_back(t), drop.x.push_back(r * std::cos(t)), drop.y.push_back(r * std::sin(t));
    drop.contact_force.push_back(r > 0.5 ? 0.2 * (r - 0.5) : 0.0);
  }
  drop.settled = "rolling";
  out.emplace_back("drop-orbit", drop_orbit_figure(drop, preset));
  out.emplace_back("drop-time", drop_time_figure(drop, preset));
  return out;
}

}  // namespace whirl::test
