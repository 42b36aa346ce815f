// One process: map chains on threads (whirl built without MPI).
#include "pipeline/map_ranks.hpp"

namespace whirl {

void start_ranks(int&, char**&) {}
void finish_ranks() {}
void abort_ranks(int) {}
int rank_index() { return 0; }
int rank_count() { return 1; }
bool mpi_available() { return false; }

std::vector<std::size_t> chains_of_rank(std::size_t chain_count, int rank, int ranks) {
  std::vector<std::size_t> out;
  for (std::size_t i = static_cast<std::size_t>(rank); i < chain_count; i += static_cast<std::size_t>(ranks))
    out.push_back(i);
  return out;
}

std::vector<MapChain> run_chains_on_ranks(const MapSpec& spec, std::vector<std::size_t> indices, int threads,
                                          const MapProgress& progress) {
  return run_map_chains(spec, indices, threads, progress);
}

std::vector<std::vector<MapChain>> run_maps_on_ranks(const std::vector<MapSpec>& maps,
                                                     const std::vector<std::vector<std::size_t>>& indices, int threads,
                                                     const MapProgress& progress) {
  return run_maps_chains(maps, indices, threads, progress);
}

std::vector<std::string> run_tasks_on_ranks(std::size_t count, int, const RankTasks& compute,
                                            const std::vector<double>&) {
  std::vector<std::size_t> all(count);
  for (std::size_t i = 0; i < count; ++i) all[i] = i;
  return compute(all);
}

std::string broadcast_from_rank0(std::string bytes) { return bytes; }

std::vector<MapChain> run_map_on_ranks(const MapSpec& spec, int threads, const MapProgress& progress) {
  return run_map(spec, threads, progress);
}

}  // namespace whirl
