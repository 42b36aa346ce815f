// Where map chains and census speeds run: on this process's threads, or — when whirl was built with MPI and
// started under mpirun — over the MPI ranks, threads inside each rank, gathered on rank 0 as the exact bytes of
// each result (analysis/param_map.hpp, analysis/attractor_census.hpp), so the result is bitwise what one
// process with one thread computes. Map chains are dealt round-robin (chain i to rank i mod N); census speeds
// as ranks ask for them (run_tasks_on_ranks). Without MPI (or outside mpirun) there is one rank.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "analysis/param_map.hpp"

namespace whirl {

// Starts MPI when the process was launched by mpirun (its environment says so); otherwise nothing.
// finish_ranks() ends it; both are called once, from main.
void start_ranks(int& argc, char**& argv);
void finish_ranks();

// Under mpirun with more than one rank: end every rank with `status` (rank 0 failed while the others may
// be waiting for chains). Otherwise nothing.
void abort_ranks(int status);

int rank_index();  // 0 … rank_count() − 1
int rank_count();
bool mpi_available();  // built with MPI

// Every chain of `spec` on all ranks. Rank 0 returns them all in MapSpec order; the other ranks return an
// empty list once their chains are sent. Every rank must call it with the same spec. `progress` counts the
// chains this rank has done, scaled to the whole map.
std::vector<MapChain> run_map_on_ranks(const MapSpec& spec, int threads, const MapProgress& progress = {});
// The chains `indices` of `spec` (rank 0's list counts: it is sent to the others first, so ranks that see
// a different cache still agree), returned on rank 0 in the order of its list.
std::vector<MapChain> run_chains_on_ranks(const MapSpec& spec, std::vector<std::size_t> indices, int threads,
                                          const MapProgress& progress = {});

// The chains indices[m] of every map maps[m] (rank 0's lists count), out[m] on rank 0 in the order of
// indices[m]. With one rank, every map's chains share one pool of threads (run_maps_chains); across ranks, map by
// map as run_chains_on_ranks. `progress` counts the chains of all maps.
std::vector<std::vector<MapChain>> run_maps_on_ranks(const std::vector<MapSpec>& maps,
                                                     const std::vector<std::vector<std::size_t>>& indices, int threads,
                                                     const MapProgress& progress = {});

// Tasks 0 … count − 1 over the ranks, dealt as they go: rank 0 hands out runs of consecutive tasks weighing half
// an even share of the weight left (`weights`: each task's cost as the caller estimates it; empty: all alike),
// at least `threads` tasks, to whichever rank asks, its own threads among them; so a rank that drew costly
// tasks (a struck or chaotic band of speeds) takes fewer. Each rank's first run is dealt before any message,
// while MPI may still be starting. `compute` computes the tasks it is given on this rank's threads and returns
// each one's bytes, in the order given; rank 0 places them by task index, so the result never depends on who
// computed what. Rank 0 returns all `count` byte strings in task order, the other ranks an empty list; every
// rank must call it alike (the same count and weights). The attractor census runs its speeds this way.
using RankTasks = std::function<std::vector<std::string>(const std::vector<std::size_t>& tasks)>;
std::vector<std::string> run_tasks_on_ranks(std::size_t count, int threads, const RankTasks& compute,
                                            const std::vector<double>& weights = {});

// Rank 0's `bytes` on every rank (what the others pass is ignored); every rank must call it alike. The report's
// census sends its task list this way: only rank 0 has the sweeps whose states are census starts.
std::string broadcast_from_rank0(std::string bytes);

// The chains rank `rank` of `ranks` computes: rank, rank + ranks, …
std::vector<std::size_t> chains_of_rank(std::size_t chain_count, int rank, int ranks);

}  // namespace whirl
