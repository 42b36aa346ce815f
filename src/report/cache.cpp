#include "report/cache.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <mutex>
#include <sstream>
#include <thread>

namespace whirl {

ResultCache::ResultCache(std::optional<std::filesystem::path> directory) : directory_(std::move(directory)) {
  if (directory_) {
    std::error_code ignored;
    std::filesystem::create_directories(*directory_, ignored);
  }
}

std::string ResultCache::key_of(const nlohmann::json& inputs) {
  nlohmann::json keyed = inputs;
  keyed["numerics_revision"] = numerics_revision;
  const std::string text = keyed.dump();  // keys sorted, doubles round-trip exactly
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(hash));
  return out;
}

std::optional<nlohmann::json> ResultCache::load(const std::string& key) const {
  if (!directory_) return std::nullopt;
  std::ifstream in(*directory_ / (key + ".cbor"), std::ios::binary);
  if (!in) return std::nullopt;
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  nlohmann::json value = nlohmann::json::from_cbor(bytes, true, false);
  if (value.is_discarded() || !value.contains("payload")) return std::nullopt;
  ++hits_;
  return value["payload"];
}

void ResultCache::store(const std::string& key, const nlohmann::json& value) const {
  if (!directory_) return;
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(nlohmann::json{{"payload", value}});
  std::ostringstream name;
  name << key << ".cbor.tmp-" << std::this_thread::get_id();
  const auto temporary = *directory_ / name.str();
  {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) return;
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!out) return;
  }
  std::error_code ignored;
  std::filesystem::rename(temporary, *directory_ / (key + ".cbor"), ignored);
}

namespace {

nlohmann::json state_json(const State& s) { return {s[0], s[1], s[2], s[3]}; }
State state_of(const nlohmann::json& j) { return State(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>()); }

nlohmann::json states_json(const std::vector<State>& states) {
  nlohmann::json list = nlohmann::json::array();
  for (const State& s : states) list.push_back(state_json(s));
  return list;
}
std::vector<State> states_of(const nlohmann::json& j) {
  std::vector<State> states;
  for (const auto& s : j) states.push_back(state_of(s));
  return states;
}

// NaN and ±∞ are not JSON numbers: keep them as strings.
nlohmann::json real_json(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(std::to_string(v)); }
double real_of(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : std::stod(j.get<std::string>()); }

nlohmann::json stats_cache(const IntegrationStats& s) {
  return {s.steps, s.rejected, s.rhs_evaluations, s.events, s.event_polish_steps};
}
IntegrationStats stats_of(const nlohmann::json& j) {
  IntegrationStats s;
  s.steps = j[0];
  s.rejected = j[1];
  s.rhs_evaluations = j[2];
  s.events = j[3];
  s.event_polish_steps = j[4];
  return s;
}

}  // namespace

nlohmann::json inputs_json(const RotorParams& r, const ControllerGains& g, const SweepSettings& s) {
  const SimulationSettings& sim = s.simulation;
  const SolverSettings& sol = sim.solver;
  const ClassifySettings& c = s.classify;
  return {{"rotor", {r.U, r.Kc, r.mu, r.clearance, r.alpha, r.W, r.saturation.enabled, r.saturation.i_max}},
          {"gains", {static_cast<int>(g.kind), g.p, g.P1, g.P2, g.d}},
          {"simulation", {state_json(sim.initial_state), sim.section_phase, sim.transient_periods,
                          sim.min_transient_periods, sim.settle_tol, sim.section_points,
                          s.keep_series ? sim.samples_per_period : 0}},
          {"solver", {static_cast<int>(sol.method), sol.rtol, sol.atol, sol.steps_per_period, sol.max_step_periods,
                      sol.locate_events}},
          {"classify", {c.candidate_tol, c.loose_candidate_tol, c.max_period, c.chaos_threshold,
                        c.shooting.residual_tol, c.shooting.max_iterations, c.shooting.max_step,
                        c.lyapunov.periods, c.lyapunov.discard_periods, c.lyapunov.separation}},
          {"start", static_cast<int>(s.start)}};
}

nlohmann::json speed_to_cache(const SpeedResult& s) {
  const Classification& c = s.classification;
  nlohmann::json multipliers = nlohmann::json::array();
  for (const auto& m : c.orbit.multipliers) multipliers.push_back({m.real(), m.imag()});
  return {{"omega", s.Omega},
          {"kind", static_cast<int>(c.response.kind)},
          {"period", c.response.period},
          {"candidate", c.candidate_period},
          {"evidence", c.evidence},
          {"lyapunov", real_json(c.lyapunov)},
          {"orbit", {{"converged", c.orbit.converged}, {"period", c.orbit.period}, {"minimal", c.orbit.minimal_period},
                     {"residual", c.orbit.residual}, {"iterations", c.orbit.iterations},
                     {"points", states_json(c.orbit.points)}, {"multipliers", multipliers},
                     {"max", c.orbit.max_multiplier}}},
          {"class_stats", stats_cache(c.stats)},
          {"section", states_json(s.section)},
          {"series_tau", s.series_tau},
          {"series", states_json(s.series)},
          {"max_radius", s.max_radius},
          {"contact_fraction", s.contact_fraction},
          {"transient", s.transient_periods},
          {"settled", s.settled},
          {"end_tau", real_json(s.end_tau)},
          {"final", state_json(s.final_state)},
          {"stats", stats_cache(s.stats)}};
}

SpeedResult speed_from_cache(const nlohmann::json& j) {
  SpeedResult s;
  s.Omega = j["omega"];
  Classification& c = s.classification;
  c.response = {static_cast<ResponseKind>(j["kind"].get<int>()), j["period"].get<int>()};
  c.candidate_period = j["candidate"];
  c.evidence = j["evidence"];
  c.lyapunov = real_of(j["lyapunov"]);
  const auto& o = j["orbit"];
  c.orbit.converged = o["converged"];
  c.orbit.period = o["period"];
  c.orbit.minimal_period = o["minimal"];
  c.orbit.residual = o["residual"];
  c.orbit.iterations = o["iterations"];
  c.orbit.points = states_of(o["points"]);
  for (const auto& m : o["multipliers"]) c.orbit.multipliers.emplace_back(m[0].get<double>(), m[1].get<double>());
  c.orbit.max_multiplier = o["max"];
  c.stats = stats_of(j["class_stats"]);
  s.section = states_of(j["section"]);
  s.series_tau = j["series_tau"].get<std::vector<double>>();
  s.series = states_of(j["series"]);
  s.max_radius = j["max_radius"];
  s.contact_fraction = j["contact_fraction"];
  s.transient_periods = j["transient"];
  s.settled = j["settled"];
  s.end_tau = real_of(j["end_tau"]);
  s.final_state = state_of(j["final"]);
  s.stats = stats_of(j["stats"]);
  return s;
}

nlohmann::json chain_to_cache(const ChainResult& chain, const Onset& onset) {
  nlohmann::json speeds = nlohmann::json::array();
  for (const SpeedResult& s : chain.speeds) speeds.push_back(speed_to_cache(s));
  return {{"speeds", speeds},
          {"seconds", chain.seconds},
          {"onset", {onset.found, onset.last_synchronous, onset.first_grid, onset.refined,
                     static_cast<int>(onset.after.kind), onset.after.period, onset.bisection_steps}}};
}

ChainResult chain_from_cache(const nlohmann::json& j, const ChainSpec& spec, Onset& onset) {
  ChainResult chain;
  chain.spec = spec;
  for (const auto& s : j["speeds"]) chain.speeds.push_back(speed_from_cache(s));
  chain.seconds = j["seconds"];
  const auto& o = j["onset"];
  onset.found = o[0];
  onset.last_synchronous = o[1];
  onset.first_grid = o[2];
  onset.refined = o[3];
  onset.after = {static_cast<ResponseKind>(o[4].get<int>()), o[5].get<int>()};
  onset.bisection_steps = o[6];
  return chain;
}

}  // namespace whirl
