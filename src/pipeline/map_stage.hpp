// The report's map stage: every [[map]] of the study, each chain read from the result cache when it is
// there and computed otherwise — over the MPI ranks when the report runs under mpirun (rank 0 runs the
// report; the other ranks help with the maps, run_map_worker, and then with the census, pipeline/census_stage.hpp).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/cache.hpp"
#include "pipeline/map_result.hpp"
#include "study/study.hpp"

namespace whirl {

// Every map of the study, validated (StudyError: exit status 2 before any computation).
std::vector<MapSpec> study_maps(const Study& study);

struct MapStageCount {
  int cached = 0, total = 0;  // chains read from the cache, of all chains
};

// Rank 0 (or the only process): the maps' results in study order. `progress` is (chains done, total).
std::vector<MapResult> run_map_stage(const Study& study, const std::vector<MapSpec>& maps, int threads,
                                     const ResultCache& cache, MapStageCount& count,
                                     const std::function<void(int, int)>& progress = {});

// Ranks other than 0 under mpirun: compute the chains rank 0 deals out, for every map, and return.
void run_map_worker(const std::vector<MapSpec>& maps, int threads);

// The study's own value of the key of a map, when it has one (the figure's reference line).
std::optional<double> study_value_of(const Study& study, const MapSpec& spec);

}  // namespace whirl
