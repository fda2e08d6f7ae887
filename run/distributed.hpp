// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Evaluation across the processes of an MPI job (DESIGN §4), with the same results as one
// process. Every command that runs episodes calls evaluate_across_ranks() where it would
// call evaluate(): launched by `mpirun -n K olfsearch ...` its episodes are spread over the
// K ranks (and over the threads of each rank); launched plainly, or built without MPI, it
// runs them here, as evaluate() does.
//
// Why the results cannot depend on K: episode i draws only from stream_for(seed, i)
// (eval/episode.hpp), so its record is the same on whichever rank runs it, and the
// records come back ordered by index, so every statistic computed from them is too.
//
// How the work is shared: rank 0 hands out chunks of pending indices on request and runs
// chunks itself between requests; a rank returns the records of each chunk with a request
// for another, and keeps one request open ahead, so that it never waits for its next
// chunk. Search times are heavy-tailed, so dealing chunks on demand keeps the ranks busy
// until the end where a fixed split would leave the fast ones idle. A chunk holds 1/(8 K)
// of the episodes still to deal (at least pending / (64 K), at most Distribution::max_chunk),
// so that the last chunks cost little, the ranks end together, and a killed run loses
// little beyond what its checkpoint holds.
//
// Where the records go: every record streams to rank 0, one chunk at a time, and stays
// there. Rank 0 alone calls the journal's sink (a checkpoint), shows progress, and returns
// the records; the other ranks return the run without records, so that a rank other than
// 0 never holds more than the chunk it is running, whatever the episode count. Commands
// that steer by results on every rank (the tuner's next point) have rank 0 compute the
// few numbers they need and share them (from_output_process below); those whose course
// only rank 0 can follow have the others serve the runs it announces (run/announced_runs.hpp). Waiting ranks poll and sleep rather
// than spin, so that on a machine with as many cores as ranks a waiting rank leaves its
// core to the ranks still working.
//
// All ranks must call it with the same scenario, policy, episode count and seed; they
// check that they did (a mismatch throws on every rank alike).

#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "eval/episode_record.hpp"
#include "eval/evaluator.hpp"
#include "eval/scenario.hpp"
#include "policies/policy.hpp"

namespace olfsearch::run {

inline constexpr std::uint64_t kMaxChunk = 10000;

// The MPI job this process belongs to, held by main() for the life of the program. It
// joins the job (MPI_Init_thread, with only the main thread calling MPI) when olfsearch
// was built with MPI and the process was launched by mpirun (OMPI_COMM_WORLD_SIZE, or
// PMI_SIZE / PMIX_RANK, in the environment); otherwise MPI is never touched and the
// process is a job of one, so plain runs pay nothing for it.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();  // MPI_Finalize
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool joined() const { return joined_; }
  int rank() const;
  int size() const;

  // Ends every process of the job with `status` (MPI_Abort, after a pause that lets the
  // launcher forward this process's last output), for an error seen by one rank while the
  // others may wait for it; does nothing in a job of one, whose caller then returns
  // `status` as usual.
  void abort(int status) const;

 private:
  bool joined_ = false;
};

// True when the environment says mpirun (or another PMI launcher) started this process.
bool launched_by_mpirun();
// This process's rank and the job's size; 0 and 1 when MPI was not joined.
int process_rank();
int process_count();
// Whether this process writes output (files, tables, checkpoints, the store): rank 0.
inline bool is_output_process() { return process_rank() == 0; }

// Rank 0's bytes [data, data + bytes) copied to every rank; nothing in a job of one.
void share_bytes(void* data, std::size_t bytes);

// Rank 0's value on every rank: for what steers a command in step on every rank and is
// computed from records only rank 0 holds (e.g. the tuner's objective at a point).
template <class T>
  requires std::is_trivially_copyable_v<T>
T from_output_process(T value) {
  share_bytes(&value, sizeof value);
  return value;
}
std::string from_output_process(std::string text);

// What a run already holds and where its new records go. Only rank 0's counts: the
// other ranks' journals are ignored.
struct RunJournal {
  // Records finished earlier (e.g. read from a checkpoint): they are not run again and
  // are part of the result. Indices must be distinct and below the episode count.
  std::vector<eval::EpisodeRecord> finished;
  // Called on rank 0 once per record finished now, never concurrently.
  eval::RecordSink sink;
};

// What one rank did in a run, for measurements and for the tests that bound its memory.
struct RankLoad {
  std::uint64_t chunks = 0;             // chunks this rank ran
  std::uint64_t episodes = 0;           // episodes this rank ran
  std::uint64_t most_records_held = 0;  // the most records it held at once (rank 0: all)
};

// How a run is spread over the ranks.
struct Distribution {
  std::uint64_t max_chunk = kMaxChunk;  // episodes per chunk at most (>= 1)
  RankLoad* load = nullptr;             // where this rank's load is written; null: nowhere
};

// Runs episodes 0 .. episodes - 1 of `policy` in `scenario` across the ranks of the job
// (see above). On rank 0 the Evaluation holds every record ordered by index; on the other
// ranks it holds none. On every rank: the same config, wall_seconds measured on rank 0,
// threads summed over the ranks. Throws std::invalid_argument as evaluate() does, for a
// journal record out of range or given twice, for max_chunk = 0, and for ranks called
// with different runs; rethrows what the sink throws.
eval::Evaluation evaluate_across_ranks(const eval::Scenario& scenario, const policies::Policy& policy,
                                       std::uint64_t episodes, const eval::EvaluatorOptions& options = {},
                                       RunJournal journal = {}, const Distribution& distribution = {});


}  // namespace olfsearch::run
