// The machine's figures in a report (report/machine.hpp): the ISO 14839-3 sensitivity and the bearing loads
// against Ω (both in the comparison), and the demanded coil currents at each detail speed (with the controller's
// detail figures).
#pragma once

#include "report/figure_writer.hpp"
#include "report/machine.hpp"

namespace whirl {

void add_machine_figures(const Study& study, const StudyResults& results, const MachineReport& machine,
                         FigureWriter& writer, FigureSet& set);

}  // namespace whirl
