// SPDX-License-Identifier: BSD-3-Clause
#include "run/distributed.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iterator>
#include <mutex>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <utility>

#ifdef OLFSEARCH_WITH_MPI
#include <mpi.h>
#endif

#include "run/fnv1a.hpp"
#include "eval/progress.hpp"

namespace olfsearch::run {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Sorts the journal's records and checks them against the run; returns the indices
// still to run, ascending.
std::vector<std::uint64_t> pending_indices(std::uint64_t episodes, std::vector<eval::EpisodeRecord>& finished) {
  std::sort(finished.begin(), finished.end(),
            [](const eval::EpisodeRecord& a, const eval::EpisodeRecord& b) { return a.index < b.index; });
  std::vector<std::uint64_t> pending;
  pending.reserve(episodes - std::min<std::uint64_t>(episodes, finished.size()));
  std::uint64_t next = 0;
  for (std::size_t k = 0; k < finished.size(); ++k) {
    const std::uint64_t index = finished[k].index;
    if (index >= episodes) {
      throw std::invalid_argument("a finished record has episode index " + std::to_string(index) +
                                  ", beyond the run's " + std::to_string(episodes) + " episodes");
    }
    if (k > 0 && finished[k - 1].index == index) {
      throw std::invalid_argument("episode " + std::to_string(index) + " is finished twice");
    }
    for (; next < index; ++next) pending.push_back(next);
    next = index + 1;
  }
  for (; next < episodes; ++next) pending.push_back(next);
  return pending;
}

// The finished and the fresh records, each ordered by index, as one run ordered by index:
// a merge, since a sort of 10^6 records is a tenth of a second that rank 0 would spend
// while the other ranks wait.
std::vector<eval::EpisodeRecord> merged(std::vector<eval::EpisodeRecord> finished, std::vector<eval::EpisodeRecord> fresh) {
  if (finished.empty()) return fresh;
  std::vector<eval::EpisodeRecord> all;
  all.reserve(finished.size() + fresh.size());
  std::merge(std::make_move_iterator(finished.begin()), std::make_move_iterator(finished.end()),
             std::make_move_iterator(fresh.begin()), std::make_move_iterator(fresh.end()), std::back_inserter(all),
             [](const eval::EpisodeRecord& a, const eval::EpisodeRecord& b) { return a.index < b.index; });
  return all;
}

void write_load(const Distribution& distribution, const RankLoad& load) {
  if (distribution.load != nullptr) *distribution.load = load;
}

// A job of one: the evaluator, on the episodes the journal lacks.
eval::Evaluation evaluate_here(const eval::Scenario& scenario, const policies::Policy& policy, std::uint64_t episodes,
                               const eval::EvaluatorOptions& options, RunJournal journal,
                               const Distribution& distribution) {
  const eval::Evaluator evaluator(scenario, policy, options);
  eval::Evaluation evaluation;
  evaluation.config = evaluator.run_config(episodes);
  const auto started = Clock::now();
  const std::vector<std::uint64_t> pending = pending_indices(episodes, journal.finished);
  evaluation.threads = evaluator.threads_for(std::max<std::size_t>(pending.size(), 1));
  std::vector<eval::EpisodeRecord> fresh = evaluator.run(pending, journal.sink);
  const std::uint64_t ran = fresh.size();
  evaluation.records = merged(std::move(journal.finished), std::move(fresh));
  evaluation.wall_seconds = seconds_since(started);
  write_load(distribution, {ran > 0 ? 1U : 0U, ran, evaluation.records.size()});
  return evaluation;
}

#ifdef OLFSEARCH_WITH_MPI

constexpr int kWorkTag = 1;     // rank 0 -> rank: ranges [begin, end) of indices; none: stop
constexpr int kRecordsTag = 2;  // rank -> rank 0: the records of the last chunk (none at first)
constexpr std::chrono::microseconds kPollInterval{200};
// Rank 0's main thread between looks for the other ranks' records. It shares a core with
// rank 0's own worker, so every look takes that core from it; but a rank's records leave
// by a blocking send, which for a message this long waits until rank 0 has seen it, so
// the interval is also each other rank's idle time per chunk. Hence short and fixed: a
// back-off while nothing arrives idles the other ranks (docs/performance.md, MPI).
constexpr std::chrono::microseconds kDealerPollInterval{1000};
constexpr int kChunksInFlight = 2;
constexpr std::chrono::microseconds kIdlePollInterval{2000};  // at the end, when latency is no matter
constexpr std::chrono::milliseconds kAbortDrainTime{250};     // before MPI_Abort, for the error line
constexpr std::chrono::milliseconds kProgressInterval{250};
// Broadcasts in pieces, since MPI counts are ints.
constexpr std::size_t kBroadcastPiece = std::size_t{1} << 30;

// Records as bytes: six 64-bit words (index, seed, steps, status, hits, error length),
// then the error's bytes. Ranks run the same binary, so native byte order serves.
void pack(const eval::EpisodeRecord& r, std::vector<char>& out) {
  const std::uint64_t words[6] = {r.index,
                                  r.seed,
                                  static_cast<std::uint64_t>(r.steps),
                                  static_cast<std::uint64_t>(r.status),
                                  static_cast<std::uint64_t>(r.hits),
                                  r.error.size()};
  const std::size_t at = out.size();
  out.resize(at + sizeof words + r.error.size());
  std::memcpy(out.data() + at, words, sizeof words);
  std::memcpy(out.data() + at + sizeof words, r.error.data(), r.error.size());
}

// Calls take(record) for each record of `bytes`, in order: rank 0 places each where it
// belongs at once, with no vector of the chunk's records in between.
template <class Take>
void unpack(const std::vector<char>& bytes, Take&& take) {
  std::size_t at = 0;
  std::uint64_t words[6];
  eval::EpisodeRecord r;
  while (at < bytes.size()) {
    std::memcpy(words, bytes.data() + at, sizeof words);
    at += sizeof words;
    r.index = words[0];
    r.seed = words[1];
    r.steps = static_cast<long>(words[2]);
    r.status = static_cast<eval::EpisodeStatus>(words[3]);
    r.hits = static_cast<long>(words[4]);
    r.error.assign(bytes.data() + at, words[5]);
    at += words[5];
    take(r);
  }
}

// Non-blocking operations completed by polling with sleeps in between: MPI's own
// blocking calls spin, which would take a core from the ranks still computing.
void wait_for(MPI_Request& request, std::chrono::microseconds interval = kPollInterval) {
  int done = 0;
  for (;;) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done != 0) return;
    std::this_thread::sleep_for(interval);
  }
}

void send(const void* data, std::size_t count, MPI_Datatype type, int destination, int tag) {
  MPI_Request request;
  MPI_Isend(data, static_cast<int>(count), type, destination, tag, MPI_COMM_WORLD, &request);
  wait_for(request);
}

// The records of a chunk, to rank 0. A message this long crosses in many fragments, each
// of which moves only while MPI is called on both sides: polled with sleeps in between,
// as send() polls, it would wait one sleep per fragment (milliseconds each on a busy
// machine), longer than the chunk took to run. Rank 0 receives such a message as soon as
// it sees it, so the blocking call spins only briefly.
void send_records(const std::vector<char>& bytes) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, 0, kRecordsTag, MPI_COMM_WORLD);
}

// Receives the message `status` describes (probed already) into `data`, whose storage is
// kept from one message to the next.
template <class T>
void receive_probed(const MPI_Status& status, MPI_Datatype type, std::vector<T>& data) {
  int count = 0;
  MPI_Get_count(&status, type, &count);
  data.resize(static_cast<std::size_t>(count));
  MPI_Recv(data.data(), count, type, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

// Receives one message of `tag` from `source`, whatever its length.
template <class T>
std::vector<T> receive(int source, int tag, MPI_Datatype type) {
  int arrived = 0;
  MPI_Status status;
  for (;;) {
    MPI_Iprobe(source, tag, MPI_COMM_WORLD, &arrived, &status);
    if (arrived != 0) break;
    std::this_thread::sleep_for(kPollInterval);
  }
  std::vector<T> data;
  receive_probed(status, type, data);
  return data;
}

void broadcast(void* data, std::size_t bytes) {
  auto* at = static_cast<char*>(data);
  for (std::size_t done = 0; done < bytes;) {
    const std::size_t piece = std::min(kBroadcastPiece, bytes - done);
    MPI_Request request;
    MPI_Ibcast(at + done, static_cast<int>(piece), MPI_BYTE, 0, MPI_COMM_WORLD, &request);
    wait_for(request);
    done += piece;
  }
}

std::uint64_t all_reduce(std::uint64_t value, MPI_Op op) {
  std::uint64_t result = 0;
  MPI_Request request;
  MPI_Iallreduce(&value, &result, 1, MPI_UINT64_T, op, MPI_COMM_WORLD, &request);
  wait_for(request);
  return result;
}

// A chunk as ranges [begin, end): pending indices are mostly consecutive.
std::vector<std::uint64_t> to_ranges(std::span<const std::uint64_t> indices) {
  std::vector<std::uint64_t> ranges;
  for (std::size_t k = 0; k < indices.size(); ++k) {
    if (k == 0 || indices[k] != ranges.back()) {
      ranges.push_back(indices[k]);
      ranges.push_back(indices[k] + 1);
    } else {
      ++ranges.back();
    }
  }
  return ranges;
}

std::vector<std::uint64_t> from_ranges(const std::vector<std::uint64_t>& ranges) {
  std::vector<std::uint64_t> indices;
  for (std::size_t k = 0; k + 1 < ranges.size(); k += 2) {
    for (std::uint64_t i = ranges[k]; i < ranges[k + 1]; ++i) indices.push_back(i);
  }
  return indices;
}

// Deals the pending indices in chunks, to rank 0's own worker and to the other ranks.
// Chunks shrink as the work runs out (guided self-scheduling: a share of what remains), so
// that the ranks finish together: the last chunks, which decide who waits at the end,
// are small, while the first are large enough that few messages cross.
class ChunkDealer {
 public:
  ChunkDealer(std::vector<std::uint64_t> pending, int ranks, std::uint64_t max_chunk)
      : pending_(std::move(pending)),
        shares_(8 * static_cast<std::uint64_t>(ranks)),
        max_chunk_(max_chunk),
        min_chunk_(std::clamp<std::uint64_t>(pending_.size() / (64 * static_cast<std::uint64_t>(ranks)), 1, max_chunk)) {}

  // The next chunk; empty when all are dealt or after cancel().
  std::vector<std::uint64_t> next() {
    const std::lock_guard lock(mutex_);
    const std::size_t begin = dealt_;
    const std::uint64_t remaining = pending_.size() - dealt_;
    const std::uint64_t size = std::clamp<std::uint64_t>(remaining / shares_, min_chunk_, max_chunk_);
    dealt_ = std::min<std::size_t>(pending_.size(), dealt_ + size);
    return {pending_.begin() + static_cast<std::ptrdiff_t>(begin),
            pending_.begin() + static_cast<std::ptrdiff_t>(dealt_)};
  }
  void cancel() {
    const std::lock_guard lock(mutex_);
    dealt_ = pending_.size();
  }
  std::size_t size() const { return pending_.size(); }

 private:
  std::mutex mutex_;
  const std::vector<std::uint64_t> pending_;
  const std::uint64_t shares_;
  const std::uint64_t max_chunk_;
  const std::uint64_t min_chunk_;
  std::size_t dealt_ = 0;
};

// The place of `index` among ascending distinct indices. Where that is the index itself
// (all of a fresh run's, a resumed run's up to its first finished episode) no search is
// needed: rank 0 places every record of the run.
std::size_t place_among(const std::vector<std::uint64_t>& ascending, std::uint64_t index) {
  if (index < ascending.size() && ascending[index] == index) return static_cast<std::size_t>(index);
  return static_cast<std::size_t>(std::lower_bound(ascending.begin(), ascending.end(), index) - ascending.begin());
}

// Rank 0: deals chunks to the other ranks from the main thread (the only one that calls
// MPI) while a second thread runs chunks here; every record goes through `deliver`.
std::vector<eval::EpisodeRecord> coordinate(const eval::Evaluator& evaluator, std::vector<std::uint64_t> pending,
                                            int ranks, const eval::RecordSink& sink,
                                            const eval::EvaluatorOptions& options, std::uint64_t max_chunk,
                                            RankLoad& load) {
  // Each record goes to its place among the pending indices (ascending), so that the run
  // comes out ordered by index whatever order the chunks came back in.
  const std::vector<std::uint64_t> order = pending;
  ChunkDealer dealer(std::move(pending), ranks, max_chunk);
  std::mutex mutex;
  std::vector<eval::EpisodeRecord> collected(dealer.size());
  std::atomic<std::size_t> done{0};
  const auto deliver = [&](const eval::EpisodeRecord& r) {
    const std::size_t slot = place_among(order, r.index);
    const std::lock_guard lock(mutex);
    if (sink) sink(r);
    collected[slot] = r;
    done.fetch_add(1, std::memory_order_relaxed);
  };

  // The progress line's clock starts before the local worker does (cf. Evaluator::run).
  std::optional<eval::ProgressLine> line;
  if (options.progress != nullptr) line.emplace(*options.progress, dealer.size(), options.progress_label);
  std::exception_ptr local_failure;
  std::atomic<bool> local_failed{false};
  std::atomic<bool> local_running{true};
  std::jthread local([&] {
    try {
      for (auto chunk = dealer.next(); !chunk.empty(); chunk = dealer.next()) {
        evaluator.run(chunk, deliver);
        ++load.chunks;
        load.episodes += chunk.size();
      }
    } catch (...) {
      local_failure = std::current_exception();
      local_failed = true;
    }
    local_running = false;
  });

  auto shown = Clock::now();
  std::vector<char> received;  // the last chunk's records as bytes
  try {
    // Each other rank has kChunksInFlight requests open until it is told, once for each, to stop.
    for (int active = kChunksInFlight * (ranks - 1); (active > 0 && !local_failed) || local_running;) {
      int arrived = 0;
      MPI_Status status;
      if (active > 0 && !local_failed) MPI_Iprobe(MPI_ANY_SOURCE, kRecordsTag, MPI_COMM_WORLD, &arrived, &status);
      if (arrived == 0) {
        if (line && Clock::now() - shown >= kProgressInterval) {
          line->update(done);
          shown = Clock::now();
        }
        std::this_thread::sleep_for(kDealerPollInterval);
        continue;
      }
      receive_probed(status, MPI_BYTE, received);
      unpack(received, deliver);
      const std::vector<std::uint64_t> chunk = dealer.next();
      const std::vector<std::uint64_t> ranges = to_ranges(chunk);
      send(ranges.data(), ranges.size(), MPI_UINT64_T, status.MPI_SOURCE, kWorkTag);
      if (chunk.empty()) --active;
    }
  } catch (...) {
    dealer.cancel();
    throw;  // the jthread joins
  }
  local.join();
  if (local_failure) std::rethrow_exception(local_failure);
  if (line && options.progress_end == eval::ProgressEnd::erase) line->erase();
  if (line && options.progress_end == eval::ProgressEnd::keep) line->finish(done);
  return collected;
}

// Every other rank: asks for chunks and returns their records until told to stop. It asks
// for kChunksInFlight chunks at first and for one more with the records of each it ran, so
// that the next is here before the last is done. It holds the records of one chunk at a
// time: they leave as bytes before the next is run.
RankLoad work(const eval::Evaluator& evaluator) {
  RankLoad load;
  std::vector<char> bytes;
  for (int k = 0; k < kChunksInFlight; ++k) send_records(bytes);  // requests without records
  for (int open = kChunksInFlight; open > 0;) {
    const std::vector<std::uint64_t> chunk = from_ranges(receive<std::uint64_t>(0, kWorkTag, MPI_UINT64_T));
    --open;
    if (chunk.empty()) continue;  // told to stop: every request still open is answered so
    bytes.clear();
    const std::vector<eval::EpisodeRecord> records = evaluator.run(chunk);
    for (const eval::EpisodeRecord& r : records) pack(r, bytes);
    ++load.chunks;
    load.episodes += records.size();
    load.most_records_held = std::max<std::uint64_t>(load.most_records_held, records.size());
    send_records(bytes);
    ++open;
  }
  return load;
}

eval::Evaluation evaluate_over_job(const eval::Scenario& scenario, const policies::Policy& policy,
                                   std::uint64_t episodes, const eval::EvaluatorOptions& options, RunJournal journal,
                                   const Distribution& distribution) {
  const int rank = process_rank();
  const int ranks = process_count();
  eval::EvaluatorOptions quiet = options;
  quiet.progress = nullptr;
  const eval::Evaluator evaluator(scenario, policy, quiet);
  eval::Evaluation evaluation;
  evaluation.config = evaluator.run_config(episodes);
  evaluation.ranks = static_cast<unsigned>(ranks);

  // Every rank learns whether all run the same configuration (the largest hash, and the
  // largest complement, equal its own on every rank exactly when all hashes are equal).
  const std::uint64_t hash = fnv1a64(nlohmann::json(evaluation.config).dump());
  const bool same = all_reduce(hash, MPI_MAX) == hash && all_reduce(~hash, MPI_MAX) == ~hash;
  if (!same) throw std::invalid_argument("the ranks of the MPI job were started with different runs");
  const std::uint64_t threads = evaluator.threads_for(std::max<std::uint64_t>(episodes / ranks, 1));
  evaluation.threads = static_cast<unsigned>(all_reduce(threads, MPI_SUM));

  const auto started = Clock::now();
  RankLoad load;
  if (rank == 0) {
    std::vector<std::uint64_t> pending = pending_indices(episodes, journal.finished);
    std::vector<eval::EpisodeRecord> fresh =
        coordinate(evaluator, std::move(pending), ranks, journal.sink, options, distribution.max_chunk, load);
    evaluation.records = merged(std::move(journal.finished), std::move(fresh));
    load.most_records_held = evaluation.records.size();
    evaluation.wall_seconds = seconds_since(started);
  } else {
    load = work(evaluator);
  }
  // The records stay on rank 0; every rank learns the run's wall time.
  share_bytes(&evaluation.wall_seconds, sizeof evaluation.wall_seconds);
  write_load(distribution, load);
  return evaluation;
}

#endif  // OLFSEARCH_WITH_MPI

}  // namespace

bool launched_by_mpirun() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

#ifdef OLFSEARCH_WITH_MPI
namespace {

// Whether Open MPI's launcher says that every rank of the job runs on this host.
bool job_on_one_host() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  return size != nullptr && local != nullptr && std::string_view(size) == std::string_view(local);
}

}  // namespace
#endif

MpiSession::MpiSession([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef OLFSEARCH_WITH_MPI
  if (!launched_by_mpirun()) return;
  // On one host the ranks talk through shared memory, which Open MPI's ob1 layer serves
  // as well as UCX does, and UCX's start-up costs about 0.2 s per job (measured on 2 ranks,
  // against 0.42 s for the whole launch): a job of many short runs pays it every time.
  // Across hosts UCX (the fast networks' layer) stays Open MPI's choice, and a layer the
  // user names (OMPI_MCA_pml) is never overridden.
  if (job_on_one_host()) setenv("OMPI_MCA_pml", "ob1", 0);
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    throw std::runtime_error("cannot join the MPI job (MPI_Init_thread failed)");
  }
  joined_ = true;
#endif
}

MpiSession::~MpiSession() {
#ifdef OLFSEARCH_WITH_MPI
  int finalized = 0;
  if (!joined_ || MPI_Finalized(&finalized) != MPI_SUCCESS || finalized != 0) return;
  // MPI_Finalize waits for every rank, spinning: a rank done early would take a core
  // from rank 0 while it writes the outputs. Waiting here first, asleep, avoids that.
  MPI_Request request;
  if (MPI_Ibarrier(MPI_COMM_WORLD, &request) == MPI_SUCCESS) wait_for(request, kIdlePollInterval);
  MPI_Finalize();
#endif
}

int MpiSession::rank() const { return process_rank(); }
int MpiSession::size() const { return process_count(); }

void MpiSession::abort([[maybe_unused]] int status) const {
#ifdef OLFSEARCH_WITH_MPI
  if (joined_ && size() > 1) {
    // MPI_Abort may kill the job before the launcher has forwarded what this process
    // wrote last (Open MPI says as much), and that is the error line: give it the time.
    // Exiting instead would forward it for sure, but leave the other ranks waiting for
    // ever under a launcher that does not end the job when one process fails.
    std::fflush(nullptr);
    std::this_thread::sleep_for(kAbortDrainTime);
    MPI_Abort(MPI_COMM_WORLD, status);
  }
#endif
}

#ifdef OLFSEARCH_WITH_MPI
namespace {

// Whether MPI calls may be made now: joined, and not yet finalised.
bool mpi_active() {
  int initialized = 0;
  int finalized = 0;
  MPI_Initialized(&initialized);
  MPI_Finalized(&finalized);
  return initialized != 0 && finalized == 0;
}

}  // namespace
#endif

int process_rank() {
#ifdef OLFSEARCH_WITH_MPI
  if (mpi_active()) {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    return rank;
  }
#endif
  return 0;
}

int process_count() {
#ifdef OLFSEARCH_WITH_MPI
  if (mpi_active()) {
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    return size;
  }
#endif
  return 1;
}

eval::Evaluation evaluate_across_ranks(const eval::Scenario& scenario, const policies::Policy& policy,
                                       std::uint64_t episodes, const eval::EvaluatorOptions& options,
                                       RunJournal journal, const Distribution& distribution) {
  if (episodes == 0) throw std::invalid_argument("an evaluation needs at least one episode");
  if (distribution.max_chunk == 0) throw std::invalid_argument("a chunk holds at least one episode");
#ifdef OLFSEARCH_WITH_MPI
  if (process_count() > 1) {
    return evaluate_over_job(scenario, policy, episodes, options, std::move(journal), distribution);
  }
#endif
  return evaluate_here(scenario, policy, episodes, options, std::move(journal), distribution);
}

void share_bytes([[maybe_unused]] void* data, [[maybe_unused]] std::size_t bytes) {
#ifdef OLFSEARCH_WITH_MPI
  if (process_count() > 1) broadcast(data, bytes);
#endif
}

std::string from_output_process(std::string text) {
  std::uint64_t size = from_output_process<std::uint64_t>(text.size());
  text.resize(size);
  share_bytes(text.data(), text.size());
  return text;
}

}  // namespace olfsearch::run
