// The machine's view of a report's results as the report writes it: data/loads.csv and the sweep-loads tables,
// the page's machine section, summary.json's "bearing" object, the handout's blocks, and the physical columns
// of `whirl orbit` and `whirl sweep` (the numbers themselves: pipeline/machine_report.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "pipeline/machine_report.hpp"
#include "render/pdf_document.hpp"

namespace whirl {

// data/loads.csv: one row per controller and detail speed (nondimensional; with units, physical columns too).
std::string loads_csv(const Study& study, const MachineReport& machine);
// data/<controller>-sweep-loads.csv: per sweep speed of the main chain, the largest radius, the zone, the peak
// penetration and contact force (from the largest radius), the contact fraction, and the coil-current demand
// and magnet force of the short run (SweepLoads).
std::string sweep_loads_csv(const Study& study, const ControllerResults& r, const ControllerZones& zones,
                            const SweepLoads& loads = {});

// The report's data/ files of the machine: loads.csv and <controller>-sweep-loads.csv.
struct MachineTable {
  std::string file;  // "loads.csv"
  std::string text;
  std::string what;  // for the page's list
};
std::vector<MachineTable> machine_tables(const Study& study, const StudyResults& results, const MachineReport& machine);

// The page's "machine" context (templates/partials/machine.mustache, with the tables as downloads) and
// summary.json's "bearing" object.
nlohmann::json machine_context(const Study& study, const MachineReport& machine,
                               const std::vector<MachineTable>& tables = {});
nlohmann::json machine_summary(const Study& study, const MachineReport& machine);
// The handout's front-sheet blocks of the machine: the ISO 14839-3 margin and ISO 14839-2 zones per controller,
// and the bearing loads at the detail speeds, with the same cells as the page (machine_context).
std::vector<SheetBlock> machine_sheet_blocks(const Study& study, const MachineReport& machine);

// A speed's physical values (`whirl sweep --format json` and `whirl orbit --format json` with [units], key
// "physical"): omega_rpm, omega_hz, max_radius_um, penetration_peak_um and contact_force_peak_N (from the largest
// radius), struck_s (the strike's time in seconds, or null).
nlohmann::json physical_speed_json(const PhysicalUnits& units, const RotorParams& rotor, const SpeedResult& speed);

// `whirl orbit --format csv` with [units]: the columns after tau,x,y,vx,vy — time in s, displacement in µm,
// velocity in m/s and the control currents i_x, i_y in A — and one row's values (with a leading comma).
inline const std::string physical_series_header = "t_s,x_um,y_um,vx_m_s,vy_m_s,i_x_A,i_y_A";
std::string physical_series_row(const PhysicalUnits& units, const ControllerGains& gains, double Omega, double tau,
                                const State& s);

// The loads of one speed as JSON (`whirl orbit --format json` with [units]): nondimensional and physical.
nlohmann::json loads_json(const BearingLoads& loads, const RotorParams& rotor, const PhysicalUnits* units);

}  // namespace whirl
