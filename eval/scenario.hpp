// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What an evaluation runs on (DESIGN §4): a world, the belief a posterior policy starts
// from, and the step limit, together with the plain values they were built from. The
// episode loop knows worlds only through plume::World and beliefs only through
// inference::Posterior, so each world brings its own scenario builder: the lattice's is
// below; the isotropic world's fills the same struct.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "inference/likelihood.hpp"
#include "inference/posterior.hpp"
#include "plume/plume_params.hpp"
#include "plume/site.hpp"
#include "plume/world.hpp"

namespace olfsearch::eval {

// The default step limit of every run: far above the typical search times from the
// paper's starts (hundreds to thousands of steps), so censoring marks real failures.
inline constexpr long kDefaultMaxSteps = 100000;

// Builds the posterior a policy that needs one starts from, after the first contact.
// Immutable and shared by the threads of a run.
class BeliefFactory {
 public:
  virtual ~BeliefFactory() = default;
  // The prior after `start`'s contact; it already includes that contact.
  virtual inference::Posterior prior(const plume::Start& start) const = 0;
  // One line for people, e.g. "gauss likelihood, prior 100 rows upwind of the contact".
  virtual std::string describe() const = 0;
  // True when the world draws its source from this very prior and its observations from
  // this likelihood, so that the posterior is the exact Bayesian posterior of the
  // episode's source (the isotropic benchmark); the variance-reduced estimator of
  // stats/survival_estimator.hpp is an estimate only then. The lattice's prior is a
  // modelling choice (its source is fixed at the origin): false.
  virtual bool exact() const { return false; }
};

struct Scenario {
  std::shared_ptr<const plume::World> world;
  // Null when the world offers no posterior: policies that need one cannot run on it.
  std::shared_ptr<const BeliefFactory> belief;
  long max_steps = kDefaultMaxSteps;
  // The plain values the scenario was built from, serialisable for reports, checkpoint
  // headers and a results store. Keys every builder writes: "world" (the world's name)
  // and, where the searcher's start is fixed, "start" ([x, y] or [x, y, z]); others are
  // the builder's own (the lattice adds "wind", "likelihood", "prior_depth", and, when
  // they are not the paper's, "prior" with "prior_exponent", and "source").
  nlohmann::json config = nlohmann::json::object();

  // Throws std::invalid_argument for a missing world or max_steps < 1.
  void validate() const;
  // config with "max_steps" added: everything needed to rebuild the scenario.
  nlohmann::json to_json() const;
  // One line for people.
  std::string describe() const;
};

// Where a lattice episode's source is: the paper's, fixed at the origin y0 rows upwind of
// the start; or drawn, after the first contact, from the belief's own prior given that
// contact (eval/prior_source_world.hpp), the Bayes-consistent protocol.
enum class SourceProtocol { fixed, prior };
std::string_view to_string(SourceProtocol source);
// "fixed" or "prior"; throws std::invalid_argument listing them.
SourceProtocol parse_source_protocol(std::string_view name);

// The paper's scenario as values (DESIGN §1-2).
struct LatticeScenarioConfig {
  plume::PlumeParams wind;
  plume::Site start{0, 50};
  std::string likelihood = "gauss";  // a name of inference::lattice_likelihood_names()
  // Rows of the prior's cone upwind of the first contact's origin P; 0: twice the start's
  // distance downwind of the source, 2 y0, which the searcher is assumed to know.
  // A depth fixed for a whole study (the same for every start) tells the searcher nothing
  // of the distance.
  int prior_depth = 0;
  // How the prior weighs its rows before the contact (inference::RowPrior): uniform, or
  // scale-free with its exponent.
  inference::RowPrior prior_rows{};
  SourceProtocol source = SourceProtocol::fixed;
  long max_steps = kDefaultMaxSteps;

  int resolved_prior_depth() const { return prior_depth > 0 ? prior_depth : 2 * start.y; }
  // Throws std::invalid_argument naming what is wrong: invalid wind, a start at or upwind
  // of the source (y0 < 1), an unknown likelihood, prior_depth < 0, a scale-free exponent
  // outside (0, 10], max_steps < 1.
  void validate() const;
};

nlohmann::json to_json(const LatticeScenarioConfig& config);
// The inverse of to_json; throws std::invalid_argument for a config of another world or
// missing or mistyped keys.
LatticeScenarioConfig lattice_scenario_config(const nlohmann::json& config);

// The lattice world, and a belief whose likelihood tables are built on first use (a
// policy that needs no posterior never pays for them). Throws std::invalid_argument as
// LatticeScenarioConfig::validate() and plume::LatticeWorld do (e.g. no patch can reach
// the start).
Scenario make_lattice_scenario(const LatticeScenarioConfig& config);

}  // namespace olfsearch::eval
