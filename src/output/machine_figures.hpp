// The machine's figures in a report (output/machine.hpp): the ISO 14839-3 sensitivity and the bearing loads
// against Ω (both in the comparison, and on the handout), and the demanded coil currents at each detail speed (with the
// controller's detail figures).
#pragma once

#include "output/figure_writer.hpp"
#include "output/machine.hpp"

namespace whirl {

// The builders of the kinds sensitivity and loads (compare-sensitivity, compare-loads) and currents (one per
// controller and detail speed with a steady orbit), run by make_figures (output/report_figures.cpp).
void add_sensitivity_figure(const Study& study, const StudyResults& results, const MachineReport& machine,
                            FigureWriter& writer, FigureSet& set);
void add_loads_figure(const Study& study, const StudyResults& results, const MachineReport& machine,
                      FigureWriter& writer, FigureSet& set);
void add_current_histories(const Study& study, const StudyResults& results, const MachineReport& machine,
                           FigureWriter& writer, FigureSet& set);

// With the study's units, every axis in Ω, ω/ω_n, a length / g0 or τ also says what 1 is in rpm, Hz, µm or ms:
// "Ω = ω/ω_n (1 = 3,020 rpm)". Axes that already give it are left alone.
void label_physical_axes(Figure& fig, const PhysicalUnits& units);

}  // namespace whirl
