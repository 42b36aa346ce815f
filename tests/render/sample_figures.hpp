// One small figure of every 2D kind, for checks that must hold whatever the kind (journal presets, legends).
#pragma once

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "figure/builders.hpp"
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
  BifurcationInput bif2 = bif;
  bif2.controller = tvs;
  out.emplace_back("compare-bifurcation-x", comparison_bifurcation_figure({bif, bif2}, preset));
  OrbitInput orbit{.controller = pd, .omega = 0.475, .clearance = 0.5};
  for (int i = 0; i < 400; ++i)
    orbit.x.push_back(0.49 * std::cos(i * 0.05)), orbit.y.push_back(0.49 * std::sin(i * 0.05));
  orbit.section_x = {0.49}, orbit.section_y = {0};
  out.emplace_back("orbit", orbit_figure(orbit, preset));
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
