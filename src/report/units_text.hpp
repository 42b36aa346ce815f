// Numbers as the report states them, with the machine's units beside the nondimensional value when the study
// has a [units] table (docs/model.md, "State and units"): "0.564 (1,703 rpm)", "0.98 g0 (490 µm)". Without
// units each is the nondimensional text alone. One formatter per kind of quantity, so every table and
// sentence that states a speed states it the same way.
#pragma once

#include <optional>
#include <string>

#include "model/units.hpp"

namespace whirl {

// Three significant digits: 0.0123, 1.23, 123, 10.0 (from 9.996); at 1,000 and above the whole number with
// digit groups (12,345); 0 as "0", +∞ as "∞", −∞ and NaN as "—".
std::string three_digits(double value);
// "0.564" or "0.564 (1,703 rpm)": a speed ratio Ω with `decimals` decimals.
std::string speed_text(double Omega, const std::optional<PhysicalUnits>& units, int decimals = 3);
// "0.475" or "0.475 (1,434 rpm)": a speed ratio as figure names write it (decimal_text, the shortest exact form).
std::string omega_text(double Omega, const std::optional<PhysicalUnits>& units);
// "0.73–1.51" or "0.73–1.51 (2,205–4,560 rpm)"; one speed when both ends print the same.
std::string speed_band_text(double from, double to, const std::optional<PhysicalUnits>& units, int decimals = 2);
// "0.10 < Ω < 0.42" or "0.10 < Ω < 0.42 (302–1,268 rpm)": an open interval of speeds as the paper states it.
std::string speed_interval_text(double from, double to, const std::optional<PhysicalUnits>& units);
// "0.001" or "0.001 (955 rpm/s)": a ramp rate |dΩ/dτ|.
std::string rate_text(double rate, const std::optional<PhysicalUnits>& units);
// "0.02–0.03" or "0.02–0.03 (19,100–28,600 rpm/s)": a bracket of ramp rates.
std::string rate_band_text(double from, double to, const std::optional<PhysicalUnits>& units);
// "0.98" or "0.98 (490 µm)": a length in g0; with `decimals` ≥ 0 x has that many decimals ("0.50 (250 µm)").
std::string length_text(double x, const std::optional<PhysicalUnits>& units, int decimals = -1);
// "0.047" or "0.047 (23.5 N)": a force in m ω_n² g0.
std::string force_text(double F, const std::optional<PhysicalUnits>& units);
// "120" or "120 (0.379 s)": a time τ; with `decimals` ≥ 0 τ has that many decimals ("25.6 (0.0809 s)").
std::string time_text(double tau, const std::optional<PhysicalUnits>& units, int decimals = -1);

}  // namespace whirl
