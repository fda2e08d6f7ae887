// SPDX-License-Identifier: BSD-3-Clause
#include "policies/infotaxis.hpp"
#include "inference/posterior.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

namespace olfsearch::policies {

namespace {

using ConstSegment = Eigen::Map<const Eigen::ArrayXd>;
using Segment = Eigen::Map<Eigen::ArrayXd>;

constexpr double kTieTolerance = 1e-12;

bool better(double value, double best) {
  return value < best - kTieTolerance * std::max(1.0, std::abs(best));
}

}  // namespace

InfotaxisPolicy::InfotaxisPolicy() {
  parameters_.declare({"strand_price", 0.0, 0.0, 100.0,
                       "nats added per unit of posterior mass a move strands for good (0 = plain infotaxis)"});
  parameters_.declare({"strand_cap", 1.0, 0.0, 1.0,
                       "moves stranding more posterior mass than this are ruled out (1 = no cap)"});
  parameters_.declare({"strand_budget", 1.0, 0.0, 1.0,
                       "posterior mass the episode's moves may strand in all; a move overspending it is ruled out (1 = none)"});
  parameters_.declare({"strand_odds", 1.0, 0.0, 1.0,
                       "a move is ruled out while a row it strands keeps a Bayes factor above this against the episode's prior: "
                       "at most this chance of stranding a source at any distance (1 = no rule)"});
  parameters_.declare({"strand_odds_blocks", 1.0, 1.0, 64.0,
                       "strand_odds judges each row in this many runs of columns of equal prior mass, each its own "
                       "hypothesis (1 = the whole row)", true});
  parameters_.declare({"stall_gain", 1e-3, 0.0, 10.0,
                       "under a spent strand budget or strand_odds, a move teaching fewer nats than this gives way to a step toward the row's nearest live cell"});
  parameters_.declare({"distance_weight", 0.0, 0.0, 10.0,
                       "nats added per expected step from the destination to a reachable source"});
  parameters_.declare({"horizon", 1.0, 1.0, 4.0,
                       "moves looked ahead by an exhaustive tree over moves and outcomes", true});
  parameters_.declare({"lookahead_upwind", 0.0, 0.0, 1.0,
                       "1: a horizon > 1 tree continues below its first move with the upwind moves only (needs a wind); "
                       "0 = every move", true});
  parameters_.declare({"tie_margin", 0.0, 0.0, 10.0,
                       "nats: of the allowed moves within this of the best value, the one nearest the posterior mass is "
                       "chosen (0 = the first in the world's move order)"});
  parameters_.declare({"discount", 1.0, 0.0, 1.0,
                       "weight of the rest of the tree against the first move's own cost (horizon > 1)"});
  parameters_.declare({"entropy_tolerance", 0.0, 0.0, 0.1,
                       "nats: bound on the error of each move's expected entropy, cells of the far field and rows of negligible mass summed as the far field (0 = exact)"});
}

const InfotaxisPolicy::Settings& InfotaxisPolicy::settings() {
  if (settings_revision_ == parameters_.revision()) return settings_;
  settings_ = {get("strand_price"), get("strand_cap"), get("strand_budget"), get("strand_odds"),
               static_cast<int>(get("strand_odds_blocks")), get("stall_gain"), get("distance_weight"),
               static_cast<int>(get("horizon")), get("lookahead_upwind") > 0.0, get("tie_margin"), get("discount"),
               get("entropy_tolerance")};
  settings_revision_ = parameters_.revision();
  return settings_;
}

WorldNeeds InfotaxisPolicy::world_needs_of(const ParameterSet& parameters) {
  return {.wind = parameters.get("lookahead_upwind") > 0.0 && parameters.get("horizon") > 1.0};
}

inference::FarFieldCut InfotaxisPolicy::far_field_cut(const inference::BeliefView& b, const Settings& s) {
  if (s.entropy_tolerance <= 0.0 || b.row_sums == nullptr) return {};
  const inference::Likelihood& lik = b.shape->likelihood();
  if (!far_field_ || far_field_->likelihood() != &lik || far_field_tolerance_ != s.entropy_tolerance) {
    budget_ = inference::far_field_budget(lik.outcome_count(), s.entropy_tolerance);
    far_field_ = std::make_shared<const inference::FarField>(b.shape->shared_likelihood(), budget_.theta);
    far_field_tolerance_ = s.entropy_tolerance;
  }
  inference::choose_negligible_rows(b, budget_.row_mass, skipped_rows_, row_order_);
  return {far_field_->supports(), skipped_rows_.data(), far_field_->reach()};
}

inference::FoldedSums InfotaxisPolicy::folded_sums(const inference::BeliefView& b) {
  const std::shared_ptr<const inference::Likelihood>& lik = b.shape->shared_likelihood();
  if (folded_for_ != lik) {
    folded_law_ = inference::FoldedLaw::of(lik);
    folded_for_ = lik;
  }
  return {folded_law_.get(), &folded_belief_};
}

void InfotaxisPolicy::reset(const EpisodeStart& start) {
  if (start.world != nullptr && !can_run_in(world_needs(), *start.world)) {
    throw std::invalid_argument("lookahead_upwind=1 looks ahead over the moves against the wind, which world '" +
                                start.world->name() + "' does not have");
  }
  world_ = start.world;
  scores_.clear();
  spent_ = 0.0;
  prior_rows_ = {};
}

Decision InfotaxisPolicy::act(const Knowledge& k) {
  if (k.posterior == nullptr) throw std::logic_error("infotaxis needs the posterior");
  world_ = k.world;
  const Settings s = settings();
  if (s.strand_odds < 1.0 && prior_rows_.empty())
    prior_rows_ = inference::RowMasses::of(inference::BeliefView::of(*k.posterior), s.strand_odds_blocks);
  best_value(inference::BeliefView::of(*k.posterior), k.position, s.horizon, s, &scores_, &chosen_);
  spent_ += scores_[chosen_].newly_stranded;
  return Decision::go(scores_[chosen_].move);
}

double InfotaxisPolicy::best_value(const inference::BeliefView& b, plume::Site from, int depth, const Settings& s,
                                   std::vector<Scored>* scores, std::size_t* chosen) {
  const auto moves = world_->moves();
  const std::size_t level = static_cast<std::size_t>(depth - 1);
  // Level l's looks are looks_[l * moves .. (l + 1) * moves), taken in one pass.
  if (looks_.size() < (level + 1) * moves.size()) looks_.resize((level + 1) * moves.size());
  if (scratch_.size() < level) scratch_.resize(level);

  const inference::BeliefTotals t = inference::totals(b);
  // The budget rules the move actually made, so only the root of the tree spends it.
  const bool root = scores != nullptr;
  const bool budgeted = root && s.strand_budget < 1.0;
  // Like the budget, the odds rule governs the move made, not the lookahead's moves.
  const bool odds_ruled = root && s.strand_odds < 1.0;
  const bool strands = s.strand_price > 0.0 || s.strand_cap < 1.0 || budgeted || odds_ruled;
  const double already = budgeted ? inference::stranded_mass(b, *world_, from) : 0.0;
  // Rounding in the sums must not rule out a move that strands nothing new.
  const double left = s.strand_budget - spent_ + 1e-12;
  std::vector<Scored> local;
  std::vector<Scored>& out = scores != nullptr ? *scores : local;
  out.clear();

  // Below the root, lookahead_upwind keeps the moves against the wind (reset refuses a
  // world without one); the root always weighs every move.
  const std::optional<plume::Offset> wind = !root && s.lookahead_upwind ? world_->wind() : std::nullopt;
  const auto weighed = [&](plume::Move m) {
    const plume::Offset d = m.offset();
    return !wind || d.x * wind->x + d.y * wind->y + d.z * wind->z < 0;
  };
  // The root sizes the levels' scratch once, so that no deeper call moves it.
  if (levels_.size() < level + 1) levels_.resize(level + 1);
  std::vector<plume::Move>& kept = levels_[level].moves;
  std::vector<plume::Site>& destinations = levels_[level].destinations;
  kept.clear();
  destinations.clear();
  for (const plume::Move m : moves) {
    if (!weighed(m)) continue;
    kept.push_back(m);
    destinations.push_back(world_->apply(from, m));
  }
  // Only the expected entropies are needed here, never the entropy after each outcome.
  // The bounded look serves the move made; a lookahead's hypothetical beliefs stay exact.
  const inference::FarFieldCut cut = root ? far_field_cut(b, s) : inference::FarFieldCut{};
  inference::look_at_expected_entropy(b, t, destinations,
                                      std::span<inference::MoveLook>(looks_.data() + level * moves.size(), kept.size()),
                                      cut, folded_sums(b));

  for (std::size_t move = 0; move < kept.size(); ++move) {
    const plume::Move m = kept[move];
    const plume::Site dest = destinations[move];
    // Re-read after every deeper level: growing looks_ there moves it.
    inference::MoveLook& look = looks_[level * moves.size() + move];

    // Written in place: a Scored built on the stack and then copied in stalled the copy's
    // wide loads on the narrow stores just made (a tenth of a decision on the standard
    // isotropic grid).
    Scored& x = out.emplace_back();
    x.move = m;
    x.destination = dest;
    x.expected_entropy = look.expected_entropy;
    double cost = look.expected_entropy;
    if (strands) {
      x.stranded = inference::stranded_mass(b, *world_, dest);
      cost += s.strand_price * x.stranded;
      x.allowed = x.stranded <= s.strand_cap;
      if (budgeted) x.newly_stranded = std::max(0.0, x.stranded - already);
      if (odds_ruled) x.stranding_factor = inference::worst_stranding_factor(b, prior_rows_, *world_, from, dest);
      // With both rules a move may pass either: while the budget can pay it rules as
      // alone, and once it cannot, the odds rule still lets a move out of a row whose
      // evidence says it is empty, instead of the stall guard's creep.
      const bool within_budget = x.newly_stranded <= left;
      const bool within_odds = x.stranding_factor <= s.strand_odds;
      if (budgeted && odds_ruled) x.allowed = x.allowed && (within_odds || within_budget);
      else if (budgeted) x.allowed = x.allowed && within_budget;
      else if (odds_ruled) x.allowed = x.allowed && within_odds;
    }
    if (s.distance_weight > 0.0) cost += s.distance_weight * inference::expected_steps(b, *world_, dest).mean_steps;

    double value = cost;
    if (depth > 1 && s.discount > 0.0) {
      // The rest of the tree: for every outcome at dest, the best value from there.
      double rest = 0.0;
      const std::vector<double> p_outcome = look.p_outcome;  // looks_ may grow below
      for (int k = 0; k < static_cast<int>(p_outcome.size()); ++k) {
        const double p = p_outcome[static_cast<std::size_t>(k)];
        if (p <= 0.0) continue;
        Scratch& sc = scratch_[level - 1];
        // The posterior after observing outcome k at dest (which did not hold the source).
        const auto& box = b.shape->box();
        const auto& lik = b.shape->likelihood();
        const auto& tbox = lik.box();
        // Laid out as the belief's rows (its stride, no margin), so one index serves both.
        const auto stride = static_cast<std::size_t>(b.stride);
        const auto size = static_cast<Eigen::Index>(b.segments->size() * stride);
        if (sc.weights.size() != size) {
          sc.weights.setZero(size);
          sc.log_weights.setZero(size);
        }
        sc.segments = *b.segments;
        const auto rows = static_cast<std::size_t>(box.rows());
        for (std::size_t r = 0; r < sc.segments.size(); ++r) {
          const auto seg = sc.segments[r];
          if (seg.hi < seg.lo) continue;
          const int y = box.lo.y + static_cast<int>(r % rows);
          const int z = box.lo.z + static_cast<int>(r / rows);
          const auto cell = r * stride + static_cast<std::size_t>(seg.lo);
          const auto n = static_cast<Eigen::Index>(seg.hi - seg.lo + 1);
          Segment w(sc.weights.data() + cell, n);
          Segment lw(sc.log_weights.data() + cell, n);
          w = ConstSegment(b.weights + cell, n);
          lw = ConstSegment(b.log_weights + cell, n);
          const int ey = y - dest.y;
          const int ez = z - dest.z;
          for (int i = seg.lo; i <= seg.hi; ++i) {
            const int ex = box.lo.x + i - dest.x;
            const plume::Offset e{ex, ey, ez};
            const auto c = r * stride + static_cast<std::size_t>(i);
            if (tbox.contains(e)) {
              const double* row = lik.row(k, ey, ez);
              const double* log_row = lik.log_row(k, ey, ez);
              sc.weights[static_cast<Eigen::Index>(c)] *= row[ex - tbox.lo.x];
              sc.log_weights[static_cast<Eigen::Index>(c)] += log_row[ex - tbox.lo.x];
            } else {
              sc.weights[static_cast<Eigen::Index>(c)] *= lik.outside(k);
              sc.log_weights[static_cast<Eigen::Index>(c)] += lik.log_outside(k);
            }
          }
        }
        if (box.contains(dest)) {
          const auto c = b.shape->row_index(dest.y, dest.z) * stride + static_cast<std::size_t>(dest.x - box.lo.x);
          sc.weights[static_cast<Eigen::Index>(c)] = 0.0;
        }
        inference::BeliefView next;
        next.shape = b.shape;
        next.weights = sc.weights.data();
        next.log_weights = sc.log_weights.data();
        next.segments = &sc.segments;
        next.scale = b.scale / p;
        next.stride = b.stride;
        rest += p * best_value(next, dest, depth - 1, s, nullptr, nullptr);
      }
      value = (1.0 - s.discount) * cost + s.discount * rest;
    }
    x.value = value;
  }

  // The best allowed move; when the cap rules every move out, the one stranding least.
  const bool any_allowed = std::any_of(out.begin(), out.end(), [](const Scored& x) { return x.allowed; });
  std::size_t best = out.size();
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (any_allowed && !out[i].allowed) continue;
    if (best == out.size()) {
      best = i;
      continue;
    }
    const double vi = any_allowed ? out[i].value : out[i].stranded;
    const double vb = any_allowed ? out[best].value : out[best].stranded;
    if (better(vi, vb)) best = i;
  }
  if (root && s.tie_margin > 0.0 && any_allowed) best = nearest_of_ties(b, out, best, s);
  if (budgeted || odds_ruled) {
    const std::size_t sweep = sweep_move(b, from, t, out, best, s);
    if (sweep < out.size()) best = sweep;
  }
  if (chosen != nullptr) *chosen = best;
  return out[best].value;
}

std::size_t InfotaxisPolicy::nearest_of_ties(const inference::BeliefView& b, const std::vector<Scored>& scores,
                                             std::size_t best, const Settings& s) const {
  std::size_t nearest = scores.size();
  double nearest_steps = 0.0;
  for (std::size_t i = 0; i < scores.size(); ++i) {
    if (!scores[i].allowed || scores[i].value > scores[best].value + s.tie_margin) continue;
    const double steps = inference::expected_steps(b, *world_, scores[i].destination).mean_steps;
    if (nearest == scores.size() || better(steps, nearest_steps)) {
      nearest = i;
      nearest_steps = steps;
    }
  }
  return nearest;  // `best` itself is within the margin, so some move is
}

// The stall of a strand rule (budget or odds): every move out of the row is ruled out, and the move chosen
// teaches (almost) nothing, typically outside the plume with the row's own mass
// unresolved: the planner would stay, or pace between visited cells, for ever. Only
// visiting the row's live cells resolves that mass, so the planner steps along the row
// toward the nearest one (the lower x on a tie). out.size() when not stalled.
std::size_t InfotaxisPolicy::sweep_move(const inference::BeliefView& b, plume::Site from, const inference::BeliefTotals& t,
                                        const std::vector<Scored>& scores, std::size_t chosen,
                                        const Settings& s) const {
  if (s.stall_gain <= 0.0) return scores.size();
  const auto leaves_row = [](const Scored& x) { return x.move.dy() != 0 || x.move.dz() != 0; };
  const bool blocked = std::any_of(scores.begin(), scores.end(), leaves_row) &&
                       std::none_of(scores.begin(), scores.end(),
                                    [&](const Scored& x) { return leaves_row(x) && x.allowed; });
  if (!blocked) return scores.size();
  // H = -sum pi log pi with pi = c w and c sum w = 1.
  const double c = b.scale;
  const double entropy = -(c * t.weight_log_weight + std::log(c) * c * t.weight);
  if (entropy - scores[chosen].expected_entropy >= s.stall_gain) return scores.size();

  const auto& box = b.shape->box();
  if (from.y < box.lo.y || from.y > box.hi.y || from.z < box.lo.z || from.z > box.hi.z) return scores.size();
  const auto r = b.shape->row_index(from.y, from.z);
  const auto seg = (*b.segments)[r];
  const double* row = b.weights + r * static_cast<std::size_t>(b.stride);
  const int here = from.x - box.lo.x;
  int step = 0;
  for (int d = 1; step == 0 && (here - d >= seg.lo || here + d <= seg.hi); ++d) {
    if (here - d >= seg.lo && here - d <= seg.hi && row[here - d] > 0.0) step = -1;
    else if (here + d >= seg.lo && here + d <= seg.hi && row[here + d] > 0.0) step = 1;
  }
  if (step == 0) return scores.size();
  for (std::size_t i = 0; i < scores.size(); ++i) {
    const plume::Move m = scores[i].move;
    if (m.dx() == step && m.dy() == 0 && m.dz() == 0 && scores[i].allowed) return i;
  }
  return scores.size();
}

}  // namespace olfsearch::policies
