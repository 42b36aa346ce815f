// MPI ranks: map chains dealt round-robin and census tasks dealt as ranks ask, their bytes gathered on rank 0
// (Open MPI, optional at build).
#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <initializer_list>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "pipeline/map_ranks.hpp"

namespace whirl {

namespace {
bool started = false;

// mpirun (Open MPI, or any PMI/PMIx launcher) tells its children; a plain start stays a single process.
bool launched_by_mpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
}

std::thread initialising;  // MPI_Init_thread, started by start_ranks
bool ready = false;        // it has returned
int provided = 0;
int env_rank = -1, env_size = -1;  // from the launcher's environment, when it says

int env_number(std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (const char* text = std::getenv(name)) {
      char* end = nullptr;
      const long v = std::strtol(text, &end, 10);
      if (end != text && *end == '\0' && v >= 0 && v < (1L << 24)) return static_cast<int>(v);
    }
  return -1;
}

// MPI_Init has returned.
void join_init() {
  if (started && !ready) initialising.join();
  ready = true;
}

// Before any MPI call but MPI_Finalize and MPI_Abort: MPI_Init has returned, with threads allowed.
void ensure_ready() {
  join_init();
  if (started && provided < MPI_THREAD_MULTIPLE)
    throw std::runtime_error("MPI: the library does not give MPI_THREAD_MULTIPLE, which whirl's ranks need");
}

void check(int status, const char* what) {
  if (status != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

// Every rank's records on rank 0, rank by rank and in each rank's order; the other ranks get none. Each record
// travels as [8-byte length][bytes].
std::vector<std::string> gather_records(const std::vector<std::string>& mine) {
  ensure_ready();
  const int ranks = rank_count(), rank = rank_index();
  std::string blob;
  for (const std::string& bytes : mine) {
    const std::uint64_t n = bytes.size();
    blob.append(reinterpret_cast<const char*>(&n), sizeof n);
    blob += bytes;
  }
  int size = static_cast<int>(blob.size());
  std::vector<int> sizes(rank == 0 ? ranks : 0), offsets(rank == 0 ? ranks : 0);
  check(MPI_Gather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD), "gathering record sizes");
  std::string all;
  if (rank == 0) {
    long long at = 0;
    for (int r = 0; r < ranks; ++r) offsets[r] = static_cast<int>(at), at += sizes[r];
    all.resize(static_cast<std::size_t>(at));
  }
  check(MPI_Gatherv(blob.data(), size, MPI_BYTE, all.data(), sizes.data(), offsets.data(), MPI_BYTE, 0, MPI_COMM_WORLD),
        "gathering records");
  std::vector<std::string> records;
  for (std::size_t at = 0; at < all.size();) {
    std::uint64_t n = 0;
    if (all.size() - at < sizeof n) throw std::runtime_error("MPI: truncated record");
    std::memcpy(&n, all.data() + at, sizeof n);
    at += sizeof n;
    if (all.size() - at < n) throw std::runtime_error("MPI: truncated record");
    records.push_back(all.substr(at, n));
    at += n;
  }
  return records;
}
}  // namespace

// MPI_Init takes about half a second (the launcher's wire-up); it runs on a thread of its own while whirl reads
// the study and starts on the first tasks (run_tasks_on_ranks deals each rank its first run before any
// message). Any thread may then call MPI (MPI_THREAD_MULTIPLE); only one does at a time.
void start_ranks(int&, char**&) {
  if (!launched_by_mpirun()) return;
  started = true;
  env_rank = env_number({"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"});
  env_size = env_number({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"});
  // Every rank on this one machine: Open MPI's shared-memory point-to-point layer (ob1) is what carries the
  // messages anyway, and probing for a network layer (UCX) first costs each start a fixed fraction of a
  // second (docs/maps.md). A user's own choice (OMPI_MCA_pml, or mpirun --mca pml) is kept; ranks spread
  // over machines are left to the library. Every rank sees the same sizes, so all choose alike.
  const int local_size = env_number({"OMPI_COMM_WORLD_LOCAL_SIZE"});
  if (env_size > 0 && local_size == env_size) setenv("OMPI_MCA_pml", "ob1", 0);
  initialising = std::thread([] { MPI_Init_thread(nullptr, nullptr, MPI_THREAD_MULTIPLE, &provided); });
}

void finish_ranks() {
  if (!started) return;
  join_init();
  MPI_Finalize();
  started = false;
}

bool mpi_available() { return true; }

void abort_ranks(int status) {
  if (started && rank_count() > 1) {
    join_init();
    MPI_Abort(MPI_COMM_WORLD, status);
  }
}

int rank_index() {
  if (!started) return 0;
  if (env_rank >= 0) return env_rank;
  ensure_ready();
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int rank_count() {
  if (!started) return 1;
  if (env_size >= 1) return env_size;
  ensure_ready();
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

std::vector<std::size_t> chains_of_rank(std::size_t chain_count, int rank, int ranks) {
  std::vector<std::size_t> out;
  for (std::size_t i = static_cast<std::size_t>(rank); i < chain_count; i += static_cast<std::size_t>(ranks))
    out.push_back(i);
  return out;
}

std::string broadcast_from_rank0(std::string bytes) {
  if (rank_count() == 1) return bytes;
  ensure_ready();
  unsigned long long size = bytes.size();
  check(MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD), "sending a plan's size");
  if (size > static_cast<unsigned long long>(std::numeric_limits<int>::max()))
    throw std::runtime_error("MPI: a plan beyond 2 GiB");
  bytes.resize(size);
  check(MPI_Bcast(bytes.data(), static_cast<int>(size), MPI_BYTE, 0, MPI_COMM_WORLD), "sending a plan");
  return bytes;
}

namespace {

constexpr int ask_tag = 27, deal_tag = 28;

// Pauses between polls while a rank waits: from 50 µs, doubling to 2 ms. A rank with nothing to do leaves its
// core to those still computing (on a shared or oversubscribed machine a busy wait steals it from them), and
// wakes at most 500 times a second.
class Backoff {
 public:
  void pause() {
    std::this_thread::sleep_for(std::chrono::microseconds(wait_));
    wait_ = std::min(2000, 2 * wait_);
  }
  void reset() { wait_ = 50; }

 private:
  int wait_ = 50;
};

// Waits for `request` without spinning.
void wait_quietly(MPI_Request& request, const char* what) {
  Backoff backoff;
  for (int done = 0;;) {
    check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), what);
    if (done) return;
    backoff.pause();
  }
}

// The next tasks a rank is dealt, [first, first + count): guided self-scheduling — consecutive tasks weighing
// half an even share of the weight left (the weight of a task: its cost as the caller estimates it, 1 when it
// does not say), at least `least` tasks (a rank's threads), so that the last tasks go out one by one.
struct Deal {
  std::size_t first = 0, count = 0;
};
class Dealer {
 public:
  Dealer(const std::vector<double>& weights, int ranks, int least)
      : weights_(weights), ranks_(ranks), least_(static_cast<std::size_t>(std::max(1, least))) {
    for (double w : weights_) left_ += w;
  }
  Deal next() {
    std::lock_guard<std::mutex> lock(mutex_);
    const double target = left_ / (2.0 * ranks_);
    Deal deal{next_, 0};
    double taken = 0.0;
    while (next_ < weights_.size() && (deal.count < least_ || taken < target)) {
      taken += weights_[next_++];
      ++deal.count;
    }
    left_ -= taken;
    return deal;
  }

 private:
  std::vector<double> weights_;
  int ranks_;
  std::size_t least_, next_ = 0;
  double left_ = 0.0;
  std::mutex mutex_;
};

std::vector<std::size_t> tasks_of(const Deal& deal) {
  std::vector<std::size_t> tasks(deal.count);
  for (std::size_t k = 0; k < deal.count; ++k) tasks[k] = deal.first + k;
  return tasks;
}

// [8-byte first task][records as gather_records sends them]: a worker's finished tasks and its next request.
std::string pack(std::size_t first, const std::vector<std::string>& records) {
  std::string blob;
  const std::uint64_t f = first;
  blob.append(reinterpret_cast<const char*>(&f), sizeof f);
  for (const std::string& bytes : records) {
    const std::uint64_t n = bytes.size();
    blob.append(reinterpret_cast<const char*>(&n), sizeof n);
    blob += bytes;
  }
  return blob;
}

void unpack(const std::string& blob, std::vector<std::string>& out, std::vector<bool>& filled) {
  std::uint64_t first = 0;
  if (blob.size() < sizeof first) throw std::runtime_error("MPI: truncated results");
  std::memcpy(&first, blob.data(), sizeof first);
  for (std::size_t at = sizeof first, task = first; at < blob.size(); ++task) {
    std::uint64_t n = 0;
    if (blob.size() - at < sizeof n) throw std::runtime_error("MPI: truncated record");
    std::memcpy(&n, blob.data() + at, sizeof n);
    at += sizeof n;
    if (blob.size() - at < n) throw std::runtime_error("MPI: truncated record");
    if (task >= out.size() || filled[task]) throw std::runtime_error("MPI: a task's result out of place");
    out[task] = blob.substr(at, n);
    filled[task] = true;
    at += n;
  }
}

}  // namespace

std::vector<std::string> run_tasks_on_ranks(std::size_t count, int threads, const RankTasks& compute,
                                            const std::vector<double>& weights) {
  const int ranks = rank_count(), rank = rank_index();
  if (ranks == 1) {
    std::vector<std::size_t> all(count);
    for (std::size_t i = 0; i < count; ++i) all[i] = i;
    return compute(all);
  }
  // Every rank's first run, dealt alike on every rank before any message: each starts computing at once, while
  // MPI may still be starting (start_ranks).
  if (!weights.empty() && weights.size() != count) throw std::logic_error("run_tasks_on_ranks: a weight a task");
  Dealer dealer(weights.empty() ? std::vector<double>(count, 1.0) : weights, ranks, threads);
  std::vector<Deal> first(static_cast<std::size_t>(ranks));
  for (Deal& deal : first) deal = dealer.next();
  if (rank != 0) {
    // Compute, then send the results with a request for more, until rank 0 deals none.
    for (Deal mine = first[static_cast<std::size_t>(rank)];;) {
      const std::vector<std::string> records = compute(tasks_of(mine));
      if (records.size() != mine.count) throw std::runtime_error("MPI: a task returned no record");
      const std::string results = pack(mine.first, records);
      ensure_ready();
      MPI_Request send = MPI_REQUEST_NULL, receive = MPI_REQUEST_NULL;
      check(MPI_Isend(results.data(), static_cast<int>(results.size()), MPI_BYTE, 0, ask_tag, MPI_COMM_WORLD, &send),
            "asking for tasks");
      unsigned long long deal[2] = {0, 0};
      check(MPI_Irecv(deal, 2, MPI_UNSIGNED_LONG_LONG, 0, deal_tag, MPI_COMM_WORLD, &receive), "receiving tasks");
      wait_quietly(send, "asking for tasks");
      wait_quietly(receive, "receiving tasks");
      if (deal[1] == 0) return {};
      mine = {static_cast<std::size_t>(deal[0]), static_cast<std::size_t>(deal[1])};
    }
  }
  // Rank 0: a thread computes what it deals itself while this thread serves the other ranks.
  std::vector<std::string> out(count);
  std::vector<bool> filled(count, false);
  std::mutex out_mutex;
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  std::thread own([&] {
    try {
      for (Deal deal = first[0]; deal.count > 0; deal = failed ? Deal{} : dealer.next()) {
        std::vector<std::string> records = compute(tasks_of(deal));
        if (records.size() != deal.count) throw std::runtime_error("MPI: a task returned no record");
        std::lock_guard<std::mutex> lock(out_mutex);
        for (std::size_t k = 0; k < deal.count; ++k)
          out[deal.first + k] = std::move(records[k]), filled[deal.first + k] = true;
      }
    } catch (...) {
      failure = std::current_exception();
      failed = true;
    }
  });
  std::exception_ptr serving_failure;
  try {
    ensure_ready();
    int serving = ranks - 1;
    Backoff backoff;
    while (serving > 0) {
      int waiting = 0;
      MPI_Status status;
      check(MPI_Iprobe(MPI_ANY_SOURCE, ask_tag, MPI_COMM_WORLD, &waiting, &status), "waiting for a rank");
      if (!waiting) {
        backoff.pause();
        continue;
      }
      backoff.reset();
      int size = 0;
      check(MPI_Get_count(&status, MPI_BYTE, &size), "sizing a rank's results");
      std::string blob(static_cast<std::size_t>(size), '\0');
      check(MPI_Recv(blob.data(), size, MPI_BYTE, status.MPI_SOURCE, ask_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
            "receiving a rank's results");
      {
        std::lock_guard<std::mutex> lock(out_mutex);
        unpack(blob, out, filled);
      }
      // After a failure on this rank nothing more is dealt; the other ranks finish and stop.
      const Deal deal = failed ? Deal{} : dealer.next();
      unsigned long long next[2] = {deal.first, deal.count};
      check(MPI_Send(next, 2, MPI_UNSIGNED_LONG_LONG, status.MPI_SOURCE, deal_tag, MPI_COMM_WORLD), "dealing tasks");
      if (deal.count == 0) --serving;
    }
  } catch (...) {
    serving_failure = std::current_exception();
    failed = true;  // the own thread still ends its run; the other ranks are ended by abort_ranks
  }
  own.join();
  if (serving_failure) std::rethrow_exception(serving_failure);
  if (failure) std::rethrow_exception(failure);
  for (std::size_t i = 0; i < count; ++i)
    if (!filled[i]) throw std::runtime_error("MPI: a task is missing from the results");
  return out;
}

std::vector<MapChain> run_map_on_ranks(const MapSpec& spec, int threads, const MapProgress& progress) {
  std::vector<std::size_t> all(spec.chain_count());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return run_chains_on_ranks(spec, std::move(all), threads, progress);
}

std::vector<std::vector<MapChain>> run_maps_on_ranks(const std::vector<MapSpec>& maps,
                                                     const std::vector<std::vector<std::size_t>>& indices, int threads,
                                                     const MapProgress& progress) {
  if (rank_count() == 1) return run_maps_chains(maps, indices, threads, progress);
  // Every map goes through the ranks, even with nothing missing: all ranks make the same calls.
  int total = 0, before = 0;
  for (const std::vector<std::size_t>& list : indices) total += static_cast<int>(list.size());
  std::vector<std::vector<MapChain>> out;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    out.push_back(run_chains_on_ranks(maps[m], m < indices.size() ? indices[m] : std::vector<std::size_t>{}, threads,
                                      [&](int done, int) {
                                        if (progress) progress(before + done, total);
                                      }));
    before += m < indices.size() ? static_cast<int>(indices[m].size()) : 0;
  }
  return out;
}

std::vector<MapChain> run_chains_on_ranks(const MapSpec& spec, std::vector<std::size_t> indices, int threads,
                                          const MapProgress& progress) {
  const int ranks = rank_count(), rank = rank_index();
  if (ranks == 1) return run_map_chains(spec, indices, threads, progress);
  ensure_ready();
  // Rank 0's list, to every rank.
  unsigned long long count = indices.size();
  check(MPI_Bcast(&count, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD), "sending the chain count");
  std::vector<unsigned long long> list(indices.begin(), indices.end());
  list.resize(count);
  check(MPI_Bcast(list.data(), static_cast<int>(count), MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD),
        "sending the chains");
  indices.assign(list.begin(), list.end());
  for (std::size_t i : indices)
    if (i >= spec.chain_count()) throw std::runtime_error("MPI: chain index beyond the map");

  const std::size_t total = indices.size();
  std::vector<std::size_t> mine;
  for (std::size_t k : chains_of_rank(total, rank, ranks)) mine.push_back(indices[k]);
  const MapProgress scaled = [&](int done, int) {
    if (progress) progress(std::min<int>(static_cast<int>(total), done * ranks), static_cast<int>(total));
  };
  const std::vector<MapChain> computed = run_map_chains(spec, mine, threads, scaled);

  std::vector<std::string> records;
  for (const MapChain& c : computed) records.push_back(encode_map_chain(c));
  const std::vector<std::string> gathered = gather_records(records);
  if (rank != 0) return {};
  std::vector<std::optional<MapChain>> by_index(spec.chain_count());
  for (const std::string& record : gathered) {
    MapChain c = decode_map_chain(record);
    if (c.index >= by_index.size() || by_index[c.index]) throw std::runtime_error("MPI: chain index out of place");
    by_index[c.index] = std::move(c);
  }
  std::vector<MapChain> out;
  for (std::size_t i : indices) {
    if (!by_index[i]) throw std::runtime_error("MPI: a chain is missing from the gathered results");
    out.push_back(*by_index[i]);
  }
  return out;
}

}  // namespace whirl
