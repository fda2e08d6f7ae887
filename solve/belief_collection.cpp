// SPDX-License-Identifier: BSD-3-Clause
#include "solve/belief_collection.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "plume/random.hpp"
#include "solve/belief_step.hpp"

namespace olfsearch::solve {

namespace {

// Keeps the searches' streams apart from Perseus's, which use the same seed.
constexpr std::uint64_t kCollectionStream = 0x636f6c6c656374ULL;

enum class Heuristic { random, infotaxis, qmdp, guide };

double entropy(const Mass& m) {
  double h = 0.0;
  for (double w : m.w) {
    const double p = w / m.total;
    h -= p * std::log(p);
  }
  return h;
}

int infotaxis_move(const Belief& b, BeliefStepper& stepper) {
  const OffsetPomdp& pomdp = stepper.pomdp();
  Mass observed;
  int best = 0;
  double best_h = std::numeric_limits<double>::infinity();
  for (int a = 0; a < pomdp.action_count(); ++a) {
    const BeliefStepper::Moved& moved = stepper.move(b, a);
    // Stranding ends the search without the source: as bad as keeping all uncertainty.
    double h = moved.stranded > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
    for (int k = 0; k < pomdp.outcome_count() && std::isfinite(h); ++k) {
      stepper.observe(k, observed);
      if (!observed.empty()) h += observed.total * entropy(observed);
    }
    if (h < best_h) {
      best_h = h;
      best = a;
    }
  }
  return best;
}

int qmdp_move(const Belief& b, const Eigen::MatrixXd& q) {
  int best = 0;
  double best_v = std::numeric_limits<double>::infinity();
  for (int a = 0; a < q.cols(); ++a) {
    double v = 0.0;
    for (std::size_t i = 0; i < b.size(); ++i) v += b.p[i] * q(b.state[i], a);
    if (v < best_v) {
      best_v = v;
      best = a;
    }
  }
  return best;
}

std::size_t draw(const std::vector<double>& p, plume::Rng& rng) {
  double u = rng.uniform();
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    if (u < p[i]) return i;
    u -= p[i];
  }
  return p.size() - 1;
}

}  // namespace

void CollectionOptions::validate() const {
  if (beliefs < 1) throw std::invalid_argument("the belief set needs at least one belief");
  if (max_steps < 1) throw std::invalid_argument("a collecting search needs at least one step");
}

std::vector<Belief> collect_beliefs(const OffsetPomdp& pomdp, const Eigen::MatrixXd& qmdp, const CollectionOptions& options,
                                    const PolicyGraph* guide) {
  options.validate();
  if (guide != nullptr && guide->start_nodes.size() != pomdp.starts().size()) {
    throw std::invalid_argument("the collection's guide has no node for every start belief");
  }
  const std::uint64_t heuristics = guide != nullptr ? 4 : 3;
  std::vector<Belief> out;
  std::vector<double> start_weights;
  for (const auto& s : pomdp.starts()) {
    out.push_back(s.belief);
    start_weights.push_back(s.weight);
  }
  BeliefStepper stepper(pomdp);
  Mass observed;
  std::vector<double> outcome_p(static_cast<std::size_t>(pomdp.outcome_count()));
  const std::size_t search_limit = 100 * options.beliefs + 100;
  for (std::uint64_t i = 0; out.size() < options.beliefs; ++i) {
    if (i > search_limit) break;  // every search ends at once: nothing more to collect
    plume::Rng rng = plume::stream_for(options.seed ^ kCollectionStream, i);
    const auto heuristic = static_cast<Heuristic>(i % heuristics);
    const std::size_t start = draw(start_weights, rng);
    Belief b = pomdp.starts()[start].belief;
    std::int32_t node = guide != nullptr ? guide->start_nodes[start] : 0;
    std::int32_t s = b.state[draw(b.p, rng)];
    for (std::size_t t = 0; t < options.max_steps && out.size() < options.beliefs; ++t) {
      int a = 0;
      switch (heuristic) {
        case Heuristic::random:
          a = static_cast<int>(rng.below(static_cast<std::uint64_t>(pomdp.action_count())));
          break;
        case Heuristic::infotaxis:
          a = infotaxis_move(b, stepper);
          break;
        case Heuristic::qmdp:
          a = rng.uniform() < 0.2 ? static_cast<int>(rng.below(static_cast<std::uint64_t>(pomdp.action_count())))
                                  : qmdp_move(b, qmdp);
          break;
        case Heuristic::guide:
          a = static_cast<int>(guide->actions[static_cast<std::size_t>(node)]);
          break;
      }
      const std::int32_t n = pomdp.next(a, s);
      if (n < 0) break;  // found or stranded
      for (int k = 0; k < pomdp.outcome_count(); ++k) outcome_p[static_cast<std::size_t>(k)] = pomdp.outcome_probability(k)[n];
      const int k = static_cast<int>(draw(outcome_p, rng));
      if (guide != nullptr) node = guide->successors[static_cast<std::size_t>(node)][static_cast<std::size_t>(k)];
      stepper.move(b, a);
      stepper.observe(k, observed);
      if (observed.empty()) break;  // cannot happen for an outcome drawn at the true state
      b = normalised(observed);
      s = n;
      out.push_back(b);
    }
  }
  return out;
}

}  // namespace olfsearch::solve
