// SPDX-License-Identifier: BSD-3-Clause
#include "cli/threads.hpp"

#include <sched.h>

#include <algorithm>
#include <initializer_list>
#include <limits>
#include <optional>
#include <thread>

#include "cli/options.hpp"
#include "cli/validators.hpp"
#include "plume/numbers.hpp"

namespace olfsearch::cli {

namespace {

// The first of `names` set in the environment to a whole number, if any.
bool environment_number(std::initializer_list<const char*> names, unsigned& value) {
  for (const char* name : names) {
    const char* text = std::getenv(name);
    if (text == nullptr) continue;
    const std::optional<unsigned long long> number = plume::read_unsigned(text);
    if (number && *number <= std::numeric_limits<unsigned>::max()) {
      value = static_cast<unsigned>(*number);
      return true;
    }
  }
  return false;
}

}  // namespace

unsigned affinity_cpus() {
  cpu_set_t mask;
  CPU_ZERO(&mask);
  if (sched_getaffinity(0, sizeof mask, &mask) == 0) {
    const int count = CPU_COUNT(&mask);
    if (count > 0) return static_cast<unsigned>(count);
  }
  return std::max(std::thread::hardware_concurrency(), 1U);
}

LocalRanks local_ranks() {
  LocalRanks ranks;
  unsigned size = 0;
  unsigned rank = 0;
  if (environment_number({"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS"}, size) && size > 0 &&
      environment_number({"OMPI_COMM_WORLD_LOCAL_RANK", "MPI_LOCALRANKID"}, rank) && rank < size) {
    ranks.size = size;
    ranks.rank = rank;
  }
  return ranks;
}

unsigned share_of(unsigned cpus, LocalRanks ranks) {
  const unsigned size = std::max(ranks.size, 1U);
  const unsigned share = cpus / size + (ranks.rank < cpus % size ? 1U : 0U);
  return std::max(share, 1U);
}

unsigned resolve_threads(unsigned requested) {
  return requested != 0 ? requested : share_of(affinity_cpus(), local_ranks());
}

void add_threads_option(CLI::App& command, unsigned& threads) {
  command
      .add_option("--threads", threads,
                  "Worker threads (0: the CPUs this process may use, shared among the MPI ranks on this host)")
      ->capture_default_str()
      ->transform(unsigned_in(0, kMaxThreads));
}

}  // namespace olfsearch::cli
