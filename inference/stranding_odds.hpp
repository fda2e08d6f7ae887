// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// How much the evidence has turned against "the source lies in this row", for the rows a
// move would strand: the bound behind a strand rule that holds at every distance.
//
// Fix a row rho of the belief and compare two hypotheses, "the source lies in rho" and
// "it lies elsewhere", each with the prior the episode started from restricted to it.
// Their likelihood ratio after the observations so far is the Bayes factor
//
//     BF_rho(t) = [m_t / (1 - m_t)] / [m_0 / (1 - m_0)],
//
// m_t the row's posterior mass now and m_0 its prior mass. Under "the source lies in rho"
// the inverse 1 / BF_rho(t) is a non-negative supermartingale of mean at most 1, so by
// Ville's inequality P(BF_rho ever falls to beta or below) <= beta, whatever the searcher
// does (its moves depend only on what it has seen). A planner that leaves a row only when
// that row's factor is at most beta therefore strands a source of row rho with probability
// at most beta, for every rho: at every distance, under the model, whatever the depth or
// shape of the prior. A budget on the stranded mass summed over the episode (the
// strand_budget of policies/infotaxis.hpp) bounds the same probability only on average
// over the prior's rows, which a deep prior spreads thin.

#include <vector>

#include "plume/site.hpp"

namespace olfsearch::plume {
class World;
}

namespace olfsearch::inference {

struct BeliefView;

// A belief's mass per row, kept by the row's coordinates so that it can be read after the
// posterior's box has shrunk; optionally split, row by row, into `blocks` runs of columns
// of equal mass (fixed once, from this belief), each a hypothesis of its own: the bound
// above then holds for a source of each block, not only for one drawn from its whole row.
class RowMasses {
 public:
  RowMasses() = default;
  // Throws std::invalid_argument when the belief's total mass is not positive or blocks < 1.
  static RowMasses of(const BeliefView& b, int blocks = 1);

  // The mass of row (y, z); 0 outside the rows the belief had.
  double at(int y, int z) const;
  bool empty() const { return mass_.empty(); }
  int blocks() const { return blocks_; }

  // Row (y, z)'s blocks: block j holds the columns [first_x[j], first_x[j + 1]) (the last
  // one up to the row's end), with prior mass mass[j]. Empty outside the rows the belief had.
  struct Blocks {
    std::vector<int> first_x;
    std::vector<double> mass;
  };
  const Blocks& blocks_of(int y, int z) const;

 private:
  int y_lo_ = 0;
  int z_lo_ = 0;
  int rows_ = 0;
  int slices_ = 0;
  int blocks_ = 1;
  std::vector<double> mass_;
  std::vector<Blocks> row_blocks_;  // empty when blocks_ == 1
};

// The Bayes factor above, from a row's prior and posterior masses: 0 when the posterior
// mass is 0, infinity when the prior gave the row no mass and the posterior does.
double row_bayes_factor(double prior_mass, double posterior_mass);

// The largest Bayes factor, against `prior`, among the rows (or, when `prior` has blocks,
// the blocks of the rows) with live cells that a searcher reaches from `from` but not from
// `destination` (World::can_reach asked at each row's first live cell, as
// inference::stranded_mass does); 0 when the move strands none.
double worst_stranding_factor(const BeliefView& b, const RowMasses& prior, const plume::World& world,
                              plume::Site from, plume::Site destination);

}  // namespace olfsearch::inference
