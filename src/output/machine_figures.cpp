#include "output/machine_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/number_text.hpp"
#include "figure/machine_figures.hpp"
#include "figure/naming.hpp"
#include "model/forces.hpp"
#include "report/figure_captions.hpp"
#include "report/units_text.hpp"

namespace whirl {

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
constexpr int history_periods = 2;  // forcing periods shown in a coil-current history

ControllerLook look_at(const Study& study, std::size_t index) {
  return controller_look(index, study.controllers[index].label);
}

// ω/ω_n from 0 to `top`: uniform, plus a fine run around `peak` so that the drawn peak is the stated one.
std::vector<double> frequency_grid(double top, double peak) {
  constexpr int uniform = 200, fine = 40;
  std::vector<double> w;
  for (int k = 0; k <= uniform; ++k) w.push_back(top * k / uniform);
  const double half = 2.0 * top / uniform;
  for (int k = 0; k <= fine; ++k) {
    const double v = peak - half + 2.0 * half * k / fine;
    if (v > 0.0 && v < top) w.push_back(v);
  }
  std::sort(w.begin(), w.end());
  return w;
}

}  // namespace

void add_sensitivity_figure(const Study& study, const StudyResults&, const MachineReport& m, FigureWriter& writer,
                            FigureSet& set) {
  SensitivityInput in;
  in.zones = study.standards.sensitivity_zones;
  in.hz_per_omega = m.units ? m.units->hz_scale() : 0.0;
  double top = 2.0;
  for (const ControllerSensitivity& s : m.sensitivity) top = std::max(top, 3.0 * s.mean.omega);
  std::vector<std::string> lifted_labels;  // the controllers whose harmonic sensitivity is drawn
  for (std::size_t i = 0; i < study.controllers.size() && i < m.sensitivity.size(); ++i) {
    const ControllerSpec& c = study.controllers[i];
    const ControllerSensitivity& s = m.sensitivity[i];
    SensitivityCurve curve;
    curve.controller = look_at(study, i);
    curve.label = c.label + (s.periodic ? ", mean gain" : "");
    curve.style = curve.controller.line;
    curve.omega = frequency_grid(top, s.mean.omega);
    for (double w : curve.omega)
      curve.gain.push_back(std::abs(sensitivity(study.rotor, c.gains.mean_gain(), c.gains.d, w)));
    in.curves.push_back(curve);
    if (s.periodic && !s.omega.empty() && std::isfinite(s.lifted_max)) {
      SensitivityCurve lifted;
      lifted.controller = curve.controller;
      lifted.style = LineStyle::dash_dot;
      lifted.label = c.label + ", harmonic at Ω = " + fixed(s.lifted_at, 3);
      const double peak = harmonic_sensitivity_peak(study.rotor, c.gains, s.lifted_at, m.harmonics).omega;
      lifted.omega = frequency_grid(top, peak);
      for (double w : lifted.omega)
        lifted.gain.push_back(harmonic_sensitivity_gain(study.rotor, c.gains, s.lifted_at, w, m.harmonics));
      in.curves.push_back(lifted);
      lifted_labels.push_back(c.label);
    }
  }
  writer.add(set, sensitivity_figure(in, writer.preset()), compare_place(FigureKind::sensitivity),
             sensitivity_caption(lifted_labels, m.harmonics), true);
}

void add_loads_figure(const Study& study, const StudyResults& results, const MachineReport& m, FigureWriter& writer,
                      FigureSet& set) {
  LoadsInput in;
  in.i_max = study.rotor.saturation.i_max;
  if (m.units)
    in.current_scale = m.units->i_b, in.force_scale = m.units->force_scale(), in.rpm_per_omega = m.units->rpm_scale();
  for (std::size_t i = 0; i < results.controllers.size(); ++i) {
    const ControllerResults& r = results.controllers[i];
    LoadsCurve c;
    c.controller = look_at(study, i);
    if (const ChainResult* chain = r.main_chain())
      for (const SpeedResult& s : chain->speeds) {
        const bool hit = s.section.empty() || s.classification.response.kind == ResponseKind::struck_stator ||
                         s.classification.response.kind == ResponseKind::diverged;
        c.sweep_omega.push_back(s.Omega);
        c.sweep_contact_force.push_back(hit ? nan_value : contact_force_from_radius(study.rotor, s.max_radius));
      }
    if (i < m.sweep_loads.size() && !m.sweep_loads[i].loads.empty())
      for (const std::optional<BearingLoads>& l : m.sweep_loads[i].loads)
        c.sweep_coil_peak.push_back(l ? l->coil_max : nan_value);
    for (const DetailLoads& d : m.loads)
      if (d.controller == r.spec.name && d.loads.samples > 0) {
        c.detail_omega.push_back(d.Omega);
        c.detail_coil_peak.push_back(d.loads.coil_max);
        c.detail_contact_force.push_back(d.loads.contact_force_peak);
      }
    in.curves.push_back(c);
  }
  Figure fig = loads_figure(in, writer.preset());
  // The caption names the limit's line style as the figure draws it.
  std::string limit_style = "drawn";
  for (const Axes& axes : fig.axes)
    for (const Series& series : axes.series)
      if (const auto* line = std::get_if<MarkerLine>(&series); line && line->tag.starts_with("i_{max}"))
        limit_style = style_word(line->style);
  writer.add(set, std::move(fig), compare_place(FigureKind::loads), loads_caption(limit_style), true);
}

void add_current_histories(const Study& study, const StudyResults& results, const MachineReport& m,
                           FigureWriter& writer, FigureSet& set) {
  const int per_period = study.simulation.samples_per_period;
  for (std::size_t i = 0; i < results.controllers.size(); ++i) {
    const ControllerResults& r = results.controllers[i];
    for (const DetailResult& d : r.details) {
      const SpeedResult& s = d.speed;
      if (s.series.empty() || per_period <= 0) continue;
      CurrentHistoryInput in;
      in.controller = look_at(study, i);
      in.omega = s.Omega;
      in.i_max = study.rotor.saturation.i_max;
      if (m.units) in.current_scale = m.units->i_b, in.seconds_per_tau = m.units->time_scale();
      const std::size_t n = std::min(s.series.size(), s.series_tau.size());
      const std::size_t keep = std::min<std::size_t>(n, static_cast<std::size_t>(history_periods * per_period + 1));
      for (std::size_t k = n - keep; k < n; ++k) {
        const ControlCurrents cc = control_currents(r.spec.gains, s.Omega, s.series_tau[k], s.series[k]);
        const auto coil = coil_currents(cc);
        in.tau.push_back(s.series_tau[k]);
        for (int j = 0; j < 4; ++j) in.coil[j].push_back(coil[j]);
      }
      writer.add(set, current_history_figure(in, writer.preset()),
                 controller_place(r.spec.name, FigureKind::currents, s.Omega),
                 currents_caption(r.spec.label, s.Omega, history_periods, study.units), false);
    }
  }
}

namespace {

void label_axis(Axis& axis, const PhysicalUnits& u) {
  if (axis.label.empty() || axis.label.find("(1 = ") != std::string::npos) return;
  const std::string& k = axis.key;
  if (k == "omega" && axis.label.starts_with("Ω"))
    axis.label += " (1 = " + digit_groups(std::llround(u.rpm(1.0))) + " rpm)";
  else if (k == "frequency" && axis.label.starts_with("ω/ω_n"))
    axis.label += " (1 = " + three_digits(u.hz(1.0)) + " Hz)";
  else if ((k == "x" || k == "y" || k == "r" || k == "max_radius") && axis.label.find("g₀") != std::string::npos)
    axis.label += " (1 = " + three_digits(u.micrometres(1.0)) + " µm)";
  else if (k == "tau" && axis.label.starts_with("τ"))
    axis.label += " (1 = " + three_digits(u.seconds(1.0) * 1e3) + " ms)";
}

}  // namespace

void label_physical_axes(Figure& fig, const PhysicalUnits& units) {
  for (Axes& a : fig.axes) {
    label_axis(a.x, units);
    label_axis(a.y, units);
  }
}

}  // namespace whirl
