#include "pipeline/machine_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/parallel.hpp"
#include "model/forces.hpp"

namespace whirl {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::vector<ZoneRange> runs_of(const std::vector<double>& omega, const std::vector<char>& zone) {
  std::vector<ZoneRange> out;
  for (std::size_t i = 0; i < omega.size(); ++i) {
    if (!out.empty() && out.back().zone == zone[i])
      out.back().to = omega[i];
    else
      out.push_back({zone[i], omega[i], omega[i]});
  }
  return out;
}

ControllerZones zones_of(const Study& study, const ControllerResults& r) {
  ControllerZones z;
  z.controller = r.spec.name, z.label = r.spec.label;
  const ChainResult* chain = r.main_chain();
  if (!chain) return z;
  z.direction = to_string(chain->spec.direction);
  for (const SpeedResult& s : chain->speeds) {
    const double v = s.section.empty() || speed_struck(s) ? inf : s.max_radius / study.rotor.clearance;
    z.omega.push_back(s.Omega);
    z.radius_over_clearance.push_back(v);
    z.zone.push_back(zone_of(v, study.standards.vibration_zones));
  }
  z.ranges = runs_of(z.omega, z.zone);
  // The widest run of consecutive speeds in zone A or B (continuous operation).
  std::optional<ZoneRange> current;
  for (std::size_t i = 0; i < z.omega.size(); ++i) {
    if (z.zone[i] == 'A' || z.zone[i] == 'B') {
      if (!current) current = ZoneRange{'B', z.omega[i], z.omega[i]};
      current->to = z.omega[i];
      if (!z.widest_ab || current->to - current->from > z.widest_ab->to - z.widest_ab->from) z.widest_ab = current;
    } else {
      current.reset();
    }
  }
  return z;
}

ControllerSensitivity sensitivity_of(const Study& study, const ControllerResults& r, int threads) {
  ControllerSensitivity s;
  s.controller = r.spec.name, s.label = r.spec.label;
  const ControllerGains& g = r.spec.gains;
  s.periodic = time_varying(g.kind);
  s.mean = sensitivity_peak(study.rotor, g.mean_gain(), g.d);
  s.mean_zone = zone_of(s.mean.peak, study.standards.sensitivity_zones);
  s.zone = s.mean_zone;
  const std::vector<MathieuResult>& points = r.mathieu.points;
  if (!s.periodic || points.empty()) return s;
  // Up to max_lifted_speeds speeds, evenly picked, both ends included.
  const std::size_t n = points.size(), picked = std::min<std::size_t>(n, max_lifted_speeds);
  std::vector<std::size_t> at;
  for (std::size_t k = 0; k < picked; ++k) at.push_back(picked == 1 ? 0 : k * (n - 1) / (picked - 1));
  s.omega.resize(picked);
  s.lifted_peak.resize(picked);
  parallel_for(static_cast<int>(picked), threads, [&](int k) {
    const MathieuResult& m = points[at[k]];
    s.omega[k] = m.Omega;
    s.lifted_peak[k] =
        m.stable ? harmonic_sensitivity_peak(study.rotor, g, m.Omega, study.standards.sensitivity_harmonics).peak : inf;
  });
  for (std::size_t k = 0; k < picked; ++k)
    if (k == 0 || s.lifted_peak[k] > s.lifted_max) s.lifted_max = s.lifted_peak[k], s.lifted_at = s.omega[k];
  for (const MathieuResult& m : points)  // an unstable speed between the picked ones: no margin there
    if (!m.stable && std::isfinite(s.lifted_max)) s.lifted_max = inf, s.lifted_at = m.Omega;
  s.lifted_zone = zone_of(s.lifted_max, study.standards.sensitivity_zones);
  s.zone = s.lifted_zone;
  return s;
}

SweepLoads sweep_loads_of(const Study& study, const ControllerResults& r, int threads) {
  SweepLoads out;
  const ChainResult* chain = r.main_chain();
  if (!chain || study.simulation.section_phase != 0.0) return out;
  const std::size_t n = chain->speeds.size();
  out.omega.resize(n);
  out.loads.resize(n);
  parallel_for(static_cast<int>(n), threads, [&](int i) {
    const SpeedResult& s = chain->speeds[i];
    out.omega[i] = s.Omega;
    if (s.section.empty() || speed_struck(s)) return;
    const ResponseClass& c = s.classification.response;
    const int periods = c.kind == ResponseKind::periodic ? c.period : sweep_load_periods;
    const BearingLoads l =
        orbit_loads(study.rotor, r.spec.gains, s.Omega, s.section.front(), periods, study.simulation);
    if (l.samples > 0) out.loads[i] = l;
  });
  return out;
}

// "1.23" or, with units, "1.23 (2.46 A)".

}  // namespace

bool speed_struck(const SpeedResult& s) {
  return s.classification.response.kind == ResponseKind::struck_stator ||
         s.classification.response.kind == ResponseKind::diverged;
}

MachineReport machine_report(const Study& study, const StudyResults& results, int threads) {
  MachineReport m;
  m.units = study.units;
  m.harmonics = study.standards.sensitivity_harmonics;
  for (const ControllerResults& r : results.controllers) {
    for (std::size_t i = 0; i < r.details.size(); ++i) {
      const SpeedResult& s = r.details[i].speed;
      DetailLoads d;
      d.controller = r.spec.name, d.label = r.spec.label;
      d.Omega = s.Omega;
      d.response = s.classification.response.label();
      d.struck = speed_struck(s);
      d.loads = bearing_loads(study.rotor, r.spec.gains, s.Omega, s.series_tau, s.series);
      m.loads.push_back(d);
    }
    m.zones.push_back(zones_of(study, r));
    m.sweep_loads.push_back(sweep_loads_of(study, r, threads));
    m.sensitivity.push_back(sensitivity_of(study, r, threads));
  }
  return m;
}

}  // namespace whirl
