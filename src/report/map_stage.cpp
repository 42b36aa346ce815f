#include "report/map_stage.hpp"

#include <cmath>

#include "report/map_ranks.hpp"
#include "report/map_study.hpp"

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
  const std::string name = map_param_name(spec.key);
  const ControllerSpec* c = study.find_controller(spec.controller);
  if (spec.key.starts_with("controller.") && c) {
    if (name == "p") return c->gains.p;
    if (name == "P1") return c->gains.P1;
    if (name == "P2") return c->gains.P2;
    if (name == "d") return c->gains.d;
  }
  if (spec.key == "model.U") return study.rotor.U;
  if (spec.key == "model.Kc") return study.rotor.Kc;
  if (spec.key == "model.mu") return study.rotor.mu;
  if (spec.key == "model.alpha") return study.rotor.alpha;
  if (spec.key == "model.clearance") return study.rotor.clearance;
  if (spec.key == "model.W") return study.rotor.W;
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
    if (study.find_controller(spec.controller)->gains.kind == ControllerKind::tvs)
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

std::optional<MapAttribution> attribute_from_maps(const Study& study, const std::vector<MapResult>& maps) {
  // The baseline: the study's PD controller with the lowest p (the paper's PD, not the pd-mean control).
  const ControllerSpec* pd = nullptr;
  for (const ControllerSpec& c : study.controllers)
    if (c.gains.kind == ControllerKind::pd && (!pd || c.gains.p < pd->gains.p)) pd = &c;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const ControllerSpec* tvs = study.find_controller(maps[m].spec.controller);
    if (!tvs || tvs->gains.kind != ControllerKind::tvs || map_param_name(maps[m].spec.key) != "P2" || !pd) continue;
    // The mean-gain map: TVS's P1 (the step PD p → TVS P1 on its axis), else PD's p (the same step on PD's
    // axis); of the two, the first whose fit contains the whole step, else the first there is.
    std::optional<std::size_t> mean;
    std::optional<OnsetAttribution> result;
    for (const bool tvs_axis : {true, false})
      for (std::size_t k = 0; k < maps.size(); ++k) {
        const bool fits = tvs_axis ? maps[k].spec.controller == tvs->name && map_param_name(maps[k].spec.key) == "P1"
                                   : maps[k].spec.controller == pd->name && map_param_name(maps[k].spec.key) == "p";
        if (!fits) continue;
        auto a = attribute_onset(maps[k], maps[m], pd->gains.p, tvs->gains.P1, tvs->gains.P2);
        if (!a) continue;
        if (!result || (!result->steps_inside && a->steps_inside)) {
          result = a;
          mean = k;
        }
      }
    if (!result) continue;
    return MapAttribution{*mean, m, *result};
  }
  return std::nullopt;
}

}  // namespace whirl
