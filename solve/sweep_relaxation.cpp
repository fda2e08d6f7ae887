// SPDX-License-Identifier: BSD-3-Clause
#include "solve/sweep_relaxation.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <functional>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "inference/likelihood.hpp"
#include "inference/posterior.hpp"
#include "solve/offset_pomdp.hpp"

namespace olfsearch::solve {

namespace {

// What the history has ruled out, in the source's frame (solve/sweep_relaxation.hpp): the
// row y, the cone c.x + c.y <= U, c.x - c.y >= V, and the row's sites still to visit on
// either side of the searcher.
struct Key {
  int y = 0;
  int U = 0;
  int V = 0;
  int nl = 0;
  int nr = 0;

  friend bool operator==(const Key&, const Key&) = default;

  // The row's possible sites, [first, last] (empty when first > last).
  int first() const { return V + y; }
  int last() const { return U - y; }

  std::uint64_t packed() const {
    constexpr int kBias = 1 << 13;
    return (static_cast<std::uint64_t>(y) << 52) | (static_cast<std::uint64_t>(U + kBias) << 38) |
           (static_cast<std::uint64_t>(V + kBias) << 24) | (static_cast<std::uint64_t>(nl) << 12) |
           static_cast<std::uint64_t>(nr);
  }
};

// The sites of row `y` still to visit after the searcher has stood on x alone in it.
Key entering_row(int y, int U, int V, int x) {
  Key k{y, U, V, 0, 0};
  const int first = k.first();
  const int last = k.last();
  if (first > last) return k;
  k.nl = std::max(0, std::min(x - 1, last) - first + 1);
  k.nr = std::max(0, last - std::max(x + 1, first) + 1);
  return k;
}

// The known source's cost with no rule: y upwind steps, and |x| crosswind, diagonals
// doing both at once.
double rule_free(int x, int y) { return static_cast<double>(std::max(std::abs(x), y)); }

// The lattice's outcomes: nothing and a hit with each of three directions.
constexpr std::size_t kOutcomes = 4;
constexpr std::size_t kMoves = 6;

// One move's value at a state of a block: (constant + sum in-block p w) / (1 - self),
// kept as its reciprocal `scale`. The in-block terms are left uninitialised past the count:
// a block holds six of these per state, and zeroing them cost a quarter of the search.
struct InBlock {
  double p;
  int index;
};
struct Choice {
  double constant;
  double scale;
  std::size_t in_block_count;
  std::array<InBlock, kOutcomes> in_block;
};

class RelaxedSearch {
 public:
  // `tick` is called after every kTickBlocks blocks solved.
  RelaxedSearch(const inference::Likelihood& likelihood, int max_y, int x_lo, int x_hi, int margin, double tolerance,
                std::function<void()> tick)
      : max_y_(max_y), x_lo_(x_lo), x_hi_(x_hi), margin_(margin), tolerance_(tolerance), tick_(std::move(tick)) {
    if (static_cast<std::size_t>(likelihood.outcome_count()) != kOutcomes) {
      throw std::invalid_argument("the sweep bound needs the lattice's four outcomes (nothing, a hit from each side)");
    }
    for (int k = 0; k < likelihood.outcome_count(); ++k) {
      const plume::Observation o = likelihood.outcome(k);
      outcome_dx_.push_back(o.is_hit() ? o.dx : kNothing);
    }
    const int width = x_hi_ - x_lo_ + 1;
    probability_.resize(outcome_dx_.size(), std::vector<double>(static_cast<std::size_t>(width * (max_y_ + 1))));
    for (std::size_t k = 0; k < outcome_dx_.size(); ++k) {
      for (int y = 0; y <= max_y_; ++y) {
        for (int x = x_lo_; x <= x_hi_; ++x) {
          probability_[k][index(x, y)] = likelihood.probability(static_cast<int>(k), plume::Offset{-x, -y, 0});
        }
      }
    }
  }

  // W at a state with no site of the row left to visit.
  double value(int y, int U, int V, int x) { return at(Key{y, U, V, 0, 0}, x); }

  std::uint64_t blocks() const { return memo_.size(); }
  std::uint64_t states() const { return states_; }

 private:
  static constexpr int kNothing = 2;  // not a hit's dx

  struct Block {
    int lo = 0;
    std::vector<double> w;
  };

  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(x_hi_ - x_lo_ + 1) + static_cast<std::size_t>(x - x_lo_);
  }

  // Whether x lies past the crosswind cut of `key`'s block, where a state counts only its
  // distance to the source.
  bool past_cut(const Key& key, int x) const { return x < key.V - margin_ || x > key.U + margin_; }

  double at(const Key& key, int x) {
    if (x == 0 && key.y == 0) return 0.0;  // found
    if (past_cut(key, x)) return rule_free(x, key.y);
    const Block& b = block(key);
    return b.w[static_cast<std::size_t>(x - b.lo)];
  }

  // The state after a move from a state of `key` to (x2, y2) and the outcome of index k.
  Key successor(const Key& key, int x, int x2, int y2, std::size_t k) const {
    if (outcome_dx_[k] != kNothing) {
      // The cone of the patch's origin P = (x2 - dx, y2 - 1); the row is cleared.
      const int px = x2 - outcome_dx_[k];
      const int py = y2 - 1;
      return Key{y2, std::min(key.U, px + py), std::max(key.V, px - py), 0, 0};
    }
    if (y2 != key.y) return entering_row(y2, key.U, key.V, x2);
    Key next = key;
    if (x2 < x && next.nl > 0 && key.first() + next.nl - 1 == x2) --next.nl;
    if (x2 > x && next.nr > 0 && key.last() - next.nr + 1 == x2) --next.nr;
    return next;
  }

  const Block& block(const Key& key) {
    const std::uint64_t id = key.packed();
    if (const auto found = memo_.find(id); found != memo_.end()) return found->second;
    if (!in_progress_.insert(id).second) throw std::logic_error("the relaxed search met a cycle between blocks");
    const int lo = key.V - margin_;
    const int hi = key.U + margin_;
    if (lo < x_lo_ + 1 || hi > x_hi_ - 1 || key.y > max_y_) {
      throw std::logic_error("the relaxed search left its tables at y = " + std::to_string(key.y) + ", U = " +
                             std::to_string(key.U) + ", V = " + std::to_string(key.V));
    }
    const auto n = static_cast<std::size_t>(hi - lo + 1);
    const bool may_go_upwind = key.y >= 1 && key.nl == 0 && key.nr == 0;

    // The moves of each state, kMoves slots per state (count[i] of them used). Successor
    // blocks are looked up once per run of states that share them.
    const auto choices = std::make_unique_for_overwrite<Choice[]>(n * kMoves);
    std::vector<std::uint8_t> count(n, 0);
    std::vector<std::pair<Key, const Block*>> seen(kMoves * kOutcomes, {Key{-1, 0, 0, 0, 0}, nullptr});
    for (int x = lo; x <= hi; ++x) {
      if (x == 0 && key.y == 0) continue;
      const auto i = static_cast<std::size_t>(x - lo);
      std::size_t move = 0;
      for (int dy : {-1, 0}) {
        if (dy == -1 && !may_go_upwind) continue;
        for (int dx : {-1, 0, 1}) {
          const int x2 = x + dx;
          const int y2 = key.y + dy;
          Choice& c = choices[i * kMoves + count[i]];  // kept only if the move can leave x
          c.constant = 1.0;
          c.in_block_count = 0;
          double self = 0.0;
          if (!(x2 == 0 && y2 == 0)) {
            for (std::size_t k = 0; k < kOutcomes; ++k) {
              const double p = probability_[k][index(x2, y2)];
              if (!(p > 0.0)) continue;
              const Key next = successor(key, x, x2, y2, k);
              if (!(next == key)) {
                auto& [seen_key, seen_block] = seen[move * kOutcomes + k];
                if (past_cut(next, x2)) {
                  c.constant += p * rule_free(x2, y2);
                  continue;
                }
                if (seen_block == nullptr || !(seen_key == next)) {
                  seen_block = &block(next);
                  seen_key = next;
                }
                c.constant += p * seen_block->w[static_cast<std::size_t>(x2 - seen_block->lo)];
              } else if (past_cut(key, x2)) {
                c.constant += p * rule_free(x2, y2);
              } else if (x2 == x) {
                self += p;
              } else {
                c.in_block[c.in_block_count++] = {p, x2 - lo};
              }
            }
          }
          ++move;
          if (self < 1.0) {
            c.scale = 1.0 / (1.0 - self);
            ++count[i];
          }
        }
      }
    }

    Block b{lo, std::vector<double>(n)};
    for (int x = lo; x <= hi; ++x) b.w[static_cast<std::size_t>(x - lo)] = (x == 0 && key.y == 0) ? 0.0 : rule_free(x, key.y);
    // Gauss-Seidel sweeps, alternately rightwards and leftwards (values travel along the row).
    for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
      double moved = 0.0;
      for (std::size_t step = 0; step < n; ++step) {
        const std::size_t i = sweep % 2 == 0 ? step : n - 1 - step;
        if (count[i] == 0) continue;
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t m = 0; m < count[i]; ++m) {
          const Choice& c = choices[i * kMoves + m];
          double sum = c.constant;
          for (std::size_t j = 0; j < c.in_block_count; ++j) {
            sum += c.in_block[j].p * b.w[static_cast<std::size_t>(c.in_block[j].index)];
          }
          best = std::min(best, sum * c.scale);
        }
        moved = std::max(moved, std::abs(best - b.w[i]));
        b.w[i] = best;
      }
      if (moved <= tolerance_) break;
    }
    in_progress_.erase(id);
    states_ += n;
    const Block& solved = memo_.emplace(id, std::move(b)).first->second;
    if (tick_ && memo_.size() % kTickBlocks == 0) tick_();
    return solved;
  }

  static constexpr int kMaxSweeps = 100000;
  static constexpr std::size_t kTickBlocks = 4096;
  int max_y_;
  int x_lo_;
  int x_hi_;
  int margin_;
  double tolerance_;
  std::function<void()> tick_;
  std::vector<int> outcome_dx_;
  std::vector<std::vector<double>> probability_;
  std::unordered_map<std::uint64_t, Block> memo_;
  std::unordered_set<std::uint64_t> in_progress_;
  std::uint64_t states_ = 0;
};

// The requirements of the header, on every offset the search can meet.
void check_likelihood(const inference::Likelihood& lk, int depth, int span) {
  for (int k = 0; k < lk.outcome_count(); ++k) {
    const plume::Observation o = lk.outcome(k);
    for (int ey = -depth; ey <= 0; ++ey) {
      for (int ex = -span; ex <= span; ++ex) {
        const plume::Offset e{ex, ey, 0};
        if (e == plume::Offset{}) continue;
        const double p = lk.probability(k, e);
        if (!o.is_hit() && !(p > 0.0)) {
          throw std::invalid_argument("the sweep bound needs 'nothing' to be possible wherever the source is not, but it "
                                      "is impossible at the offset " + plume::to_string(e));
        }
        const bool in_cone = ey <= -1 && std::abs(ex + o.dx) <= -1 - ey;
        if (o.is_hit() && in_cone && !(p > 0.0)) {
          throw std::invalid_argument("the sweep bound needs each hit to be possible on the whole cone of its origin, but " +
                                      plume::to_string(o) + " is impossible at the offset " + plume::to_string(e));
        }
      }
    }
  }
}

void check_start(const OffsetPomdp& pomdp, const OffsetPomdp::StartBelief& start, int depth) {
  std::unordered_set<std::int32_t> support(start.belief.state.begin(), start.belief.state.end());
  for (int ey = -depth; ey <= -1; ++ey) {
    for (int ex = -start.contact.dx + 1 + ey; ex <= -start.contact.dx - 1 - ey; ++ex) {
      if (!support.contains(pomdp.state_of({ex, ey, 0}))) {
        throw std::invalid_argument("the sweep bound needs the first contact's belief to cover the cone of its apex, "
                                    "but after " + start.label + " it leaves out the offset " +
                                    plume::to_string(plume::Offset{ex, ey, 0}));
      }
    }
  }
}

}  // namespace

SweepRelaxationBound sweep_relaxation_bound(const eval::Scenario& scenario, const SweepRelaxationOptions& options) {
  if (scenario.world->name() != "lattice") {
    throw std::invalid_argument("the sweep bound is the lattice's (its rows and cones), not the world '" +
                                scenario.world->name() + "'s");
  }
  if (options.margin < -1) throw std::invalid_argument("the sweep bound's margin must be >= 0 (or -1 for the default)");
  if (!(options.tolerance > 0.0)) throw std::invalid_argument("the sweep bound's tolerance must be positive");
  const OffsetPomdp pomdp = make_offset_pomdp(scenario, {});
  const eval::LatticeScenarioConfig config = eval::lattice_scenario_config(scenario.to_json());
  const int margin = options.margin >= 0 ? options.margin : config.resolved_prior_depth() + 2;
  const inference::Posterior prior =
      scenario.belief->prior(plume::Start{plume::Site{}, config.start, pomdp.starts().front().contact});
  const inference::Likelihood& lk = prior.likelihood();

  // The start states in the source's frame: the searcher at p = -e, the first contact's
  // cone with apex P = p - (dx0, 1).
  struct Start {
    int x;
    int y;
    int U;
    int V;
    double p;
  };
  std::vector<std::vector<Start>> starts;
  std::vector<Start> at_source;  // the scenario's source, one state per first contact, p its law
  int U_max = 0;
  int V_min = 0;
  int depth = 1;  // the deepest row a start belief holds, counted from the searcher's
  for (const auto& s : pomdp.starts()) {
    for (const std::int32_t state : s.belief.state) depth = std::max(depth, -pomdp.offset_of(state).y);
  }
  for (const auto& s : pomdp.starts()) {
    check_start(pomdp, s, depth);
    std::vector<Start> row;
    for (std::size_t i = 0; i < s.belief.size(); ++i) {
      const plume::Offset e = pomdp.offset_of(s.belief.state[i]);
      const int x = -e.x;
      const int y = -e.y;
      const int px = x - s.contact.dx;
      const int py = y - 1;
      row.push_back({x, y, px + py, px - py, s.belief.p[i]});
      U_max = std::max(U_max, px + py);
      V_min = std::min(V_min, px - py);
      if (e == plume::Site{} - config.start) at_source.push_back({x, y, px + py, px - py, s.weight});
    }
    starts.push_back(std::move(row));
  }
  if (at_source.size() != pomdp.starts().size()) {
    throw std::logic_error("a first contact's belief leaves out the scenario's own source");
  }
  const int x_lo = V_min - margin - 2;
  const int x_hi = U_max + margin + 2;
  check_likelihood(lk, depth, x_hi - x_lo);

  // The sources whose W is asked for: the start beliefs' states, or the scenario's source
  // once per first contact.
  SweepRelaxationProgress progress;
  if (options.at_source_only) {
    progress.sources = at_source.size();
  } else {
    for (const auto& row : starts) progress.sources += row.size();
  }
  const auto started = std::chrono::steady_clock::now();
  auto last_report = started;
  const RelaxedSearch* running = nullptr;
  const auto report = [&](bool always) {
    const auto now = std::chrono::steady_clock::now();
    if (!options.progress || (!always && now - last_report < std::chrono::seconds(1))) return;
    last_report = now;
    progress.blocks = running->blocks();
    progress.states = running->states();
    progress.seconds = std::chrono::duration<double>(now - started).count();
    options.progress(progress);
  };
  RelaxedSearch search(lk, depth, x_lo, x_hi, margin, options.tolerance, [&] { report(false); });
  running = &search;
  SweepRelaxationBound out;
  out.margin = margin;
  for (const Start& s : at_source) {
    out.at_source += s.p * search.value(s.y, s.U, s.V, s.x);
    if (options.at_source_only) ++progress.sources_done;
  }
  if (options.at_source_only) {
    out.value = std::numeric_limits<double>::quiet_NaN();
    starts.clear();  // no start belief's bound asked for
  }
  for (std::size_t i = 0; i < starts.size(); ++i) {
    double v = 0.0;
    for (const Start& s : starts[i]) {
      v += s.p * search.value(s.y, s.U, s.V, s.x);
      ++progress.sources_done;
      report(false);
    }
    out.per_start.push_back(v);
    out.value += pomdp.starts()[i].weight * v;
  }
  report(true);
  out.blocks = search.blocks();
  out.states = search.states();
  return out;
}

}  // namespace olfsearch::solve
