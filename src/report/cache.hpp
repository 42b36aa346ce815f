// The on-disk result cache: section points and classifications keyed by a hash of everything that
// affects them (parameters, gains, solver and classification settings, speeds, starting state and the
// numerics revision), so re-rendering a report after a template or figure change takes seconds and a
// stale entry can never be read for other inputs (a different input is a different key).
#pragma once

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/onset.hpp"
#include "analysis/sweep.hpp"

namespace whirl {

// Bump when a change to the numerics changes results for the same inputs.
inline constexpr int numerics_revision = 2;

class ResultCache {
 public:
  // No directory: a cache that never hits and stores nothing (--no-cache).
  explicit ResultCache(std::optional<std::filesystem::path> directory);

  // The key of a set of inputs: FNV-1a (64 bit) of their canonical JSON text with the revision added.
  static std::string key_of(const nlohmann::json& inputs);

  std::optional<nlohmann::json> load(const std::string& key) const;
  void store(const std::string& key, const nlohmann::json& value) const;  // atomic; failures ignored
  bool enabled() const { return directory_.has_value(); }
  int hits() const { return hits_; }

 private:
  std::optional<std::filesystem::path> directory_;
  mutable std::atomic<int> hits_{0};
};

// Everything that determines a speed's result, as cache-key JSON.
nlohmann::json inputs_json(const RotorParams& rotor, const ControllerGains& gains, const SweepSettings& settings);

// Exact round trips (doubles as binary CBOR) of what the report needs from the analysis.
nlohmann::json speed_to_cache(const SpeedResult& speed);
SpeedResult speed_from_cache(const nlohmann::json& j);
nlohmann::json chain_to_cache(const ChainResult& chain, const Onset& onset);
ChainResult chain_from_cache(const nlohmann::json& j, const ChainSpec& spec, Onset& onset);

}  // namespace whirl
