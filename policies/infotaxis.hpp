// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Infotaxis (Vergassola, Villermaux & Shraiman 2007) on any world with a posterior: among
// the legal moves (the lattice's stay included) the one that minimises the expected
// entropy of the posterior after the observation at its destination; finding the source
// there counts as entropy 0, and a lattice hit's direction is part of the outcome.
// With its default parameters it is that plain, published planner.
//
// Overshoot. The lattice searcher never moves downwind, so a move upwind abandons for good
// the mass in the rows it leaves: if the source was there, it is stranded. Plain
// infotaxis values the information an upwind step brings and ignores what it strands.
// Declared parameters let the planner weigh that:
//   strand_price     nats added per unit of posterior mass the move strands (the
//                    probability that it strands the source); 0 = ignore.
//   strand_cap       moves that would strand more than this mass are ruled out (unless
//                    every move would: then the one that strands least); 1 = no cap.
//   strand_budget    the posterior mass the episode's moves may strand, summed over its
//                    moves (each counts what it newly strands, weighed by the posterior of
//                    its own step); a move that would overspend is ruled out. The sum's
//                    expectation is the probability of stranding the source, so under the
//                    model (a source drawn from the prior) the budget bounds the stranding
//                    rate wherever the search starts; 1 = no budget. Moves that strand
//                    nothing new (crosswind, stay) are always within it. Only the move made
//                    spends it: a lookahead tree prices stranding, it does not budget it.
//   strand_odds      a move is ruled out when some row it newly strands still has a Bayes
//                    factor above this against the prior the episode started from (its
//                    odds now over its odds then; inference/stranding_odds.hpp). By
//                    Ville's inequality a source of any given row is then stranded with
//                    probability at most strand_odds under the model, at every distance and
//                    for any depth of prior, where strand_budget bounds only the average
//                    over the prior's rows; 1 = no such rule. With strand_budget < 1 too, a
//                    move passes if it meets either rule, and every move made spends the
//                    budget (which may then run over): the budget rules while it can pay,
//                    and then the odds rule alone. A source of a given row is stranded with
//                    probability at most strand_odds plus that of the budget leaving its row.
//   strand_odds_blocks  strand_odds judges each row in this many runs of columns of equal
//                    prior mass, each a hypothesis of its own, so that the bound holds for a
//                    source of each run (a source far off the row's axis, in its tail, is
//                    not covered by the whole row's bound); 1 = the whole row.
//   stall_gain       the stall guard of strand_budget and strand_odds: once every move out
//                    of the row is ruled out, a chosen move that teaches fewer nats than this gives way
//                    to a step along the row toward its nearest live cell (only visits
//                    resolve the row's own mass, which blocks the way upwind); 0 = no guard.
//   distance_weight  nats added per expected step from the destination to a reachable
//                    source; pulls the planner toward the mass (0 = pure infotaxis).
//   horizon          moves looked ahead, with an exhaustive tree over moves and outcomes
//                    (1 = greedy, as published; cost grows as (moves x outcomes)^horizon).
//   lookahead_upwind 1: a horizon > 1 planner's tree continues below its first move with the
//                    upwind moves only (diagonals included; the world must have a wind),
//                    so a move is valued by the best way out of the row after it (the
//                    tree's children, one posterior copy each, are as many as without
//                    it); 0 = every move.
//   tie_margin       nats: among the allowed moves whose value is within this of the best,
//                    the one whose destination is nearest the posterior mass (fewest
//                    expected steps to a reachable source) is chosen, so that a planner
//                    whose moves teach almost alike walks toward the mass instead of by
//                    World::moves() order; 0 = no such tie-break.
//   discount         how a horizon > 1 planner mixes the costs: the value of a move is
//                    (1 - discount) * its own cost + discount * the expected best value
//                    of the rest of the tree; 0 chooses exactly as horizon 1, 1 values
//                    only the entropy at the end of the horizon (N-step infotaxis).
//   entropy_tolerance  nats: when > 0, the expected entropies of the move made are
//                    computed to within this bound (inference/far_field.hpp): cells whose
//                    likelihood is within a hair of the far field, and rows of negligible
//                    mass, are summed as the far field. 0 = exact. The decision is the exact
//                    one whenever the best move's value beats the second's by more than
//                    twice the tolerance (tested).
// Ties: the first move in World::moves() order among those whose value is within 1e-12
// (relative) of the best.

#include <memory>
#include <string_view>
#include <vector>

#include "inference/move_evaluation.hpp"
#include "inference/stranding_odds.hpp"
#include "policies/policy.hpp"
#include "inference/posterior.hpp"
#include "plume/world.hpp"

namespace olfsearch::policies {

class InfotaxisPolicy final : public Policy {
 public:
  static constexpr std::string_view kName = "infotaxis";
  static constexpr std::string_view kSummary =
      "the move minimising the expected posterior entropy after its observation; "
      "optional prices on stranded mass and distance, and an N-step lookahead";

  InfotaxisPolicy();

  std::string name() const override { return std::string(kName); }
  BeliefNeed needs() const override { return BeliefNeed::posterior; }
  // A wind, when lookahead_upwind is set (in `parameters`, which may be another policy's
  // set of the same names); reset() refuses a world without one then.
  static WorldNeeds world_needs_of(const ParameterSet& parameters);
  WorldNeeds world_needs() const override { return world_needs_of(parameters_); }
  void reset(const EpisodeStart& start) override;
  // Throws std::logic_error without a posterior.
  Decision act(const Knowledge& k) override;
  std::unique_ptr<Policy> clone() const override { return std::make_unique<InfotaxisPolicy>(*this); }

  // The value of every legal move of the last decision, in World::moves() order (for
  // tests, trajectories and diagnostics).
  struct Scored {
    plume::Move move;
    plume::Site destination;
    double value = 0.0;
    double expected_entropy = 0.0;
    double stranded = 0.0;        // all the mass out of reach from the destination
    double newly_stranded = 0.0;  // the part of it still in reach before the move
    double stranding_factor = 0.0;  // the largest Bayes factor of a row it newly strands
    bool allowed = true;  // false when strand_cap, strand_budget or strand_odds rules it out
  };
  const std::vector<Scored>& last_scores() const { return scores_; }
  // The index in last_scores() of the move chosen.
  std::size_t last_choice() const { return chosen_; }
  // The strand budget this episode's moves have spent so far (with strand_odds beside it,
  // possibly more than the budget).
  double budget_spent() const { return spent_; }

 private:
  struct Settings {
    double strand_price = 0.0;
    double strand_cap = 1.0;
    double strand_budget = 1.0;
    double strand_odds = 1.0;
    int strand_odds_blocks = 1;
    double stall_gain = 1e-3;
    double distance_weight = 0.0;
    int horizon = 1;
    bool lookahead_upwind = false;
    double tie_margin = 0.0;
    double discount = 1.0;
    double entropy_tolerance = 0.0;
  };
  // The parameters as a Settings, read again only when they have changed since the last
  // decision (by ParameterSet::revision): a lookup by name for each of a dozen values was
  // about 15% of a decision on the standard isotropic grid (docs/performance.md).
  const Settings& settings();
  Settings settings_{};
  std::uint64_t settings_revision_ = ~std::uint64_t{0};

  // The one-step cost of every move from `from` under belief `b`, and the value of the
  // best one looking `depth` moves ahead.
  double best_value(const inference::BeliefView& b, plume::Site from, int depth, const Settings& s,
                    std::vector<Scored>* scores, std::size_t* chosen);

  // tie_margin's choice: among the allowed moves within the margin of `best`'s value, the
  // one nearest the posterior mass (the first in World::moves() order on a tie).
  std::size_t nearest_of_ties(const inference::BeliefView& b, const std::vector<Scored>& scores, std::size_t best,
                              const Settings& s) const;

  // The step along the row that ends a budget stall (see stall_gain), as an index into
  // scores; scores.size() when the planner is not stalled.
  std::size_t sweep_move(const inference::BeliefView& b, plume::Site from, const inference::BeliefTotals& t,
                         const std::vector<Scored>& scores, std::size_t chosen, const Settings& s) const;

  // Scratch posteriors for the lookahead tree, one per depth level, reused across steps.
  struct Scratch {
    Eigen::ArrayXd weights;
    Eigen::ArrayXd log_weights;
    std::vector<inference::Posterior::Segment> segments;
  };
  std::vector<Scratch> scratch_;
  // Each level's moves and their destinations, reused across decisions.
  struct LevelMoves {
    std::vector<plume::Move> moves;
    std::vector<plume::Site> destinations;
  };
  std::vector<LevelMoves> levels_;
  // The bounded look: the far field of the likelihood at the tolerance's theta (immutable,
  // so clones may share it) and this clone's choice of negligible rows.
  inference::FarFieldCut far_field_cut(const inference::BeliefView& b, const Settings& s);
  std::shared_ptr<const inference::FarField> far_field_;
  double far_field_tolerance_ = 0.0;
  inference::FarFieldBudget budget_;
  std::vector<unsigned char> skipped_rows_;
  std::vector<std::size_t> row_order_;
  // The folded sums (inference/folded_look.hpp), for a law even in x and y: the quadrant
  // of the likelihood last seen (immutable, shared by clones; null when it has none) and
  // this clone's copy of the belief.
  inference::FoldedSums folded_sums(const inference::BeliefView& b);
  std::shared_ptr<const inference::Likelihood> folded_for_;
  std::shared_ptr<const inference::FoldedLaw> folded_law_;
  inference::FoldedBelief folded_belief_;
  std::vector<inference::MoveLook> looks_;
  std::vector<Scored> scores_;
  std::size_t chosen_ = 0;
  double spent_ = 0.0;
  // Row masses of the posterior at the episode's first decision, for strand_odds.
  inference::RowMasses prior_rows_;
  const plume::World* world_ = nullptr;
};

}  // namespace olfsearch::policies
