#pragma once
// A checkpoint: the finished episodes of a command's runs, appended to a file as they
// finish, so that a command killed at any moment and started again with the same
// arguments completes without losing, repeating or corrupting an episode.
//
// One file serves every run of a command (one per policy of `compare`). It is text:
//
//   line 1   {"format":"olfsearch checkpoint","format_version":1,
//             "olfsearch_version":"0.1.0","runs":[RunConfig, ...]}
//   then     RUN <tab> INDEX <tab> SEED <tab> STEPS <tab> STATUS <tab> HITS <tab> ERROR <tab> HASH
//
// one line per finished episode, in the order episodes finished; RUN is the position of
// its run in the header's list, ERROR a JSON string ("" unless STATUS is error), HASH the
// FNV-1a hash (16 hex digits) of everything before its tab.
//
// Durability. Each record is handed to the kernel with one write(2) before the next
// record is reported, so killing the process (even with SIGKILL) loses no finished
// episode. The file is fsync'd (fdatasync) at the first append at least sync_interval
// (1 s by default) after the previous sync, and when the checkpoint is closed: a power
// failure loses at most about a second of episodes, which a rerun simply runs again.
//
// Reading. A last line cut short or garbled (no newline, a bad hash, bad fields) is what
// a crash in the middle of a write leaves: it is discarded and the file cut back to the
// last good line before appending. A bad line anywhere else, a record that does not
// belong to its run (index beyond the run, a seed not that of its index, an index stored
// twice), or a header that is not a checkpoint's, is corruption, never silently skipped:
// CheckpointError. So is a header whose runs differ from the command's: a checkpoint
// resumes only the configuration that made it (the thread and rank counts are not part
// of it; results do not depend on them).
//
// The file is locked (flock) while open, so that two runs cannot append to it at once.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "eval/distributed.hpp"
#include "eval/episode_record.hpp"
#include "eval/run_config.hpp"

namespace olfsearch::eval {

inline constexpr int kCheckpointFormatVersion = 1;

// A checkpoint that cannot be used: unreadable or unwritable, corrupt, of another
// configuration, or in use. The message names the file and says what to do.
struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CheckpointOptions {
  std::chrono::milliseconds sync_interval{1000};
};

class Checkpoint {
 public:
  // Opens `path` for `runs` (the command's runs, in the order it runs them), creating it
  // when it does not exist or is empty, and reads what it holds. Throws CheckpointError.
  Checkpoint(std::filesystem::path path, std::vector<RunConfig> runs, CheckpointOptions options = {});
  ~Checkpoint();  // syncs and unlocks
  Checkpoint(const Checkpoint&) = delete;
  Checkpoint& operator=(const Checkpoint&) = delete;

  const std::filesystem::path& path() const { return path_; }
  const std::vector<RunConfig>& runs() const { return runs_; }
  // The records of run `run` found when the file was opened, ordered by index.
  const std::vector<EpisodeRecord>& records(std::size_t run) const;
  // Records found over all runs when the file was opened.
  std::uint64_t stored() const;
  // Whether a torn last line was found and discarded.
  bool discarded_torn_line() const { return discarded_torn_line_; }

  // Appends a finished record of run `run` (see Durability above). Not thread-safe: the
  // evaluator never calls a sink concurrently. Throws CheckpointError when the write fails.
  void append(std::size_t run, const EpisodeRecord& record);
  // fdatasync now.
  void sync();

  // What evaluate_across_ranks needs to resume run `run`: its stored records, and a sink
  // that appends here.
  RunJournal journal(std::size_t run);

 private:
  void load(const std::string& contents);
  void write_all(const std::string& bytes);
  void sync_directory() const;

  std::filesystem::path path_;
  std::vector<RunConfig> runs_;
  CheckpointOptions options_;
  int fd_ = -1;
  std::vector<std::vector<EpisodeRecord>> records_;
  bool discarded_torn_line_ = false;
  std::chrono::steady_clock::time_point last_sync_;
  bool unsynced_ = false;
};

}  // namespace olfsearch::eval
