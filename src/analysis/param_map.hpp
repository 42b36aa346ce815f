// Two-parameter maps (docs/maps.md): how the response over Ω changes with a second parameter (a gain, the
// imbalance, …). A map is a list of independent continuation chains, one per (parameter value, direction),
// each a pure function of its own inputs: its sweep over Ω, the class at every speed, the onset bisected to
// the study's tolerance and the struck-stator bands. Which process or thread runs a chain does not change
// its bytes, so a map can be cut into any slices (threads, MPI ranks, a job array) and merged by index.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "analysis/mathieu.hpp"
#include "analysis/onset.hpp"
#include "analysis/sweep.hpp"

namespace whirl {

struct MapRow {  // one value of the mapped parameter, with the model it makes
  double value = 0.0;
  RotorParams rotor;
  ControllerGains gains;
  SweepSettings settings;  // a simulation key changes these per row
};

// What part of the study a mapped key belongs to.
enum class MapTarget { model, controller, simulation };

struct MapParameter {  // the mapped study key, parsed once (study/map_study.cpp: parse_map_parameter)
  std::string key;     // as the study writes it: "controller.tvs.P2", "model.saturation.i_max"
  MapTarget target = MapTarget::model;
  std::string field;  // the key's last part, "P2", "i_max": names the map's figures and CSV files
};

struct MapSpec {             // what a map computes; immutable once built (study/map_study.cpp)
  std::string controller;    // the study's controller name
  MapParameter param;        // the mapped key
  std::vector<MapRow> rows;  // ascending value
  std::vector<Direction> directions;
  std::vector<double> omegas;  // ascending
  double onset_tol = 1e-4;

  std::size_t chain_count() const { return rows.size() * directions.size(); }
  // Chain `index` is row index / directions, direction index % directions.
  std::size_t row_of(std::size_t index) const { return index / directions.size(); }
  Direction direction_of(std::size_t index) const { return directions[index % directions.size()]; }
};

struct MapSpeed {  // one speed of a map chain
  double Omega = 0.0;
  ResponseClass response;
  double max_radius = 0.0;  // largest |r| over the recorded periods (at the strike for struck-stator)
};

struct MapChain {         // filled by run_map_chain (or decode_map_chain), one per (value, direction)
  std::size_t index = 0;  // in MapSpec order
  double value = 0.0;
  Direction direction = Direction::up;
  std::vector<MapSpeed> speeds;    // ascending Ω whatever the direction
  Onset onset;                     // bisected to MapSpec::onset_tol
  std::vector<OmegaRange> struck;  // runs of struck-stator grid speeds [first, last], ascending
  double seconds = 0.0;            // wall time (not part of the result's identity: encode leaves it out)
};

// The chain `index` of a map, computed on one thread (its Lyapunov exponents included).
MapChain run_map_chain(const MapSpec& spec, std::size_t index);

// (chains done, chains total); called from worker threads, serialised.
using MapProgress = std::function<void(int done, int total)>;

// The chains `indices` on `threads` workers, in the order given. Each chain runs whole on one worker, so
// the result is the same for any thread count.
std::vector<MapChain> run_map_chains(const MapSpec& spec, const std::vector<std::size_t>& indices, int threads,
                                     const MapProgress& progress = {});

// The chains indices[m] of every map maps[m] on one pool of `threads` workers, so that one map's last chain
// does not hold the next map back; chains with more speeds start first, so that no worker is left alone with a
// long one at the end. out[m] is in the order of indices[m]: the chains run_map_chains gives, for any thread
// count.
std::vector<std::vector<MapChain>> run_maps_chains(const std::vector<MapSpec>& maps,
                                                   const std::vector<std::vector<std::size_t>>& indices, int threads,
                                                   const MapProgress& progress = {});

// Every chain of the map, on threads.
std::vector<MapChain> run_map(const MapSpec& spec, int threads, const MapProgress& progress = {});

// The summary a map chain keeps, from a full sweep chain and its onset.
MapChain summarise_chain(const ChainResult& chain, const Onset& onset, std::size_t index, double value);

// Exact bytes of a chain (doubles bit for bit, little-endian), for MPI and the cache; `seconds` is left out.
std::string encode_map_chain(const MapChain& chain);
// Throws std::runtime_error on anything that is not a chain encode_map_chain wrote (truncated, wrong tag,
// impossible counts): bytes read back are never trusted.
MapChain decode_map_chain(const std::string& bytes);

// The Mathieu (contact-free, linearised) stability of each (row, Ω) cell: row-major, rows × omegas.
std::vector<bool> map_mathieu_unstable(const MapSpec& spec, int threads = 1);

// Least-squares slope dΩ_onset/d(value) over the rows of one direction where an onset was found, and how
// many rows it used (< 2: no slope, NaN).
struct OnsetSlope {
  double slope = 0.0;
  double intercept = 0.0;
  int rows = 0;
  double value_from = 0.0, value_to = 0.0;  // the values used
};
OnsetSlope onset_slope(const std::vector<MapChain>& chains, Direction direction);

}  // namespace whirl
