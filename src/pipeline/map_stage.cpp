#include "pipeline/map_stage.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "pipeline/map_ranks.hpp"
#include "study/map_study.hpp"

namespace whirl {

namespace {

std::string chain_key(const MapSpec& spec, std::size_t index) {
  const MapRow& row = spec.rows[spec.row_of(index)];
  return ResultCache::key_of({{"purpose", "map-chain"},
                              {"inputs", inputs_json(row.rotor, row.gains, row.settings)},
                              {"direction", to_string(spec.direction_of(index))},
                              {"omegas", spec.omegas},
                              {"onset_tol", spec.onset_tol}});
}

MapChain map_chain_from_cache(const nlohmann::json& j) {
  const auto& binary = j.at("chain").get_binary();
  return decode_map_chain(std::string(binary.begin(), binary.end()));
}

nlohmann::json map_chain_to_cache(const MapChain& chain) {
  const std::string bytes = encode_map_chain(chain);
  return {{"chain", nlohmann::json::binary(std::vector<std::uint8_t>(bytes.begin(), bytes.end()))}};
}

}  // namespace

std::vector<MapSpec> study_maps(const Study& study) {
  std::vector<MapSpec> maps;
  for (const MapRequest& request : study.maps) maps.push_back(build_map(study, request));
  return maps;
}

std::optional<double> study_value_of(const Study& study, const MapSpec& spec) {
  const std::string& field = spec.param.field;
  const ControllerSpec* c = study.find_controller(spec.controller);
  if (spec.param.target == MapTarget::controller && c) {
    if (field == "p") return c->gains.p;
    if (field == "P1") return c->gains.P1;
    if (field == "P2") return c->gains.P2;
    if (field == "d") return c->gains.d;
  }
  if (spec.param.key == "model.U") return study.rotor.U;
  if (spec.param.key == "model.Kc") return study.rotor.Kc;
  if (spec.param.key == "model.mu") return study.rotor.mu;
  if (spec.param.key == "model.alpha") return study.rotor.alpha;
  if (spec.param.key == "model.clearance") return study.rotor.clearance;
  if (spec.param.key == "model.W") return study.rotor.W;
  if (spec.param.key == "model.saturation.i_max") return study.rotor.saturation.i_max;
  return std::nullopt;
}

std::vector<MapResult> run_map_stage(const Study& study, const std::vector<MapSpec>& maps, int threads,
                                     const ResultCache& cache, MapStageCount& count,
                                     const std::function<void(int, int)>& progress) {
  std::vector<MapResult> results(maps.size());
  std::vector<std::vector<std::size_t>> missing(maps.size());
  int total = 0;
  for (const MapSpec& spec : maps) total += static_cast<int>(spec.chain_count());
  count.total = total;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const MapSpec& spec = maps[m];
    MapResult& result = results[m];
    result.spec = spec;
    result.chains.resize(spec.chain_count());
    for (std::size_t i = 0; i < spec.chain_count(); ++i) {
      if (auto hit = cache.load_as(chain_key(spec, i), map_chain_from_cache)) {
        hit->index = i;  // an entry is the chain's inputs, wherever it sits in a map
        hit->value = spec.rows[spec.row_of(i)].value;
        result.chains[i] = std::move(*hit);
        ++count.cached;
      } else {
        missing[m].push_back(i);
      }
    }
  }
  const int cached = count.cached;
  std::vector<std::vector<MapChain>> computed = run_maps_on_ranks(maps, missing, threads, [&](int d, int) {
    if (progress) progress(cached + d, total);
  });
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const MapSpec& spec = maps[m];
    MapResult& result = results[m];
    for (MapChain& c : computed[m]) {
      cache.store(chain_key(spec, c.index), map_chain_to_cache(c));
      const std::size_t i = c.index;
      result.chains[i] = std::move(c);
    }
    if (time_varying(study.find_controller(spec.controller)->gains.kind))
      result.mathieu_unstable = map_mathieu_unstable(spec, threads);
    result.natural_frequency = map_natural_frequency(spec);
    result.study_value = study_value_of(study, spec);
  }
  if (progress) progress(total, total);
  return results;
}

void run_map_worker(const std::vector<MapSpec>& maps, int threads) {
  for (const MapSpec& spec : maps) run_chains_on_ranks(spec, {}, threads);
}

}  // namespace whirl
