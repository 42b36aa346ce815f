#include "pipeline/cache.hpp"

#include <signal.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <type_traits>

#include "pipeline/cache_fields.hpp"
#include "render/output_file.hpp"

namespace whirl {

namespace {

bool process_alive(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH); }

// "KEY.cbor.tmp-PID-N" → PID, or -1 for any other name.
long temporary_owner(const std::string& name) {
  const std::size_t at = name.find(".cbor.tmp-");
  if (at == std::string::npos) return -1;
  const std::string rest = name.substr(at + 10);
  const std::size_t dash = rest.find('-');
  const std::string digits = rest.substr(0, dash);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 12) return -1;
  return std::stol(digits);
}

std::string hex(std::uint64_t v) {
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(v));
  return out;
}

// FNV-1a, 64 bit: the cache's key hash and payload checksum (corruption, not adversaries).
std::uint64_t fnv1a64(const std::uint8_t* bytes, std::size_t size) {
  std::uint64_t hash = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 1099511628211ull;
  }
  return hash;
}

}  // namespace

ResultCache::ResultCache(std::optional<std::filesystem::path> directory) : directory_(std::move(directory)) {
  if (!directory_) return;
  std::error_code ignored;
  std::filesystem::create_directories(*directory_, ignored);
  // Temporaries of writers that died before their rename are garbage; a live writer's are not ours.
  for (const auto& entry : std::filesystem::directory_iterator(*directory_, ignored)) {
    const long owner = temporary_owner(entry.path().filename().string());
    if (owner > 0 && !process_alive(owner)) std::filesystem::remove(entry.path(), ignored);
  }
}

std::string ResultCache::key_of(const nlohmann::json& inputs) {
  nlohmann::json keyed = inputs;
  keyed["numerics_revision"] = numerics_revision;
  const std::string text = keyed.dump();  // keys sorted, doubles round-trip exactly
  return hex(fnv1a64(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

void ResultCache::discard(const std::string& key, const std::string& reason) const {
  if (directory_) {
    std::error_code ignored;
    std::filesystem::remove(*directory_ / (key + ".cbor"), ignored);
  }
  ++discarded_;
  std::lock_guard<std::mutex> lock(reason_mutex_);
  if (first_reason_.empty()) first_reason_ = key + ".cbor: " + reason;
}

std::string ResultCache::first_discard_reason() const {
  std::lock_guard<std::mutex> lock(reason_mutex_);
  return first_reason_;
}

std::optional<nlohmann::json> ResultCache::load(const std::string& key) const {
  if (!directory_) return std::nullopt;
  std::ifstream in(*directory_ / (key + ".cbor"), std::ios::binary);
  if (!in) return std::nullopt;
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) {
    discard(key, "unreadable");
    return std::nullopt;
  }
  // The envelope: {"key": KEY, "checksum": FNV-1a of the payload bytes, "payload": CBOR bytes}.
  const nlohmann::json envelope = nlohmann::json::from_cbor(bytes, true, false);
  if (envelope.is_discarded() || !envelope.is_object()) {
    discard(key, "not a whole CBOR entry (truncated or corrupted)");
    return std::nullopt;
  }
  const auto k = envelope.find("key"), sum = envelope.find("checksum"), payload = envelope.find("payload");
  if (k == envelope.end() || sum == envelope.end() || payload == envelope.end() || !payload->is_binary() ||
      !k->is_string() || !sum->is_string()) {
    discard(key, "not a whirl cache entry of this version");
    return std::nullopt;
  }
  if (k->get<std::string>() != key) {
    discard(key, "filed under the wrong key (holds " + k->get<std::string>() + ")");
    return std::nullopt;
  }
  const auto& data = payload->get_binary();
  if (sum->get<std::string>() != hex(fnv1a64(data.data(), data.size()))) {
    discard(key, "checksum mismatch");
    return std::nullopt;
  }
  nlohmann::json value = nlohmann::json::from_cbor(data, true, false);
  if (value.is_discarded()) {
    discard(key, "payload is not CBOR");
    return std::nullopt;
  }
  return value;
}

void ResultCache::store(const std::string& key, const nlohmann::json& value) const {
  if (!directory_) return;
  const std::vector<std::uint8_t> payload = nlohmann::json::to_cbor(value);
  const nlohmann::json envelope = {{"key", key},
                                   {"checksum", hex(fnv1a64(payload.data(), payload.size()))},
                                   {"payload", nlohmann::json::binary(payload)}};
  const std::vector<std::uint8_t> bytes = nlohmann::json::to_cbor(envelope);
  const auto temporary =
      *directory_ / (key + ".cbor.tmp-" + std::to_string(getpid()) + "-" + std::to_string(++stores_));
  try {
    write_output_file(temporary, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  } catch (const OutputError&) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    return;  // a cache that cannot be written only costs a recomputation next time
  }
  std::error_code ignored;
  std::filesystem::rename(temporary, *directory_ / (key + ".cbor"), ignored);
  if (ignored) std::filesystem::remove(temporary, ignored);
}

namespace {

nlohmann::json state_json(const State& s) { return {s[0], s[1], s[2], s[3]}; }
State state_of(const nlohmann::json& j) {
  return State(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>(), j.at(3).get<double>());
}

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
  s.steps = j.at(0);
  s.rejected = j.at(1);
  s.rhs_evaluations = j.at(2);
  s.events = j.at(3);
  s.event_polish_steps = j.at(4);
  return s;
}

}  // namespace

namespace {

// A field as key JSON: a visited struct as an object of its fields by name, recursively; a state as its four
// components; an enum as its number; a number or flag as itself.
template <class T>
nlohmann::json key_json(const T& value) {
  if constexpr (visited_struct<const T>) {
    nlohmann::json object = nlohmann::json::object();
    for_each_field(value, [&](const char* name, const auto& field) { object[name] = key_json(field); });
    return object;
  } else if constexpr (std::is_same_v<T, State>) {
    return state_json(value);
  } else if constexpr (std::is_enum_v<T>) {
    return static_cast<int>(value);
  } else {
    static_assert(std::is_arithmetic_v<T>, "a cache-key field must be a number, flag, enum, state or visited struct");
    return value;
  }
}

}  // namespace

nlohmann::json inputs_json(const RotorParams& rotor, const ControllerGains& gains, const SweepSettings& settings) {
  return {{"rotor", key_json(rotor)}, {"gains", key_json(gains)}, {"settings", key_json(settings)}};
}

nlohmann::json census_key_json(const CensusSettings& settings) {
  nlohmann::json key = key_json(settings);
  key["batch"] = CensusSettings::batch;
  return key;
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
          {"orbit",
           {{"converged", c.orbit.converged},
            {"period", c.orbit.period},
            {"minimal", c.orbit.minimal_period},
            {"residual", c.orbit.residual},
            {"iterations", c.orbit.iterations},
            {"points", states_json(c.orbit.points)},
            {"multipliers", multipliers},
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
  s.Omega = j.at("omega");
  Classification& c = s.classification;
  c.response = {static_cast<ResponseKind>(j.at("kind").get<int>()), j.at("period").get<int>()};
  c.candidate_period = j.at("candidate");
  c.evidence = j.at("evidence");
  c.lyapunov = real_of(j.at("lyapunov"));
  const auto& o = j.at("orbit");
  c.orbit.converged = o.at("converged");
  c.orbit.period = o.at("period");
  c.orbit.minimal_period = o.at("minimal");
  c.orbit.residual = o.at("residual");
  c.orbit.iterations = o.at("iterations");
  c.orbit.points = states_of(o.at("points"));
  for (const auto& m : o.at("multipliers"))
    c.orbit.multipliers.emplace_back(m.at(0).get<double>(), m.at(1).get<double>());
  c.orbit.max_multiplier = o.at("max");
  c.stats = stats_of(j.at("class_stats"));
  s.section = states_of(j.at("section"));
  s.series_tau = j.at("series_tau").get<std::vector<double>>();
  s.series = states_of(j.at("series"));
  s.max_radius = j.at("max_radius");
  s.contact_fraction = j.at("contact_fraction");
  s.transient_periods = j.at("transient");
  s.settled = j.at("settled");
  s.end_tau = real_of(j.at("end_tau"));
  s.final_state = state_of(j.at("final"));
  s.stats = stats_of(j.at("stats"));
  return s;
}

nlohmann::json chain_to_cache(const ChainResult& chain, const Onset& onset) {
  nlohmann::json speeds = nlohmann::json::array();
  for (const SpeedResult& s : chain.speeds) speeds.push_back(speed_to_cache(s));
  return {{"speeds", speeds},
          {"seconds", chain.seconds},
          {"onset",
           {onset.found, onset.last_synchronous, onset.first_grid, onset.refined, static_cast<int>(onset.after.kind),
            onset.after.period, onset.bisection_steps}}};
}

ChainResult chain_from_cache(const nlohmann::json& j, const ChainSpec& spec, Onset& onset) {
  ChainResult chain;
  chain.spec = spec;
  for (const auto& s : j.at("speeds")) chain.speeds.push_back(speed_from_cache(s));
  chain.seconds = j.at("seconds");
  const auto& o = j.at("onset");
  onset.found = o.at(0);
  onset.last_synchronous = o.at(1);
  onset.first_grid = o.at(2);
  onset.refined = o.at(3);
  onset.after = {static_cast<ResponseKind>(o.at(4).get<int>()), o.at(5).get<int>()};
  onset.bisection_steps = o.at(6);
  return chain;
}

nlohmann::json transient_key_json(const RunupSettings& settings) { return key_json(settings); }
nlohmann::json transient_key_json(const DropSettings& settings) { return key_json(settings); }

namespace {

nlohmann::json class_json(const ResponseClass& c) { return {static_cast<int>(c.kind), c.period}; }
ResponseClass class_of(const nlohmann::json& j) {
  return {static_cast<ResponseKind>(j.at(0).get<int>()), j.at(1).get<int>()};
}

nlohmann::json history_json(const std::vector<HistorySample>& history) {
  std::vector<double> flat;
  flat.reserve(history.size() * 7);
  for (const HistorySample& h : history)
    flat.insert(flat.end(), {h.tau, h.Omega, h.s[0], h.s[1], h.s[2], h.s[3], h.contact_force});
  return flat;
}
std::vector<HistorySample> history_of(const nlohmann::json& j) {
  const std::vector<double> flat = j.get<std::vector<double>>();
  if (flat.size() % 7 != 0) throw std::runtime_error("history of " + std::to_string(flat.size()) + " numbers");
  std::vector<HistorySample> out(flat.size() / 7);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double* v = &flat[7 * i];
    out[i] = {v[0], v[1], State(v[2], v[3], v[4], v[5]), v[6]};
  }
  return out;
}

}  // namespace

namespace {

nlohmann::json spectrogram_cache(const std::vector<ShortTimeSpectrum>& columns) {
  nlohmann::json out = nlohmann::json::array();
  for (const ShortTimeSpectrum& c : columns)
    out.push_back({{"speeds", {c.omega_from, c.omega_to, c.omega_mid}},
                   {"periods", c.periods},
                   {"bin_width", c.bin_width},
                   {"frequency", c.frequency},
                   {"power_db", c.power_db}});
  return out;
}

std::vector<ShortTimeSpectrum> spectrogram_of(const nlohmann::json& j) {
  std::vector<ShortTimeSpectrum> out;
  for (const nlohmann::json& c : j) {
    ShortTimeSpectrum s;
    const auto& speeds = c.at("speeds");
    s.omega_from = speeds.at(0), s.omega_to = speeds.at(1), s.omega_mid = speeds.at(2);
    s.periods = c.at("periods");
    s.bin_width = c.at("bin_width");
    s.frequency = c.at("frequency").get<std::vector<double>>();
    s.power_db = c.at("power_db").get<std::vector<double>>();
    if (s.frequency.size() != s.power_db.size()) throw std::runtime_error("spectrogram lengths differ");
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace

nlohmann::json ramp_to_cache(const RampOutcome& o) {
  return {{"ends", {o.from, o.to, o.rate}},
          {"verdict", o.verdict},
          {"outcome", static_cast<int>(o.outcome)},
          {"times",
           {o.duration, o.end_tau, real_json(o.strike_tau), real_json(o.strike_Omega), real_json(o.first_contact_tau),
            real_json(o.first_contact_Omega)}},
          {"radius", {o.max_radius, real_json(o.max_radius_tau), real_json(o.max_radius_Omega)}},
          {"contact", {o.contact_time, o.contacts, o.max_contact_force, real_json(o.max_contact_force_Omega)}},
          {"start", {class_json(o.start_class), o.start_radius}},
          {"envelope_omega", o.envelope_Omega},
          {"envelope_radius", o.envelope_radius},
          {"spectrogram", spectrogram_cache(o.spectrogram)},
          {"stats", stats_cache(o.stats)},
          {"seconds", o.seconds}};
}

RampOutcome ramp_from_cache(const nlohmann::json& j) {
  RampOutcome o;
  const auto& ends = j.at("ends");
  o.from = ends.at(0), o.to = ends.at(1), o.rate = ends.at(2);
  o.verdict = j.at("verdict");
  o.outcome = static_cast<Outcome>(j.at("outcome").get<int>());
  const auto& t = j.at("times");
  o.duration = t.at(0), o.end_tau = t.at(1);
  o.strike_tau = real_of(t.at(2)), o.strike_Omega = real_of(t.at(3));
  o.first_contact_tau = real_of(t.at(4)), o.first_contact_Omega = real_of(t.at(5));
  const auto& r = j.at("radius");
  o.max_radius = r.at(0), o.max_radius_tau = real_of(r.at(1)), o.max_radius_Omega = real_of(r.at(2));
  const auto& c = j.at("contact");
  o.contact_time = c.at(0), o.contacts = c.at(1), o.max_contact_force = c.at(2);
  o.max_contact_force_Omega = real_of(c.at(3));
  o.start_class = class_of(j.at("start").at(0));
  o.start_radius = j.at("start").at(1);
  o.envelope_Omega = j.at("envelope_omega").get<std::vector<double>>();
  o.envelope_radius = j.at("envelope_radius").get<std::vector<double>>();
  if (o.envelope_Omega.size() != o.envelope_radius.size()) throw std::runtime_error("envelope lengths differ");
  o.spectrogram = spectrogram_of(j.at("spectrogram"));
  o.stats = stats_of(j.at("stats"));
  o.seconds = j.at("seconds");
  return o;
}

nlohmann::json drop_to_cache(const DropOutcome& o) {
  nlohmann::json contacts = nlohmann::json::array();
  for (const ContactInterval& c : o.contacts) contacts.push_back({c.start, c.end, c.max_force, c.impact_speed});
  return {{"settings", {o.Omega, o.tau_drop, o.duration, o.deceleration}},
          {"supply", o.supply},
          {"outcome", static_cast<int>(o.outcome)},
          {"impact", {real_json(o.first_impact_tau), real_json(o.first_impact_speed), real_json(o.first_impact_force)}},
          {"force", {o.max_contact_force, real_json(o.max_contact_force_tau)}},
          {"bounces", o.bounces},
          {"times", {real_json(o.sustained_contact_tau), real_json(o.end_tau)}},
          {"settled",
           {o.contact_fraction, o.angular_momentum, real_json(o.whirl_frequency), real_json(o.mean_whirl_rate),
            o.window_turns}},
          {"whirl_direction", o.whirl_direction},
          {"settled_state", o.settled_state},
          {"max_radius", o.max_radius},
          {"contacts", contacts},
          {"start_class", class_json(o.start_class)},
          {"history", history_json(o.history)},
          {"stats", stats_cache(o.stats)},
          {"seconds", o.seconds}};
}

DropOutcome drop_from_cache(const nlohmann::json& j) {
  DropOutcome o;
  const auto& s = j.at("settings");
  o.Omega = s.at(0), o.tau_drop = s.at(1), o.duration = s.at(2), o.deceleration = s.at(3);
  o.supply = j.at("supply");
  o.outcome = static_cast<Outcome>(j.at("outcome").get<int>());
  const auto& i = j.at("impact");
  o.first_impact_tau = real_of(i.at(0)), o.first_impact_speed = real_of(i.at(1)),
  o.first_impact_force = real_of(i.at(2));
  o.max_contact_force = j.at("force").at(0), o.max_contact_force_tau = real_of(j.at("force").at(1));
  o.bounces = j.at("bounces");
  o.sustained_contact_tau = real_of(j.at("times").at(0)), o.end_tau = real_of(j.at("times").at(1));
  const auto& w = j.at("settled");
  o.contact_fraction = w.at(0), o.angular_momentum = w.at(1), o.whirl_frequency = real_of(w.at(2));
  o.mean_whirl_rate = real_of(w.at(3)), o.window_turns = w.at(4);
  o.whirl_direction = j.at("whirl_direction");
  o.settled_state = j.at("settled_state");
  o.max_radius = j.at("max_radius");
  for (const auto& c : j.at("contacts"))
    o.contacts.push_back({c.at(0).get<double>(), c.at(1).get<double>(), c.at(2).get<double>(), c.at(3).get<double>()});
  o.start_class = class_of(j.at("start_class"));
  o.history = history_of(j.at("history"));
  o.stats = stats_of(j.at("stats"));
  o.seconds = j.at("seconds");
  return o;
}

}  // namespace whirl
