// The machine's view of a report's results (docs/interfaces.md, "Units, bearing loads and the AMB standards"):
// the bearing loads at each detail speed and along the sweeps, the ISO 14839-3 sensitivity of each controller's
// linearised loop and the ISO 14839-2 vibration zones along the sweeps. Read from results the report already
// computes (the sweeps, the detail runs' time series, the Mathieu check) plus cheap linear algebra; in the study's
// physical units when it has a [units] table, nondimensional otherwise.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/bearing_loads.hpp"
#include "analysis/sensitivity.hpp"
#include "pipeline/runs.hpp"

namespace whirl {

struct DetailLoads {  // one controller at one detail speed
  std::string controller, label;
  double Omega = 0.0;
  std::string response;  // the class label
  bool struck = false;   // struck the stator: the loads are those of the recorded series up to it (often none)
  BearingLoads loads;
};

// A run of consecutive sweep speeds in one zone ('A' … 'D'), first and last grid speed.
struct ZoneRange {
  char zone = 'A';
  double from = 0.0, to = 0.0;
};

struct ControllerZones {  // ISO 14839-2 along one controller's main sweep, from its largest radius per speed
  std::string controller, label;
  std::string direction;
  std::vector<double> omega, radius_over_clearance;  // per sweep speed; a struck speed counts as ∞ (zone D)
  std::vector<char> zone;
  std::vector<ZoneRange> ranges;
  std::optional<ZoneRange> widest_ab;  // the widest run of consecutive speeds in zone A or B
};

// The loads along one controller's main sweep: at each speed a short run from its first section point (the
// period of a periodic response, else sweep_load_periods periods); empty when the study's section phase is not 0
// (a section point is then not where a run from τ = 0 may start).
inline constexpr int sweep_load_periods = 16;
struct SweepLoads {
  std::vector<double> omega;
  std::vector<std::optional<BearingLoads>> loads;  // none: struck the stator, or no section point
};

struct ControllerSensitivity {  // ISO 14839-3
  std::string controller, label;
  bool periodic = false;  // TVS: Kp varies with τ
  SensitivityPeak mean;   // of the loop with the mean gain (PD: its own gain)
  char mean_zone = 'A';
  // TVS only: the lifted (harmonic) sensitivity peak at up to max_lifted_speeds of the sweep's speeds (evenly
  // picked); ∞ where the Mathieu check finds the linearised loop unstable (at any sweep speed, lifted_max is ∞).
  std::vector<double> omega, lifted_peak;
  double lifted_max = 0.0, lifted_at = 0.0;  // its largest value over the sweep, and where
  char lifted_zone = 'A';
  char zone = 'A';  // the zone the report states: mean_zone for PD, lifted_zone for TVS
};

struct MachineReport {
  std::optional<PhysicalUnits> units;
  std::vector<DetailLoads> loads;
  std::vector<ControllerZones> zones;
  std::vector<SweepLoads> sweep_loads;  // per controller, in study order
  std::vector<ControllerSensitivity> sensitivity;
  int harmonics = 0;
};

inline constexpr int max_lifted_speeds = 64;

// Everything above, on up to `threads` workers (the numbers do not depend on the count).
// The speed ended on the stator or diverged: its loads are those of the series up to that point.
bool speed_struck(const SpeedResult& s);

MachineReport machine_report(const Study& study, const StudyResults& results, int threads = 1);

}  // namespace whirl
