// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A world as a POMDP in the source's offset from the searcher (Heinonen et al. 2023,
// Loisy & Heinonen 2023). The worlds are translation invariant: what the searcher senses
// depends on e = source - searcher only (inference::Likelihood), and a move m turns e into
// e - m. So the states are the offsets of a box, not pairs of positions:
//
//   states    the offsets e of `box` (x fastest, then y, then z); e = 0 is never a state
//             of a belief: reaching it is the terminal outcome `found` (cost 0 from then on)
//   actions   the world's moves, in its order; each costs 1
//   stranded  the lattice searcher never moves downwind, so a move that leaves the source
//             downwind of it (world.can_reach false) ends the search with the terminal
//             outcome `stranded`, of cost `stranded_cost` (+infinity forbids it)
//   outcomes  after a move that neither finds nor strands, the searcher observes outcome
//             k of the likelihood with probability P(k | e')
//
// Offsets that a move would take out of the box are clamped to its faces along each axis:
// the box holds every offset a belief from the first contact can reach while the searcher
// stays in the region where the source can be (the isotropic grid; the lattice prior's
// cone), and the mass that would leave it is mass the searcher walks away from.

#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "eval/scenario.hpp"
#include "inference/likelihood.hpp"
#include "inference/posterior.hpp"
#include "plume/observation.hpp"
#include "plume/site.hpp"

namespace olfsearch::solve {

// A belief: the states with positive probability and their probabilities (summing to 1),
// states increasing.
struct Belief {
  std::vector<std::int32_t> state;
  std::vector<double> p;

  std::size_t size() const { return state.size(); }
  friend bool operator==(const Belief&, const Belief&) = default;
};

struct PomdpOptions {
  // The lattice's cost of stranding the source; +infinity forbids it. Unused elsewhere.
  double stranded_cost = std::numeric_limits<double>::infinity();
  // The lattice: sites added to the box's crosswind half-width D + 1 on either side. A box
  // no policy's moves drive an offset out of is the unclamped lattice for that policy
  // (solve/sweep_relaxation.hpp compares in that model). Unused elsewhere.
  int crosswind_margin = 0;

  // Throws std::invalid_argument for a NaN or negative cost or a negative margin.
  void validate() const;
};

class OffsetPomdp {
 public:
  static constexpr std::int32_t kFound = -1;
  static constexpr std::int32_t kStranded = -2;

  struct StartBelief {
    double weight = 0.0;  // the probability of this first contact
    Belief belief;
    std::string label;  // the contact, for people
    plume::Observation contact;  // the first contact itself
  };

  // The parts of the model; validates their sizes.
  OffsetPomdp(inference::OffsetBox box, std::vector<plume::Offset> moves, std::vector<std::int32_t> next,
              std::vector<Eigen::ArrayXd> outcome_probability, double stranded_cost, std::vector<StartBelief> starts,
              std::string fingerprint);

  const inference::OffsetBox& box() const { return box_; }
  int state_count() const { return static_cast<int>(box_.volume()); }
  int action_count() const { return static_cast<int>(moves_.size()); }
  int outcome_count() const { return static_cast<int>(outcome_probability_.size()); }
  const std::vector<plume::Offset>& moves() const { return moves_; }
  // Where action a takes state s: a state index, kFound or kStranded.
  std::int32_t next(int a, std::int32_t s) const {
    return next_[static_cast<std::size_t>(a) * static_cast<std::size_t>(state_count()) + static_cast<std::size_t>(s)];
  }
  // P(outcome k | the source at state s's offset), for every state.
  const Eigen::ArrayXd& outcome_probability(int k) const { return outcome_probability_[static_cast<std::size_t>(k)]; }
  double stranded_cost() const { return stranded_cost_; }
  // The beliefs after the first contact, with the contact's probability.
  const std::vector<StartBelief>& starts() const { return starts_; }
  // The scenario's settings (JSON text): a solution is valid for this scenario only.
  const std::string& fingerprint() const { return fingerprint_; }

  std::int32_t state_of(plume::Offset e) const;  // clamped to the box
  plume::Offset offset_of(std::int32_t s) const;

  // The belief over offsets that `posterior` gives a searcher at `searcher`.
  Belief belief_from(const inference::Posterior& posterior, plume::Site searcher) const;

 private:
  inference::OffsetBox box_;
  std::vector<plume::Offset> moves_;
  std::vector<std::int32_t> next_;
  std::vector<Eigen::ArrayXd> outcome_probability_;
  double stranded_cost_;
  std::vector<StartBelief> starts_;
  std::string fingerprint_;
};

// The POMDP of a scenario: the isotropic benchmark (box [-(N - 1), N - 1] per used axis,
// start beliefs one per first hit count h0 weighted by the world's law of h0) or the
// lattice (box: x in [-(D + 1 + m), D + 1 + m], y in [-(D + 1), 0] for the prior depth D
// and the crosswind margin m; start
// beliefs one per direction of the first contact, weighted by the likelihood's law of
// that direction at the start's true offset). Throws std::invalid_argument for a scenario
// without a posterior or of another world, or invalid options.
OffsetPomdp make_offset_pomdp(const eval::Scenario& scenario, const PomdpOptions& options);

}  // namespace olfsearch::solve
