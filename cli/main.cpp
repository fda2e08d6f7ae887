// olfsearch: the command line (DESIGN §5). Errors are caught here, once.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "run/batch_runner.hpp"
#include "run/distributed.hpp"

namespace {

// One write for the whole line: under mpirun, the launcher's own messages share the
// terminal, and a line written piece by piece can be split by them.
void write_error_line(const std::string& text) {
  const std::string line = text + "\n";
  std::fwrite(line.data(), 1, line.size(), stderr);
  std::fflush(stderr);
}

}  // namespace

int main(int argc, char** argv) {
  // Joins the MPI job only when launched by mpirun. Its other ranks compute the same
  // results as rank 0 and keep quiet: only rank 0 prints and writes files.
  const olfsearch::run::MpiSession mpi(argc, argv);
  if (mpi.rank() != 0) std::cout.setstate(std::ios::badbit);
  CLI::App app{"olfsearch: Bayesian olfactory search at high Reynolds number"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Show help for every subcommand");

  olfsearch::cli::add_plume_command(app);
  olfsearch::cli::add_policies_command(app);
  olfsearch::cli::add_evaluate_command(app);
  olfsearch::cli::add_compare_command(app);
  olfsearch::cli::add_trajectory_command(app);
  olfsearch::cli::add_tune_command(app);
  olfsearch::cli::add_report_command(app);
  olfsearch::cli::add_scaling_command(app);
  olfsearch::cli::add_reproduce_command(app);
  olfsearch::cli::add_exact_command(app);
  olfsearch::cli::add_solve_command(app);
  olfsearch::cli::add_likelihood_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Every rank parses the same arguments and fails alike: one of them says so.
    if (mpi.rank() == 0) write_error_line(std::string("olfsearch: ") + e.what() + " (see olfsearch --help)");
    return 2;
  } catch (const olfsearch::run::BatchError& e) {
    const char* option = e.source == olfsearch::run::BatchError::Source::checkpoint ? "--checkpoint" : "--db";
    const std::string who = mpi.size() > 1 ? "olfsearch (rank " + std::to_string(mpi.rank()) + ")" : "olfsearch";
    write_error_line(who + ": error: " + option + ": " + e.what());
    mpi.abort(2);
    return 2;
  } catch (const std::exception& e) {
    const std::string who = mpi.size() > 1 ? "olfsearch (rank " + std::to_string(mpi.rank()) + ")" : "olfsearch";
    write_error_line(who + ": error: " + e.what());
    // The other ranks may be waiting for this one: end the whole job.
    mpi.abort(2);
    return 2;
  }
  // A full disk or a closed pipe behind stdout is a failed run, not a quiet success.
  if (mpi.rank() == 0 && !olfsearch::cli::flush_standard_output()) {
    write_error_line(std::string("olfsearch: error: writing the standard output failed: ") + std::strerror(errno));
    return 2;
  }
  return 0;
}
