#include "output/census_output.hpp"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "output/results_json.hpp"

namespace whirl {

namespace {

nlohmann::json state_json(const State& s) { return nlohmann::json::array({s[0], s[1], s[2], s[3]}); }

nlohmann::json basin_json(const BasinInterval& b) {
  return {{"fraction", b.fraction}, {"low", b.low}, {"high", b.high}};
}

nlohmann::json attractor_json(const CensusAttractor& a) {
  nlohmann::json orbit = nlohmann::json::array(), multipliers = nlohmann::json::array();
  for (const State& p : a.orbit) orbit.push_back(state_json(p));
  for (const auto& m : a.multipliers) multipliers.push_back({m.real(), m.imag()});
  nlohmann::json j = {{"attractor", a.id},
                      {"class", a.response.label()},
                      {"period", a.response.kind == ResponseKind::periodic ? nlohmann::json(a.response.period)
                                                                           : nlohmann::json(nullptr)},
                      {"basin", basin_json(a.basin)},
                      {"sampled_hits", a.sampled_hits},
                      {"starts", a.starts},
                      {"max_radius", a.max_radius},
                      {"contact_fraction", a.contact_fraction},
                      {"lyapunov", number_or_null(a.lyapunov)},
                      {"first_struck_tau", number_or_null(a.first_struck_tau)},
                      {"orbit", orbit},
                      {"multipliers", multipliers}};
  return j;
}

}  // namespace

std::string census_csv(const CensusResult& census) {
  std::ostringstream out;
  out.precision(10);
  out << "omega,attractor,class,period,basin_fraction,basin_low,basin_high,max_radius,contact_fraction,starts\n";
  for (const SpeedCensus& s : census.speeds)
    for (const CensusAttractor& a : s.attractors) {
      out << s.Omega << ',' << a.id << ',' << a.response.label() << ',';
      if (a.response.kind == ResponseKind::periodic) out << a.response.period;
      out << ',' << a.basin.fraction << ',' << a.basin.low << ',' << a.basin.high << ',' << a.max_radius << ','
          << a.contact_fraction << ',' << a.starts.size() << '\n';
    }
  return out.str();
}

nlohmann::json census_json(const CensusResult& census) {
  const CensusSettings& c = census.settings;
  nlohmann::json speeds = nlohmann::json::array();
  for (const SpeedCensus& s : census.speeds) {
    nlohmann::json attractors = nlohmann::json::array(), starts = nlohmann::json::array();
    for (const CensusAttractor& a : s.attractors) attractors.push_back(attractor_json(a));
    for (std::size_t i = 0; i < s.starts.size(); ++i) {
      const CensusStartResult& r = s.results[i];
      starts.push_back({{"origin", s.starts[i].origin},
                        {"sampled", s.starts[i].sampled},
                        {"state", state_json(s.starts[i].state)},
                        {"attractor", r.attractor},
                        {"captured", r.captured},
                        {"periods", r.periods},
                        {"struck_tau", number_or_null(r.struck_tau)}});
    }
    speeds.push_back({{"omega", s.Omega},
                      {"sampled", s.sampled},
                      {"verdict", to_string(envelope_verdict(s, census.limits))},
                      {"unsafe", basin_json(unsafe_fraction(s, census.limits))},
                      {"attractors", attractors},
                      {"starts", starts}});
  }
  nlohmann::json branches = nlohmann::json::array();
  for (const AttractorBranch& b : census.branches) {
    nlohmann::json points = nlohmann::json::array();
    for (const AttractorBranchPoint& p : b.points)
      points.push_back(
          {{"omega", census.speeds[p.speed].Omega}, {"attractor", p.attractor}, {"basin", basin_json(p.basin)}});
    branches.push_back(
        {{"branch", b.id}, {"class", b.response.label()}, {"born", b.born}, {"died", b.died}, {"points", points}});
  }
  nlohmann::json bands = nlohmann::json::array();
  for (const EnvelopeBand& b : census.bands)
    bands.push_back({{"from", b.from},
                     {"to", b.to},
                     {"verdict", to_string(b.verdict)},
                     {"speeds", b.speeds},
                     {"worst_unsafe", basin_json(b.worst_unsafe)},
                     {"worst_unsafe_omega", b.worst_unsafe_omega}});
  return {{"controller", census.controller},
          {"settings",
           {{"starts", c.starts},
            {"position_radius", c.position_radius},
            {"velocity_bound", c.velocity_bound},
            {"match_tol", c.match_tol},
            {"capture_radius", c.capture_radius},
            {"capture_periods", c.capture_periods},
            {"cell_size", c.cell_size},
            {"cloud_match", c.cloud_match},
            {"branch_tol", c.branch_tol},
            {"batch", CensusSettings::batch},
            {"radius_limit", census.limits.radius_limit},
            {"contact_limit", census.limits.contact_limit}}},
          {"speeds", speeds},
          {"branches", branches},
          {"envelope", bands}};
}

}  // namespace whirl
