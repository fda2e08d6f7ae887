// SPDX-License-Identifier: BSD-3-Clause
#include "solve/offset_pomdp.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plume/isotropic_world.hpp"
#include "inference/posterior.hpp"
#include "plume/world.hpp"

namespace olfsearch::solve {

void PomdpOptions::validate() const {
  if (std::isnan(stranded_cost) || stranded_cost < 0.0) {
    throw std::invalid_argument("the stranding cost must be >= 0 (or inf to forbid stranding)");
  }
  if (crosswind_margin < 0) throw std::invalid_argument("the box's crosswind margin must be >= 0");
}

OffsetPomdp::OffsetPomdp(inference::OffsetBox box, std::vector<plume::Offset> moves, std::vector<std::int32_t> next,
                         std::vector<Eigen::ArrayXd> outcome_probability, double stranded_cost,
                         std::vector<StartBelief> starts, std::string fingerprint)
    : box_(box),
      moves_(std::move(moves)),
      next_(std::move(next)),
      outcome_probability_(std::move(outcome_probability)),
      stranded_cost_(stranded_cost),
      starts_(std::move(starts)),
      fingerprint_(std::move(fingerprint)) {
  const auto S = static_cast<std::size_t>(state_count());
  if (moves_.empty() || next_.size() != moves_.size() * S) throw std::invalid_argument("a POMDP needs a transition per action and state");
  if (outcome_probability_.empty()) throw std::invalid_argument("a POMDP needs at least one outcome");
  for (const auto& o : outcome_probability_) {
    if (static_cast<std::size_t>(o.size()) != S) throw std::invalid_argument("a POMDP needs an outcome probability per state");
  }
  if (starts_.empty()) throw std::invalid_argument("a POMDP needs a start belief");
}

std::int32_t OffsetPomdp::state_of(plume::Offset e) const {
  const int x = std::clamp(e.x, box_.lo.x, box_.hi.x) - box_.lo.x;
  const int y = std::clamp(e.y, box_.lo.y, box_.hi.y) - box_.lo.y;
  const int z = std::clamp(e.z, box_.lo.z, box_.hi.z) - box_.lo.z;
  return (z * box_.rows() + y) * box_.width() + x;
}

plume::Offset OffsetPomdp::offset_of(std::int32_t s) const {
  const int w = box_.width();
  const int r = box_.rows();
  return {box_.lo.x + s % w, box_.lo.y + (s / w) % r, box_.lo.z + s / (w * r)};
}

Belief OffsetPomdp::belief_from(const inference::Posterior& posterior, plume::Site searcher) const {
  std::vector<double> dense(static_cast<std::size_t>(state_count()), 0.0);
  const inference::SiteBox& box = posterior.box();
  const auto& segments = posterior.segments();
  const int rows = box.rows();
  double total = 0.0;
  for (std::size_t r = 0; r < segments.size(); ++r) {
    const auto seg = segments[r];
    const int y = box.lo.y + static_cast<int>(r % static_cast<std::size_t>(rows));
    const int z = box.lo.z + static_cast<int>(r / static_cast<std::size_t>(rows));
    for (int i = seg.lo; i <= seg.hi; ++i) {
      const auto cell = r * static_cast<std::size_t>(posterior.row_stride()) + static_cast<std::size_t>(i);
      const double w = posterior.weights()[cell];
      if (w <= 0.0) continue;
      const plume::Offset e = plume::Site{box.lo.x + i, y, z} - searcher;
      if (e == plume::Offset{}) continue;
      dense[static_cast<std::size_t>(state_of(e))] += w;
      total += w;
    }
  }
  if (!(total > 0.0)) throw std::invalid_argument("a belief needs positive mass off the searcher's site");
  Belief b;
  for (std::size_t s = 0; s < dense.size(); ++s) {
    if (dense[s] > 0.0) {
      b.state.push_back(static_cast<std::int32_t>(s));
      b.p.push_back(dense[s] / total);
    }
  }
  return b;
}

namespace {

std::vector<plume::Offset> move_offsets(const plume::World& world) {
  std::vector<plume::Offset> out;
  for (const plume::Move m : world.moves()) out.push_back(m.offset());
  return out;
}

// The transitions and outcome tables of a box, with `reference` the searcher's site used
// to ask the world whether a source offset can still be reached.
struct Tables {
  std::vector<std::int32_t> next;
  std::vector<Eigen::ArrayXd> outcomes;
};

Tables tables_for(const inference::OffsetBox& box, const std::vector<plume::Offset>& moves, const plume::World& world,
                  plume::Site reference, const inference::Likelihood& likelihood) {
  const OffsetPomdp shape(box, moves, std::vector<std::int32_t>(moves.size() * box.volume(), 0),
                          {Eigen::ArrayXd::Zero(static_cast<Eigen::Index>(box.volume()))}, 0.0,
                          {OffsetPomdp::StartBelief{1.0, {}, "", plume::Observation::nothing()}}, "");
  const auto S = static_cast<std::int32_t>(box.volume());
  Tables t;
  t.next.resize(moves.size() * static_cast<std::size_t>(S));
  for (std::size_t a = 0; a < moves.size(); ++a) {
    for (std::int32_t s = 0; s < S; ++s) {
      const plume::Offset e = shape.offset_of(s) - moves[a];
      std::int32_t n = 0;
      if (e == plume::Offset{}) {
        n = OffsetPomdp::kFound;
      } else if (!world.can_reach(reference + e, reference)) {
        n = OffsetPomdp::kStranded;
      } else {
        n = shape.state_of(e);
      }
      t.next[a * static_cast<std::size_t>(S) + static_cast<std::size_t>(s)] = n;
    }
  }
  for (int k = 0; k < likelihood.outcome_count(); ++k) {
    Eigen::ArrayXd p(S);
    for (std::int32_t s = 0; s < S; ++s) p[s] = likelihood.probability(k, shape.offset_of(s));
    t.outcomes.push_back(std::move(p));
  }
  return t;
}

OffsetPomdp isotropic_pomdp(const eval::Scenario& scenario, const plume::IsotropicWorld& world) {
  const plume::Site centre = world.centre();
  const std::vector<double>& law = world.initial_hit_law();
  std::vector<OffsetPomdp::StartBelief> starts;
  std::shared_ptr<const inference::Likelihood> likelihood;
  // The box's shape first: the likelihood's, built by the first prior.
  std::vector<std::pair<int, inference::Posterior>> priors;
  for (int h = 1; h < static_cast<int>(law.size()); ++h) {
    if (!(law[static_cast<std::size_t>(h)] > 0.0)) continue;
    const plume::Start start{centre, centre, plume::Observation::hit_count(h)};
    priors.emplace_back(h, scenario.belief->prior(start));
  }
  if (priors.empty()) throw std::invalid_argument("the isotropic world can produce no first hit");
  const inference::Likelihood& lk = priors.front().second.likelihood();
  const inference::OffsetBox box = lk.box();
  const std::vector<plume::Offset> moves = move_offsets(world);
  Tables t = tables_for(box, moves, world, centre, lk);
  const OffsetPomdp shape(box, moves, t.next, t.outcomes, 0.0, {OffsetPomdp::StartBelief{1.0, {}, "", plume::Observation::nothing()}}, "");
  for (const auto& [h, prior] : priors) {
    starts.push_back({law[static_cast<std::size_t>(h)], shape.belief_from(prior, centre), "h0=" + std::to_string(h),
                      plume::Observation::hit_count(h)});
  }
  return OffsetPomdp(box, moves, std::move(t.next), std::move(t.outcomes), 0.0, std::move(starts),
                     scenario.config.dump());
}

OffsetPomdp lattice_pomdp(const eval::Scenario& scenario, const PomdpOptions& options) {
  const eval::LatticeScenarioConfig config = eval::lattice_scenario_config(scenario.to_json());
  const int D = config.resolved_prior_depth();
  const int half_width = D + 1 + options.crosswind_margin;
  const inference::OffsetBox box{{-half_width, -(D + 1), 0}, {half_width, 0, 0}};
  const plume::Site r0 = config.start;
  const plume::World& world = *scenario.world;
  const std::vector<plume::Offset> moves = move_offsets(world);
  std::vector<std::pair<int, inference::Posterior>> priors;
  for (int dx : {-1, 0, 1}) {
    const plume::Start start{plume::Site{}, r0, plume::Observation::lattice_hit(dx)};
    try {
      priors.emplace_back(dx, scenario.belief->prior(start));
    } catch (const std::domain_error&) {
      // A contact the prior calls impossible: it never starts an episode.
    }
  }
  if (priors.empty()) throw std::invalid_argument("no first contact is possible at the start " + plume::to_string(r0));
  const inference::Likelihood& lk = priors.front().second.likelihood();
  Tables t = tables_for(box, moves, world, r0, lk);
  const OffsetPomdp shape(box, moves, t.next, t.outcomes, 0.0, {OffsetPomdp::StartBelief{1.0, {}, "", plume::Observation::nothing()}}, "");
  // The law of the first contact's direction at the true source (the origin): the model's.
  std::vector<OffsetPomdp::StartBelief> starts;
  double total = 0.0;
  for (const auto& [dx, prior] : priors) {
    const double w = lk.probability(lk.outcome_index(plume::Observation::lattice_hit(dx)), plume::Site{} - r0);
    total += w;
    starts.push_back({w, shape.belief_from(prior, r0), "dx0=" + std::to_string(dx), plume::Observation::lattice_hit(dx)});
  }
  if (!(total > 0.0)) throw std::invalid_argument("the likelihood gives no first contact at " + plume::to_string(r0));
  for (auto& s : starts) s.weight /= total;
  std::erase_if(starts, [](const OffsetPomdp::StartBelief& s) { return !(s.weight > 0.0); });
  return OffsetPomdp(box, moves, std::move(t.next), std::move(t.outcomes), options.stranded_cost, std::move(starts),
                     scenario.config.dump());
}

}  // namespace

OffsetPomdp make_offset_pomdp(const eval::Scenario& scenario, const PomdpOptions& options) {
  options.validate();
  scenario.validate();
  if (!scenario.belief) throw std::invalid_argument("the POMDP view needs a world that offers a posterior");
  if (const auto* iso = dynamic_cast<const plume::IsotropicWorld*>(scenario.world.get())) {
    return isotropic_pomdp(scenario, *iso);
  }
  if (scenario.world->name() == "lattice") return lattice_pomdp(scenario, options);
  throw std::invalid_argument("no POMDP view of the world '" + scenario.world->name() + "'");
}

}  // namespace olfsearch::solve
