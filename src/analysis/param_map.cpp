#include "analysis/param_map.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "analysis/byte_record.hpp"
#include "analysis/parallel.hpp"
#include "base/stopwatch.hpp"

namespace whirl {

MapChain summarise_chain(const ChainResult& chain, const Onset& onset, std::size_t index, double value) {
  MapChain out;
  out.index = index;
  out.value = value;
  out.direction = chain.spec.direction;
  out.onset = onset;
  out.seconds = chain.seconds;
  for (const SpeedResult& s : chain.speeds) {
    out.speeds.push_back({s.Omega, s.classification.response, s.max_radius});
    if (s.classification.response.kind != ResponseKind::struck_stator) continue;
    if (out.struck.size() > 0 && out.speeds.size() >= 2 &&
        out.speeds[out.speeds.size() - 2].response.kind == ResponseKind::struck_stator)
      out.struck.back().hi = s.Omega;
    else
      out.struck.push_back({s.Omega, s.Omega});
  }
  return out;
}

MapChain run_map_chain(const MapSpec& spec, std::size_t index) {
  const Stopwatch clock;
  const MapRow& row = spec.rows.at(spec.row_of(index));
  const ChainSpec chain{spec.controller, row.gains, spec.direction_of(index), spec.omegas};
  const std::vector<ChainResult> swept = run_sweeps(row.rotor, {chain}, row.settings, 1);
  const Onset onset = find_onset(row.rotor, swept.front(), row.settings, spec.onset_tol);
  MapChain out = summarise_chain(swept.front(), onset, index, row.value);
  out.seconds = clock.seconds();
  return out;
}

std::vector<MapChain> run_map_chains(const MapSpec& spec, const std::vector<std::size_t>& indices, int threads,
                                     const MapProgress& progress) {
  std::vector<MapChain> out(indices.size());
  std::mutex progress_mutex;
  int done = 0;
  const int total = static_cast<int>(indices.size());
  parallel_for(total, threads, [&](int k) {
    out[static_cast<std::size_t>(k)] = run_map_chain(spec, indices[static_cast<std::size_t>(k)]);
    if (!progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress(++done, total);
  });
  return out;
}

std::vector<std::vector<MapChain>> run_maps_chains(const std::vector<MapSpec>& maps,
                                                   const std::vector<std::vector<std::size_t>>& indices, int threads,
                                                   const MapProgress& progress) {
  struct Job {
    std::size_t map, slot;
  };
  std::vector<Job> jobs;
  std::vector<std::vector<MapChain>> out(maps.size());
  for (std::size_t m = 0; m < maps.size(); ++m) {
    out[m].resize(indices[m].size());
    for (std::size_t k = 0; k < indices[m].size(); ++k) jobs.push_back({m, k});
  }
  std::stable_sort(jobs.begin(), jobs.end(),
                   [&](const Job& a, const Job& b) { return maps[a.map].omegas.size() > maps[b.map].omegas.size(); });
  std::mutex progress_mutex;
  int done = 0;
  const int total = static_cast<int>(jobs.size());
  parallel_for(total, threads, [&](int j) {
    const Job& job = jobs[static_cast<std::size_t>(j)];
    out[job.map][job.slot] = run_map_chain(maps[job.map], indices[job.map][job.slot]);
    if (!progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    progress(++done, total);
  });
  return out;
}

std::vector<MapChain> run_map(const MapSpec& spec, int threads, const MapProgress& progress) {
  std::vector<std::size_t> all(spec.chain_count());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return run_map_chains(spec, all, threads, progress);
}

namespace {

constexpr std::uint32_t chain_tag = 0x3150414dU;  // "MAP1"
constexpr std::uint64_t max_items = 1u << 24;     // no map chain has 16 million speeds or bands

}  // namespace

std::string encode_map_chain(const MapChain& c) {
  ByteWriter w;
  w.u64(chain_tag);
  w.u64(c.index);
  w.f64(c.value);
  w.u64(c.direction == Direction::up ? 0 : 1);
  w.u64(c.speeds.size());
  for (const MapSpeed& s : c.speeds) {
    w.f64(s.Omega);
    w.response(s.response);
    w.f64(s.max_radius);
  }
  const Onset& o = c.onset;
  w.u64(o.found ? 1 : 0);
  w.f64(o.last_synchronous);
  w.f64(o.first_grid);
  w.f64(o.refined);
  w.response(o.after);
  w.i64(o.bisection_steps);
  w.u64(c.struck.size());
  for (const OmegaRange& r : c.struck) {
    w.f64(r.lo);
    w.f64(r.hi);
  }
  return w.take();
}

MapChain decode_map_chain(const std::string& bytes) {
  ByteReader r(bytes, "map chain", max_items);
  if (r.u64() != chain_tag) throw std::runtime_error("map chain: wrong tag");
  MapChain c;
  c.index = r.u64();
  c.value = r.f64();
  const std::uint64_t direction = r.u64();
  if (direction > 1) throw std::runtime_error("map chain: bad direction");
  c.direction = direction == 0 ? Direction::up : Direction::down;
  c.speeds.resize(r.count());
  for (MapSpeed& s : c.speeds) {
    s.Omega = r.f64();
    s.response = r.response();
    s.max_radius = r.f64();
  }
  Onset& o = c.onset;
  const std::uint64_t found = r.u64();
  if (found > 1) throw std::runtime_error("map chain: bad onset flag");
  o.found = found == 1;
  o.last_synchronous = r.f64();
  o.first_grid = r.f64();
  o.refined = r.f64();
  o.after = r.response();
  o.bisection_steps = static_cast<int>(r.i64());
  c.struck.resize(r.count());
  for (OmegaRange& band : c.struck) {
    band.lo = r.f64();
    band.hi = r.f64();
  }
  if (!r.done()) throw std::runtime_error("map chain: trailing bytes");
  return c;
}

std::vector<bool> map_mathieu_unstable(const MapSpec& spec, int threads) {
  const std::size_t nx = spec.omegas.size();
  std::vector<char> unstable(spec.rows.size() * nx, 0);
  parallel_for(static_cast<int>(spec.rows.size()), threads, [&](int row) {
    const MapRow& r = spec.rows[static_cast<std::size_t>(row)];
    for (std::size_t i = 0; i < nx; ++i)
      unstable[static_cast<std::size_t>(row) * nx + i] = !mathieu_check(r.rotor, r.gains, spec.omegas[i]).stable;
  });
  return {unstable.begin(), unstable.end()};
}

OnsetSlope onset_slope(const std::vector<MapChain>& chains, Direction direction) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  OnsetSlope out;
  out.value_from = std::numeric_limits<double>::infinity();
  out.value_to = -std::numeric_limits<double>::infinity();
  for (const MapChain& c : chains) {
    if (c.direction != direction || !c.onset.found) continue;
    const double x = c.value, y = c.onset.refined;
    n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
    out.value_from = std::min(out.value_from, x);
    out.value_to = std::max(out.value_to, x);
  }
  out.rows = static_cast<int>(n);
  const double denominator = n * sxx - sx * sx;
  if (n < 2 || !(std::abs(denominator) > 0)) {
    out.slope = out.intercept = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  out.slope = (n * sxy - sx * sy) / denominator;
  out.intercept = (sy - out.slope * sx) / n;
  return out;
}

}  // namespace whirl
