// The report's tables (data/*.csv) that are not a figure's own series: every sweep's section points, the
// continued branches, and the grids behind the Mathieu chart, the waterfall and the regime strip.
#pragma once

#include <string>

#include "figure/builders.hpp"
#include "model/units.hpp"
#include "pipeline/runs.hpp"

namespace whirl {

// Every section point of one sweep (data/<controller>-sweep-<dir>.csv); `whirl sweep --format csv` prints
// the same rows, so the two never disagree. Ω and the points with 10 significant digits. With the machine's
// units the rows go on with omega_rpm, omega_hz, x_um, y_um (each the nondimensional value times its scale).
std::string sweep_table_csv(const ChainResult& chain, bool header = true, const PhysicalUnits* units = nullptr);

// The stability pass's continued branches (data/<controller>-branch.csv): one row per arc point, in arc
// order — branch (0 the period-1 branch, 1, 2, … the period-2 branches off its period doublings), period,
// omega, x, y (the section point), max_multiplier (largest |Floquet multiplier| of the period-n map),
// stable (1 or 0). 10 significant digits.
std::string branch_table_csv(const StabilityPass& pass);

// The Mathieu chart's data are its grid, not the shaded cells: one row per (Ω, P2) with the largest multiplier
// modulus and whether it exceeds 1.
std::string mathieu_csv(const MathieuInput& in, const std::string& caption);

// The waterfall's data are the spectra it colours, inside its frequency window (|frequency| ≤ max_frequency);
// a struck speed has one row with empty frequency and power.
std::string waterfall_csv(const WaterfallInput& in, double max_frequency, const std::string& caption);

// The regime strip's data are its intervals, not the drawn rows: one row per regime run of each sweep, each
// grid speed owning the half-way interval to its neighbours. `params` names the rotor's parameters.
std::string regimes_csv(const StudyResults& results, const std::string& params);

// The bands of one sweep: runs of one response class, each speed owning the half-way interval to its
// neighbours, so the bands tile the swept range.
std::vector<RegimeBand> bands_of(const ChainResult& chain);

}  // namespace whirl
