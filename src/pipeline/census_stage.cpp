#include "pipeline/census_stage.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "analysis/byte_record.hpp"
#include "analysis/parallel.hpp"
#include "pipeline/map_ranks.hpp"
#include "study/run_settings.hpp"

namespace whirl {

namespace {

// A census in the cache: its exact bytes (analysis/attractor_census.hpp) as a CBOR byte string.
nlohmann::json census_to_cache(const SpeedCensus& census) {
  const std::string bytes = encode_census(census);
  return {{"census", nlohmann::json::binary(std::vector<std::uint8_t>(bytes.begin(), bytes.end()))}};
}

SpeedCensus census_from_cache(const nlohmann::json& j) {
  const auto& bytes = j.at("census").get_binary();
  return decode_census(std::string(bytes.begin(), bytes.end()));
}

// The census start a sweep chain hands over near Ω: the attractor state of its grid speed nearest Ω (the
// chain's own start after a strike), named after the direction.
std::optional<CensusStart> handed_over(const ChainResult& chain, double Omega) {
  if (chain.speeds.empty()) return std::nullopt;
  const SpeedResult* nearest = &chain.speeds.front();
  for (const SpeedResult& s : chain.speeds)
    if (std::abs(s.Omega - Omega) < std::abs(nearest->Omega - Omega)) nearest = &s;
  CensusStart start;
  start.state = nearest->final_state;
  start.origin = std::string("sweep-") + to_string(chain.spec.direction);
  return start;
}

// Cells a side of a basin slice, and its extent: the disc r ≤ 0.95 (inside the pole faces at ±0.98) on a
// 32 × 32 grid, about 800 starts, so that the picture shows where starts beyond the clearance go too.
constexpr int slice_cells = 32;
constexpr double slice_radius = 0.95;

BasinSlice slice_grid(double Omega, double radius) {
  BasinSlice slice;
  slice.Omega = Omega;
  for (int i = 0; i < slice_cells; ++i) {
    const double v = -radius + (2.0 * i + 1.0) * radius / slice_cells;
    slice.x.push_back(v);
    slice.y.push_back(v);
  }
  slice.start.assign(slice_cells * slice_cells, -1);
  return slice;
}

// One census to compute: a controller of the study at Ω from the given starts (then the sampled Halton starts,
// when `with_sampled`). What rank 0 sends every rank, as bytes.
struct CensusTask {
  std::size_t controller = 0;  // in the study's order
  double Omega = 0.0;
  std::vector<CensusStart> starts;
  bool with_sampled = false;
};

constexpr std::uint64_t plan_tag = 0x31504e43U;  // "CNP1"

std::string encode_plan(const std::vector<CensusTask>& tasks) {
  ByteWriter w;
  w.u64(plan_tag);
  w.u64(tasks.size());
  for (const CensusTask& t : tasks) {
    w.u64(t.controller);
    w.f64(t.Omega);
    w.u64(t.with_sampled ? 1 : 0);
    w.u64(t.starts.size());
    for (const CensusStart& s : t.starts) {
      for (int i = 0; i < 4; ++i) w.f64(s.state[i]);
      w.text(s.origin);
      w.u64(s.sampled ? 1 : 0);
    }
  }
  return w.take();
}

std::vector<CensusTask> decode_plan(const std::string& bytes, const Study& study) {
  ByteReader r(bytes, "census plan");
  if (r.u64() != plan_tag) r.fail("not a census plan");
  std::vector<CensusTask> tasks(r.count());
  for (CensusTask& t : tasks) {
    t.controller = r.u64();
    if (t.controller >= study.controllers.size()) r.fail("controller out of range");
    t.Omega = r.f64();
    t.with_sampled = r.u64() != 0;
    t.starts.resize(r.count());
    for (CensusStart& s : t.starts) {
      for (int i = 0; i < 4; ++i) s.state[i] = r.f64();
      s.origin = r.text();
      s.sampled = r.u64() != 0;
    }
  }
  if (!r.done()) r.fail("trailing bytes");
  return tasks;
}

// Every rank: rank 0's `tasks` (the others' are ignored) computed over the ranks, threads inside each. Rank 0
// gets the censuses in task order, the others an empty list. `progress(done, total)` estimates the tasks done
// on all ranks from this rank's.
std::vector<SpeedCensus> run_census_tasks(const Study& study, const std::vector<CensusTask>& tasks, int threads,
                                          const std::function<void(int, int)>& progress) {
  const std::vector<CensusTask> all =
      decode_plan(broadcast_from_rank0(rank_index() == 0 ? encode_plan(tasks) : std::string()), study);
  const SweepSettings sweep = sweep_settings(study, study.sweep.section_points);
  const CensusSettings& settings = study.attractors.census;
  const std::vector<CensusStart> sampled = sampled_starts(settings);
  // A task's cost, as far as it is known before running it: its starts (a basin slice: a start a disc cell).
  std::vector<double> weights;
  for (const CensusTask& task : all)
    weights.push_back(static_cast<double>(task.starts.size() + (task.with_sampled ? sampled.size() : 0)));
  const int total = static_cast<int>(all.size()), ranks = rank_count();
  std::mutex progress_mutex;
  int done = 0;
  const std::vector<std::string> records = run_tasks_on_ranks(
      all.size(), threads,
      [&](const std::vector<std::size_t>& mine) {
        std::vector<std::string> out(mine.size());
        auto one = [&](std::size_t k, int inner) {
          const CensusTask& task = all[mine[k]];
          std::vector<CensusStart> starts = task.starts;
          if (task.with_sampled) starts.insert(starts.end(), sampled.begin(), sampled.end());
          out[k] = encode_census(rotor_census(study.rotor, study.controllers[task.controller].gains, task.Omega, starts,
                                              sweep, settings, inner));
          if (progress) {
            std::lock_guard<std::mutex> lock(progress_mutex);
            progress(std::min(total, ++done * ranks), total);
          }
        };
        // A task a thread while there are enough; else each task's starts over the threads.
        const int count = static_cast<int>(mine.size());
        if (count >= threads)
          parallel_for(count, threads, [&](int k) { one(static_cast<std::size_t>(k), 1); });
        else
          for (std::size_t k = 0; k < mine.size(); ++k) one(k, threads);
        return out;
      },
      weights);
  std::vector<SpeedCensus> censuses;
  for (const std::string& record : records) censuses.push_back(decode_census(record));
  return censuses;
}

}  // namespace

// Every controller's census speeds (a cache entry each; the key: the model, gains and settings, the census
// settings and every start it was given) and basin slices (each cell of the disc a start, once at rest and
// once with the velocity (0, attractors.velocity_bound)). The slices, the largest tasks, go first.
void run_census_stage(const Study& study, int threads, const ResultCache& cache,
                      std::vector<ControllerResults>& results,
                      const std::function<void(const std::string&, int, int)>& progress) {
  if (!study.attractors.enabled) return;
  const SweepSettings settings = sweep_settings(study, study.sweep.section_points);
  const CensusSettings& census = study.attractors.census;
  const std::vector<double>& omegas = study.attractors.speeds;
  struct Place {
    std::size_t controller;
    bool slice;
    std::size_t index;
    std::string key;
  };
  std::vector<CensusTask> tasks;
  std::vector<Place> places;
  int entries = 0;

  if (study.figures.wants(FigureKind::basin_slice)) {
    const std::size_t speeds = 2 * study.detail.speeds.size();  // two velocities a speed
    for (std::size_t c = 0; c < results.size(); ++c) {
      ControllerResults& r = results[c];
      r.slices.resize(speeds);
      for (std::size_t k = 0; k < speeds; ++k) {
        BasinSlice slice = slice_grid(study.detail.speeds[k / 2], slice_radius);
        if (k % 2 == 1) slice.velocity_y = census.velocity_bound;
        std::vector<CensusStart> starts;
        for (int j = 0; j < slice_cells; ++j)
          for (int i = 0; i < slice_cells; ++i) {
            if (std::hypot(slice.x[i], slice.y[j]) > slice_radius) continue;
            CensusStart s;
            s.state << slice.x[i], slice.y[j], slice.velocity_x, slice.velocity_y;
            s.origin = "slice";
            s.sampled = true;
            slice.start[j * slice_cells + i] = static_cast<int>(starts.size());
            starts.push_back(s);
          }
        const std::string key = ResultCache::key_of({{"purpose", "basin-slice"},
                                                     {"inputs", inputs_json(study.rotor, r.spec.gains, settings)},
                                                     {"omega", slice.Omega},
                                                     {"cells", slice_cells},
                                                     {"radius", slice_radius},
                                                     {"velocity", {slice.velocity_x, slice.velocity_y}},
                                                     {"census", census_key_json(census)}});
        ++entries;
        if (auto hit = cache.load_as(key, census_from_cache)) {
          slice.census = std::move(*hit);
        } else {
          tasks.push_back({c, slice.Omega, std::move(starts), false});
          places.push_back({c, true, k, key});
        }
        r.slices[k] = std::move(slice);
      }
    }
  }

  std::vector<std::vector<SpeedCensus>> speeds(results.size(), std::vector<SpeedCensus>(omegas.size()));
  for (std::size_t c = 0; c < results.size(); ++c) {
    ControllerResults& r = results[c];
    std::vector<std::vector<CensusStart>> extra = census_extra_starts(study, r.spec, omegas);
    for (std::size_t i = 0; i < omegas.size(); ++i) {
      for (const ChainResult& chain : r.chains)
        if (auto start = handed_over(chain, omegas[i])) extra[i].push_back(*start);
      nlohmann::json starts = nlohmann::json::array();
      for (const CensusStart& s : extra[i])
        starts.push_back({s.origin, s.state[0], s.state[1], s.state[2], s.state[3]});
      const std::string key = ResultCache::key_of({{"purpose", "census"},
                                                   {"inputs", inputs_json(study.rotor, r.spec.gains, settings)},
                                                   {"omega", omegas[i]},
                                                   {"census", census_key_json(census)},
                                                   {"extra", starts}});
      ++entries;
      if (auto hit = cache.load_as(key, census_from_cache)) {
        speeds[c][i] = std::move(*hit);
        continue;
      }
      tasks.push_back({c, omegas[i], std::move(extra[i]), true});
      places.push_back({c, false, i, key});
    }
  }

  const int cached = entries - static_cast<int>(tasks.size());
  if (progress) progress("census", cached, entries);
  std::vector<SpeedCensus> computed = run_census_tasks(study, tasks, threads, [&](int done, int) {
    if (progress) progress("census", cached + done, entries);
  });
  for (std::size_t k = 0; k < computed.size(); ++k) {
    const Place& place = places[k];
    cache.store(place.key, census_to_cache(computed[k]));
    if (place.slice)
      results[place.controller].slices[place.index].census = std::move(computed[k]);
    else
      speeds[place.controller][place.index] = std::move(computed[k]);
  }
  for (std::size_t c = 0; c < results.size(); ++c)
    results[c].census = finish_census(results[c].spec.name, census, study.attractors.limits, std::move(speeds[c]));
}

void run_census_worker(const Study& study, int threads) {
  if (study.attractors.enabled) run_census_tasks(study, {}, threads, {});
}

}  // namespace whirl
