// SPDX-License-Identifier: BSD-3-Clause
// `olfsearch reproduce`: every experiment of the paper (reproduce/reproduction.hpp), its data as
// soon as each is done, the figures drawn by docs/plots/olfsearch_plots.py, and report.md.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "cli/command.hpp"
#include "cli/recording.hpp"
#include "cli/options.hpp"
#include "cli/provenance.hpp"
#include "cli/threads.hpp"
#include "cli/validators.hpp"
#include "run/distributed.hpp"
#include "reproduce/reproduction.hpp"

extern char** environ;

namespace olfsearch::cli {

namespace {

struct ReproduceOptions {
  std::string out = "out";
  bool quick = false;
  std::vector<std::string> only;  // experiment names; empty: every one
  unsigned threads = 0;
  std::uint64_t seed = kDefaultSeed;
  std::string checkpoint;  // empty: none
  std::string db;          // empty: none
};

// Runs `argv` (searched on PATH), its output shown or dropped; returns its exit status, or
// -1 when it could not be started or was ended by a signal.
int run_process(const std::vector<std::string>& argv, bool quiet) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The directory of the running executable (/proc/self/exe), empty when unknown.
std::filesystem::path executable_directory() {
  std::error_code error;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : exe.parent_path();
}

// The plotting script: $OLFSEARCH_PLOTS, else the copy installed beside the executable
// (PREFIX/share/olfsearch/plots), else the source tree this executable was built from.
std::optional<std::filesystem::path> plotting_script() {
  std::vector<std::filesystem::path> candidates;
  if (const char* explicit_path = std::getenv("OLFSEARCH_PLOTS")) candidates.emplace_back(explicit_path);
  const auto bin = executable_directory();
  if (!bin.empty()) candidates.push_back(bin.parent_path() / "share" / "olfsearch" / "plots" / "olfsearch_plots.py");
#ifdef OLFSEARCH_SOURCE_DIR
  candidates.push_back(std::filesystem::path(OLFSEARCH_SOURCE_DIR) / "docs" / "plots" / "olfsearch_plots.py");
#endif
  for (const auto& c : candidates) {
    if (std::filesystem::is_regular_file(c)) return c;
  }
  return std::nullopt;
}

// A Python that has matplotlib and numpy: the system's first (another python3 found first
// on PATH may lack them), then whichever python3 PATH finds.
std::optional<std::string> plotting_python() {
  for (const std::string candidate : {"/usr/bin/python3", "python3"}) {
    if (run_process({candidate, "-c", "import matplotlib, numpy"}, true) == 0) return candidate;
  }
  return std::nullopt;
}

// Draws the figures into OUT/figures; returns one line saying what happened.
std::string draw_figures(const std::filesystem::path& out) {
  const auto script = plotting_script();
  if (!script) return "figures: skipped (docs/plots/olfsearch_plots.py not found; set OLFSEARCH_PLOTS)";
  const auto python = plotting_python();
  if (!python) return "figures: skipped (no python3 with matplotlib and numpy; install python3-matplotlib)";
  std::cout << "drawing the figures with " << *python << " " << script->string() << std::endl;
  const int status = run_process({*python, script->string(), out.string()}, false);
  if (status == 0) return "figures: drawn into " + (out / "figures").string() + " (PNG and SVG)";
  return "figures: the plotting script exited with status " + std::to_string(status) +
         " (see its messages above); the data and this report are complete";
}

void prepare_output(const std::filesystem::path& out) {
  if (!run::is_output_process()) return;
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error || !std::filesystem::is_directory(out)) {
    throw UsageError("--out: cannot create the directory '" + out.string() + "'" +
                     (error ? ": " + error.message() : std::string()));
  }
  const auto probe = out / ".olfsearch-write-test";
  {
    std::ofstream test(probe);
    if (!test) throw UsageError("--out: cannot write into '" + out.string() + "': " + std::strerror(errno));
  }
  std::filesystem::remove(probe, error);
}

void run_reproduce(const ReproduceOptions& o, const CommandContext& command) {
  reproduce::ReproductionPlan plan = o.quick ? reproduce::ReproductionPlan::quick() : reproduce::ReproductionPlan::full();
  plan.only = o.only;
  reproduce::ExperimentContext context;
  context.out = o.out;
  context.provenance = provenance(command, "reproduce");
  context.seed = o.seed;
  context.threads = resolve_threads(o.threads);
  if (isatty(STDERR_FILENO) != 0) context.progress = &std::cerr;
  context.log = &std::cout;
  prepare_output(context.out);
  // The plan and the seed fix every run of the reproduction, in order.
  nlohmann::json job = {{"plan", plan.name}, {"seed", context.seed}};
  if (!plan.only.empty()) job["only"] = plan.only;  // so a selection resumes only its own checkpoint
  const auto runner = open_runner("reproduce", job, o.checkpoint, o.db);
  context.runner = runner.get();

  std::cout << "olfsearch reproduce (" << plan.name << " plan): expected about "
            << reproduce::format_number(plan.expected_minutes, 2) << " minutes on 2 cores"
            << (plan.only.empty() ? "" : " for every experiment (this run: " + CLI::detail::join(plan.only, ",") + ")")
            << (o.quick ? "" : " (use --quick for a small run)") << "; data goes to " << context.out.string()
            << " as each experiment finishes" << std::endl;
  const auto started = std::chrono::steady_clock::now();
  const std::vector<reproduce::ExperimentResult> results = reproduce::reproduce(plan, context);
  const double minutes = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() / 60.0;

  if (!run::is_output_process()) return;
  record_runs(*runner);
  const std::string figures = draw_figures(context.out);
  std::cout << figures << std::endl;
  int failed = 0;
  for (const reproduce::ExperimentResult& r : results) failed += r.files.empty() ? 1 : 0;
  reproduce::write_reproduction_report(
      results, context,
      {"Plan: " + plan.name + ", run seed " + std::to_string(context.seed) + ", " +
           std::to_string(run::process_count()) + " process(es); experiments took " +
           reproduce::format_number(minutes, 3) + " minutes.",
       figures + "."});
  std::cout << "report: " << (context.out / "report.md").string() << " (" << results.size() << " experiments"
            << (failed > 0 ? ", " + std::to_string(failed) + " failed: see the report" : std::string()) << ")\n";
}

}  // namespace

void add_reproduce_command(CLI::App& app, const CommandContext& context) {
  auto options = std::make_shared<ReproduceOptions>();
  CLI::App* command = app.add_subcommand(
      "reproduce", "Run every experiment of the paper: data (CSV, JSON), figures (PNG, SVG) and report.md");
  command->add_option("--out", options->out, "Output directory (created if absent)")->capture_default_str();
  command->add_flag("--quick", options->quick, "The small plan (minutes, what `make run` runs) instead of the full one");
  command->add_option("--only", options->only, "Run only these experiments (comma-separated names), at the plan's sizes")
      ->delimiter(',')
      ->check(CLI::IsMember(reproduce::ReproductionPlan::experiment_names()));
  add_threads_option(*command, options->threads);
  command->add_option("--seed", options->seed, "Run seed of every experiment")
      ->capture_default_str()
      ->transform(unsigned_in(0, std::numeric_limits<std::uint64_t>::max()));
  command->add_option("--checkpoint", options->checkpoint,
                      "Append finished episodes to FILE and, when it exists, resume the reproduction it holds");
  command->add_option("--db", options->db, "Record every evaluation of the reproduction in the SQLite results store FILE");
  command->callback([options, &context] { run_reproduce(*options, context); });
}

}  // namespace olfsearch::cli
