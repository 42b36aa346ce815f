// The on-disk result cache: section points and classifications keyed by a hash of everything that
// affects them (parameters, gains, solver and classification settings, speeds, starting state and the
// numerics revision), so re-rendering a report after a template or figure change takes seconds and a
// stale entry can never be read for other inputs (a different input is a different key).
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/attractor_census.hpp"
#include "analysis/drop.hpp"
#include "analysis/onset.hpp"
#include "analysis/runup.hpp"
#include "analysis/sweep.hpp"

namespace whirl {

// Bump when a change to the numerics changes results for the same inputs (docs/architecture.md lists what
// each revision changed).
inline constexpr int numerics_revision = 8;

// Never trust a byte read back: every entry (KEY.cbor) carries its own key and a checksum of its payload,
// both verified on read. An entry that is missing, truncated, corrupted, filed under another key or of the
// wrong shape is discarded (deleted) and its result recomputed; the count and first reason are kept for one
// warning line. Entries are written to KEY.cbor.tmp-PID-N and renamed into place; temporaries left by dead
// processes are removed when the cache is opened.
class ResultCache {
 public:
  // No directory: a cache that never hits and stores nothing (--no-cache).
  explicit ResultCache(std::optional<std::filesystem::path> directory);

  // The key of a set of inputs: FNV-1a (64 bit) of their canonical JSON text with the revision added.
  static std::string key_of(const nlohmann::json& inputs);

  // The verified payload of the entry `key`, or nothing (absent, or discarded because it failed a check).
  std::optional<nlohmann::json> load(const std::string& key) const;
  // The entry decoded by `decode` (which throws nlohmann::json::exception on a wrong shape); an entry that
  // does not decode is discarded like one that fails its checksum.
  template <class Decode>
  auto load_as(const std::string& key, Decode&& decode) const -> std::optional<decltype(decode(nlohmann::json()))> {
    std::optional<nlohmann::json> value = load(key);
    if (!value) return std::nullopt;
    try {
      auto decoded = decode(*value);
      ++hits_;
      return decoded;
    } catch (const std::exception& e) {  // nlohmann::json::exception, or a number that does not parse
      discard(key, std::string("wrong shape (") + e.what() + ")");
      return std::nullopt;
    }
  }
  void store(const std::string& key, const nlohmann::json& value) const;  // atomic; failures ignored
  bool enabled() const { return directory_.has_value(); }
  int hits() const { return hits_; }
  int discarded() const { return discarded_; }
  std::string first_discard_reason() const;  // "KEY.cbor: checksum mismatch", or empty

 private:
  void discard(const std::string& key, const std::string& reason) const;
  std::optional<std::filesystem::path> directory_;
  mutable std::atomic<int> hits_{0};
  mutable std::atomic<int> discarded_{0};
  mutable std::atomic<int> stores_{0};
  mutable std::mutex reason_mutex_;
  mutable std::string first_reason_;
};

// Everything that determines a speed's result, as cache-key JSON: every field of the three structs, by name,
// as pipeline/cache_fields.hpp visits them (a new field cannot be left out of the key).
nlohmann::json inputs_json(const RotorParams& rotor, const ControllerGains& gains, const SweepSettings& settings);
// Every field of the census settings (cache_fields.hpp), with the batch size the results depend on.
nlohmann::json census_key_json(const CensusSettings& settings);

// Every field of a run-up's and a drop's settings (cache_fields.hpp), the sweep settings of their settle
// included: with the model, the gains and the ramp's ends and rate they make a transient entry's key.
nlohmann::json transient_key_json(const RunupSettings& settings);
nlohmann::json transient_key_json(const DropSettings& settings);

// Exact round trips (doubles as binary CBOR) of what the report needs from the analysis.
nlohmann::json speed_to_cache(const SpeedResult& speed);
SpeedResult speed_from_cache(const nlohmann::json& j);
nlohmann::json chain_to_cache(const ChainResult& chain, const Onset& onset);
ChainResult chain_from_cache(const nlohmann::json& j, const ChainSpec& spec, Onset& onset);
// A ramp's outcome without its history (the report keeps the per-period envelope, not the rows) and without
// the branch comparison (made afterwards against the report's own sweep); a drop's outcome with its history
// (the drop figures draw it) and contacts.
nlohmann::json ramp_to_cache(const RampOutcome& ramp);
RampOutcome ramp_from_cache(const nlohmann::json& j);
nlohmann::json drop_to_cache(const DropOutcome& drop);
DropOutcome drop_from_cache(const nlohmann::json& j);

}  // namespace whirl
