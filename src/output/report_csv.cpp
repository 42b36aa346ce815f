#include "output/report_csv.hpp"

#include <algorithm>
#include <cmath>

#include "base/number_text.hpp"
#include "figure/naming.hpp"

namespace whirl {

std::string sweep_table_csv(const ChainResult& chain, bool header, const PhysicalUnits* units) {
  std::string csv;
  if (header)
    csv += units ? "omega,direction,class,period,x,y,omega_rpm,omega_hz,x_um,y_um\n"
                 : "omega,direction,class,period,x,y\n";
  for (const SpeedResult& s : chain.speeds) {
    const ResponseClass& c = s.classification.response;
    std::string head;
    append_csv_number(head, s.Omega);
    head.append(",").append(to_string(chain.spec.direction)).append(",").append(c.label()).append(",");
    if (c.kind == ResponseKind::periodic) head += std::to_string(c.period);
    std::string speed_units;  // ,rpm,Hz after x, y
    if (units) {
      speed_units += ',';
      append_csv_number(speed_units, units->rpm(s.Omega));
      speed_units += ',';
      append_csv_number(speed_units, units->hz(s.Omega));
    }
    if (s.section.empty()) csv.append(head).append(",,").append(speed_units).append(units ? ",,\n" : "\n");  // struck
    for (const State& p : s.section) {
      csv.append(head).append(",");
      append_csv_number(csv, p[0]);
      csv += ',';
      append_csv_number(csv, p[1]);
      if (units) {
        csv.append(speed_units).append(",");
        append_csv_number(csv, units->micrometres(p[0]));
        csv += ',';
        append_csv_number(csv, units->micrometres(p[1]));
      }
      csv += '\n';
    }
  }
  return csv;
}

std::string branch_table_csv(const StabilityPass& pass) {
  std::string csv = "branch,period,omega,x,y,max_multiplier,stable\n";
  auto rows = [&](const ContinuedBranch& branch, int index) {
    for (const BranchPoint& p : branch.points) {
      csv.append(std::to_string(index)).append(",").append(std::to_string(branch.period)).append(",");
      for (const double v : {p.Omega, p.point[0], p.point[1], p.max_multiplier}) append_csv_number(csv, v), csv += ',';
      csv.append(p.stable ? "1\n" : "0\n");
    }
  };
  rows(pass.branch, 0);
  for (std::size_t i = 0; i < pass.doubled.size(); ++i) rows(pass.doubled[i], static_cast<int>(i) + 1);
  return csv;
}

std::string mathieu_csv(const MathieuInput& in, const std::string& caption) {
  std::string csv =
      "# " + caption + "\n# omega is the speed ratio Ω = ω/ω_n; P2 the modulation depth of the stiffness\n";
  if (in.study_p2) csv += "# study P2 = " + csv_number(*in.study_p2) + "\n";
  csv += "omega,P2,max_multiplier_modulus,unstable\n";
  const std::size_t nx = in.omega.size();
  for (std::size_t j = 0; j < in.p2.size(); ++j)
    for (std::size_t i = 0; i < nx && j * nx + i < in.max_multiplier.size(); ++i) {
      const double m = in.max_multiplier[j * nx + i];
      const bool unstable = j * nx + i < in.unstable.size() ? in.unstable[j * nx + i] : m > 1.0;
      csv += csv_number(in.omega[i]) + "," + csv_number(in.p2[j]) + "," + csv_number(m) + "," + (unstable ? "1" : "0") +
             "\n";
    }
  return csv;
}

std::string waterfall_csv(const WaterfallInput& in, double max_frequency, const std::string& caption) {
  std::string csv = "# " + caption +
                    "\n# omega is the speed ratio Ω = ω/ω_n; frequency in units of ω_n, signed "
                    "(forward whirl > 0); power in dB re g0²; rows only for |frequency| <= " +
                    csv_number(max_frequency) + " (the plotted window)\nomega,frequency_over_omega_n,power_db\n";
  for (const CascadeSlice& s : in.slices) {
    if (s.frequency.empty()) {
      csv += csv_number(s.omega) + ",,\n";
      continue;
    }
    for (std::size_t k = 0; k < std::min(s.frequency.size(), s.power_db.size()); ++k)
      if (std::fabs(s.frequency[k]) <= max_frequency && std::isfinite(s.power_db[k]))
        csv += csv_number(s.omega) + "," + csv_number(s.frequency[k]) + "," + csv_number(s.power_db[k]) + "\n";
  }
  return csv;
}

std::vector<RegimeBand> bands_of(const ChainResult& chain) {
  std::vector<RegimeBand> bands;
  const auto& speeds = chain.speeds;
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    // Each speed owns the half-way interval to its neighbours, so bands tile the swept range.
    const double lo = i == 0 ? speeds[i].Omega : 0.5 * (speeds[i - 1].Omega + speeds[i].Omega);
    const double hi = i + 1 == speeds.size() ? speeds[i].Omega : 0.5 * (speeds[i].Omega + speeds[i + 1].Omega);
    const ResponseClass& cls = speeds[i].classification.response;
    if (!bands.empty() && bands.back().response_class == cls)
      bands.back().to = hi;
    else
      bands.push_back({lo, hi, cls});
  }
  return bands;
}

std::string regimes_csv(const StudyResults& results, const std::string& params) {
  std::string csv =
      "# Response class against the speed ratio omega = Ω = ω/ω_n, per controller and sweep direction.\n"
      "# Each grid speed owns the half-way interval to its neighbours. " +
      params +
      ".\n"
      "controller,direction,omega_from,omega_to,class\n";
  for (const ControllerResults& r : results.controllers)
    for (const ChainResult& chain : r.chains)
      for (const RegimeBand& b : bands_of(chain))
        csv += r.spec.name + "," + to_string(chain.spec.direction) + "," + format_omega(b.from) + "," +
               format_omega(b.to) + "," + b.response_class.label() + "\n";
  return csv;
}

}  // namespace whirl
