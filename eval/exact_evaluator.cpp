// SPDX-License-Identifier: BSD-3-Clause
#include "eval/exact_evaluator.hpp"

#include "eval/exact_contact_rows.hpp"
#include "eval/exact_row_sweep.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace olfsearch::eval {

namespace {

using exact_detail::Mass;
using exact_detail::Pmf;
using exact_detail::RowLaw;
using exact_detail::SiteLaw;

long overlap(int a_lo, int a_hi, int b_lo, int b_hi) {
  const int lo = std::max(a_lo, b_lo);
  const int hi = std::min(a_hi, b_hi);
  return hi >= lo ? hi - lo + 1 : 0;
}

// The vertices of one row, x = -y .. y, allocated on first deposit.
struct Row {
  std::vector<Mass> mass;
  std::vector<Pmf> pmf;
};

class Recursion {
 public:
  Recursion(const ExactStrategy& strategy, const plume::LatticeWorld& world, const ExactOptions& options)
      : strategy_(strategy), world_(world), sampler_(world.sampler()), options_(options),
        rows_(static_cast<std::size_t>(world.start().y)) {
    const double floor = strategy.kind == ExactStrategyKind::sweep ? options.hit_floor : 0.0;
    rows_law_ = exact_detail::contact_row_laws(sampler_, world.start().y, floor);
    law_.tmax = options.tmax;
    if (pmf_on()) found_pmf_.assign(static_cast<std::size_t>(options.tmax) + 1, 0.0);
  }

  ExactLaw run() {
    const auto began = std::chrono::steady_clock::now();
    start();
    for (int y = world_.start().y - 1; y >= 0; --y) {
      Row& row = rows_[static_cast<std::size_t>(y)];
      if (!row.mass.empty()) {
        for (int x = -y; x <= y; ++x) process({x, y}, row, static_cast<std::size_t>(x + y));
      }
      release(row);
    }
    law_.found = found_.m0;
    law_.time_sum = found_.m1;
    law_.time_square_sum = found_.m2;
    law_.pmf = std::move(found_pmf_);
    law_.time_bound = strategy_.time_bound(world_.start().y) + 1;
    law_.cost.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    law_.cost.peak_megabytes = static_cast<double>(peak_bytes_) / 1e6;
    return std::move(law_);
  }

 private:
  bool pmf_on() const { return options_.tmax > 0; }
  double hit(int x, int y) const { return sampler_.hit_probability(plume::Offset{x, y, 0}); }

  // The first contact at r0: its direction from the sampler's law, its vertex reached at t = 1.
  void start() {
    const plume::Site r0 = world_.start();
    const Mass unit{1.0L, 0.0L, 0.0L};
    Pmf delta;
    delta.p = {1.0};
    const auto w = direction_weights(r0.x, r0.y);
    for (int dx = -1; dx <= 1; ++dx) {
      if (w[dx + 1] > 0) deposit({r0.x - dx, r0.y - 1}, w[dx + 1], unit, pmf_on() ? &delta : nullptr, 1);
    }
  }

  std::array<long double, 3> direction_weights(int x, int y) const {
    return exact_detail::direction_weights(sampler_, x, y);
  }

  // What one leg's contacts send to each vertex of the row below: sum of weights w, of
  // w x shift and of w x shift^2, for x = lo .. lo + size - 1.
  // With a pmf, also the weights of each target's (at most) three contacts, by their shift
  // relative to the site straight above the target: taps[k] has shift base + k - 1.
  struct Gather {
    int lo = 0;
    std::vector<std::array<double, 3>> sums;
    std::vector<std::array<double, 3>> taps;
    void begin(int first, int last, bool with_taps) {
      lo = first;
      sums.assign(static_cast<std::size_t>(last - first + 1), {0.0, 0.0, 0.0});
      if (with_taps) taps.assign(sums.size(), {0.0, 0.0, 0.0});
    }
    void tap(int x, int k, double weight) { taps[static_cast<std::size_t>(x - lo)][static_cast<std::size_t>(k)] += weight; }
    void add(int x, double weight, long shift) {
      std::array<double, 3>& s = sums[static_cast<std::size_t>(x - lo)];
      const double ws = weight * static_cast<double>(shift);
      s[0] += weight;
      s[1] += ws;
      s[2] += ws * static_cast<double>(shift);
    }
  };

  // Adds the gathered weights times what arrived at a vertex (`from`) to row y's vertices:
  // the sum over contacts of add(to, w, from, shift), regrouped.
  void flush(int y, const Mass& from) {
    Row* row = nullptr;
    for (std::size_t j = 0; j < gather_.sums.size(); ++j) {
      const std::array<double, 3>& g = gather_.sums[j];
      if (!(g[0] > 0)) continue;
      if (row == nullptr) {
        row = &rows_[static_cast<std::size_t>(y)];
        if (row->mass.empty()) allocate(*row, y);
      }
      Mass& to = row->mass[static_cast<std::size_t>(gather_.lo + static_cast<int>(j) + y)];
      const long double a0 = g[0];
      const long double a1 = g[1];
      const long double a2 = g[2];
      to.m0 += a0 * from.m0;
      to.m1 += a0 * from.m1 + a1 * from.m0;
      to.m2 += a0 * from.m2 + 2 * a1 * from.m1 + a2 * from.m0;
    }
  }

  // Adds each target's three taps of the vertex's arrival-time pmf to the target's pmf in one
  // pass (a three-point filter), rather than three shifted copies: a third of the writes.
  void flush_pmf(int y, const Pmf& from, const PathLeg& leg) {
    if (from.p.empty()) return;
    const auto n = static_cast<long>(from.p.size());
    padded_.assign(static_cast<std::size_t>(n + 4), 0.0);
    std::copy(from.p.begin(), from.p.end(), padded_.begin() + 2);
    Row& row = rows_[static_cast<std::size_t>(y)];
    for (std::size_t j = 0; j < gather_.taps.size(); ++j) {
      const std::array<double, 3>& k = gather_.taps[j];
      if (!(k[0] > 0 || k[1] > 0 || k[2] > 0)) continue;
      const int x = gather_.lo + static_cast<int>(j);
      // The shift of the site straight above x, by the leg's linear offsets.
      const long base = leg.offset + (leg.dir == 0 ? 0 : static_cast<long>(x - leg.x_first) * leg.dir) + 1;
      // Output u = 0 .. n + 1 is time from.lo + base - 1 + u: taps k read input u - k.
      const long first = from.lo + base - 1;
      const long last = std::min(first + n + 1, options_.tmax);
      if (first > last) continue;
      Pmf& to = row.pmf[static_cast<std::size_t>(x + y)];
      extend(to, first, last);
      double* out = to.p.data() + (first - to.lo);
      const double* in = padded_.data();
      const long count = last - first + 1;
      for (long u = 0; u < count; ++u) out[u] += k[0] * in[u + 2] + k[1] * in[u + 1] + k[2] * in[u];
    }
  }

  // Adds `weight` times what arrived at a vertex, delayed by `shift` steps, to vertex v.
  void deposit(plume::Site v, long double weight, const Mass& from, const Pmf* from_pmf, long shift) {
    Row& row = rows_[static_cast<std::size_t>(v.y)];
    if (row.mass.empty()) allocate(row, v.y);
    const auto i = static_cast<std::size_t>(v.x + v.y);
    add(row.mass[i], weight, from, shift);
    if (from_pmf != nullptr) add_shifted(row.pmf[i], *from_pmf, weight, shift);
  }

  static void add(Mass& to, long double weight, const Mass& from, long shift) {
    exact_detail::add_delayed(to, weight, from, shift);
  }

  // to(t) += weight * from(t - shift) for t <= tmax.
  void add_shifted(Pmf& to, const Pmf& from, long double weight, long shift) {
    if (from.p.empty()) return;
    const long first = from.lo + shift;
    const long last = std::min(from.hi() + shift, options_.tmax);
    if (first > last) return;
    extend(to, first, last);
    const double w = static_cast<double>(weight);
    double* out = to.p.data() + (first - to.lo);
    const double* in = from.p.data();
    const long n = last - first + 1;
    for (long j = 0; j < n; ++j) out[j] += w * in[j];
  }

  void extend(Pmf& pmf, long first, long last) { track(exact_detail::extend(pmf, first, last) * 8); }

  void allocate(Row& row, int y) {
    const auto width = static_cast<std::size_t>(2 * y + 1);
    row.mass.assign(width, Mass{});
    if (pmf_on()) row.pmf.assign(width, Pmf{});
    ++live_rows_;
    law_.cost.peak_rows = std::max(law_.cost.peak_rows, live_rows_);
    track(static_cast<long>(width * (sizeof(Mass) + (pmf_on() ? sizeof(Pmf) : 0))));
  }

  void release(Row& row) {
    if (row.mass.empty()) return;
    long bytes = static_cast<long>(row.mass.size() * sizeof(Mass) + row.pmf.size() * sizeof(Pmf));
    for (const Pmf& p : row.pmf) bytes += static_cast<long>(p.p.size()) * 8;
    row = Row{};
    --live_rows_;
    bytes_ -= bytes;
  }

  void track(long bytes) {
    bytes_ += bytes;
    peak_bytes_ = std::max(peak_bytes_, bytes_);
  }

  // Drops the thin tails of `pmf` (ExactOptions::pmf_trim), counting them in pmf_unresolved:
  // the arrival times a vertex reaches with almost no probability no longer widen every
  // deposit it makes.
  void trim(Pmf& pmf, long double budget) {
    const long before = law_.cost.trimmed_entries;
    law_.pmf_unresolved += exact_detail::trim_tails(pmf, budget, law_.cost.trimmed_entries);
    track(-(law_.cost.trimmed_entries - before) * 8);
  }

  void process(plume::Site v, Row& row, std::size_t i) {
    const Mass m = row.mass[i];
    if (!(m.m0 > 0)) return;
    Pmf* pmf = pmf_on() ? &row.pmf[i] : nullptr;
    if (pmf != nullptr && m.m0 >= options_.cut) trim(*pmf, options_.pmf_trim * m.m0);
    if (strategy_.kind == ExactStrategyKind::passive) return process_passive(v, m, pmf);
    if (m.m0 < options_.cut) {
      law_.unresolved += m.m0;
      law_.pmf_unresolved += m.m0;
      ++law_.cost.dropped_vertices;
      return;
    }
    ++law_.cost.vertices;
    SweepPathWalker walk(v, strategy_.span);
    long double survival = 1.0L;
    while (const std::optional<PathLeg> leg = walk.next()) {
      if (leg->y < 1) continue;  // no patch is ever detected in the source's row
      const RowLaw& r = rows_law_[static_cast<std::size_t>(leg->y)];
      const int leg_lo = std::min(leg->x_first, leg->x_last());
      const int leg_hi = std::max(leg->x_first, leg->x_last());
      // Sites below the floor are passed as if no hit could happen there; each could
      // have had one with probability below the floor (union bound).
      const long below_floor =
          overlap(leg_lo, leg_hi, r.possible_lo, r.possible_hi) - overlap(leg_lo, leg_hi, r.lo, r.hi);
      if (below_floor > 0) law_.skipped += m.m0 * survival * options_.hit_floor * below_floor;
      const int lo = std::max(leg_lo, r.lo);
      const int hi = std::min(leg_hi, r.hi);
      if (lo > hi) continue;  // a run of sites without a followed contact: its time is in the offsets
      const int step = leg->dir >= 0 ? 1 : -1;
      // The leg's contacts lead to the vertices x - 1 .. x + 1 of the row below. Their
      // weights are gathered per target first, in double (each target's sum has at most
      // three terms per leg), and added to the targets' long double masses once per leg:
      // the x87 arithmetic of the masses was most of the recursion's time.
      gather_.begin(lo - 1, hi + 1, pmf != nullptr);
      bool cut_off = false;
      for (int x = step > 0 ? lo : hi; step > 0 ? x <= hi : x >= lo; x += step) {
        const SiteLaw& site = r.sites[static_cast<std::size_t>(x - r.lo)];
        if (site.h == 0.0) continue;
        ++law_.cost.contact_sites;
        const auto contact = static_cast<double>(survival * site.h);
        const long shift = leg->offset_at(x) + 1;
        for (int dx = -1; dx <= 1; ++dx) {
          if (!(site.w[dx + 1] > 0)) continue;
          const double weight = contact * site.w[dx + 1];
          gather_.add(x - dx, weight, shift);
          // The site above target x - dx is x - dx itself; x lies dx columns aside, so its
          // shift differs from that site's by dx * dir: tap dx * dir + 1 of the target.
          if (pmf) gather_.tap(x - dx, leg->dir == 0 ? 1 : dx * leg->dir + 1, weight);
        }
        survival *= 1.0L - site.h;
        if (m.m0 * survival < options_.cut) {
          law_.unresolved += m.m0 * survival;
          law_.pmf_unresolved += m.m0 * survival;
          cut_off = true;
          break;
        }
      }
      flush(leg->y - 1, m);
      if (pmf) flush_pmf(leg->y - 1, *pmf, *leg);
      if (cut_off) return;
    }
    if (walk.end() == PathEnd::source) {
      add(found_, survival, m, walk.source_offset());
      if (pmf) add_found(*pmf, survival, walk.source_offset());
    } else {
      law_.missed += m.m0 * survival;
    }
  }

  void add_found(const Pmf& pmf, long double weight, long shift) {
    for (std::size_t j = 0; j < pmf.p.size(); ++j) {
      const long t = pmf.lo + static_cast<long>(j) + shift;
      if (t > options_.tmax) break;
      found_pmf_[static_cast<std::size_t>(t)] += static_cast<double>(weight) * pmf.p[j];
    }
  }

  // Passive at v: it waits G steps, G geometric with P(G = g) = (1 - h)^(g - 1) h, then
  // steps to v - (dx, 1). A vertex with h = 0 other than the source waits forever: a miss.
  void process_passive(plume::Site v, const Mass& m, const Pmf* pmf) {
    ++law_.cost.vertices;
    if (v.x == 0 && v.y == 0) {
      add(found_, 1.0L, m, 0);
      if (pmf) add_found(*pmf, 1.0L, 0);
      return;
    }
    const double h = hit(v.x, v.y);
    if (h == 0.0) {
      law_.missed += m.m0;
      return;
    }
    ++law_.cost.contact_sites;
    const long double hl = h;
    const long double wait = 1.0L / hl;
    const long double wait_square = (2.0L - hl) / (hl * hl);
    const Mass after{m.m0, m.m1 + m.m0 * wait, m.m2 + 2 * m.m1 * wait + m.m0 * wait_square};
    const auto w = direction_weights(v.x, v.y);
    Pmf waited;
    const bool keep_pmf = pmf != nullptr && !pmf->p.empty() && m.m0 >= options_.cut;
    if (pmf != nullptr && !keep_pmf && m.m0 > 0) law_.pmf_unresolved += m.m0;
    if (keep_pmf && pmf->lo + 1 <= options_.tmax) {
      // g(t) = (1 - h) g(t - 1) + h pmf(t - 1): the pmf convolved with the wait.
      // Past the end of the incoming pmf g only decays, g(t + i) = g(t) (1 - h)^i, so once
      // what it would still put within the horizon is below the trim's budget the rest is
      // dropped (and counted) instead of computed: the wait then costs its body, not the
      // whole horizon.
      waited.lo = pmf->lo + 1;
      const auto horizon = static_cast<std::size_t>(options_.tmax - waited.lo + 1);
      const long double budget = options_.pmf_trim * m.m0;
      waited.p.reserve(std::min(horizon, pmf->p.size() + 64));
      double g = 0.0;
      for (std::size_t j = 0; j < horizon; ++j) {
        const double in = j < pmf->p.size() ? pmf->p[j] : 0.0;
        g = (1.0 - h) * g + h * in;
        waited.p.push_back(g);
        if (j >= pmf->p.size() && budget > 0) {
          // sum_{i = 1}^{horizon - 1 - j} g (1 - h)^i
          const long double q = 1.0L - hl;
          const long double rest = g * q * (1.0L - std::pow(q, static_cast<long double>(horizon - 1 - j))) / hl;
          if (rest <= budget) {
            law_.pmf_unresolved += rest;
            break;
          }
        }
      }
      track(static_cast<long>(waited.p.size()) * 8);
      trim(waited, budget);
      track(-static_cast<long>(waited.p.size()) * 8);
    }
    for (int dx = -1; dx <= 1; ++dx) {
      if (!(w[dx + 1] > 0)) continue;
      Row& row = rows_[static_cast<std::size_t>(v.y - 1)];
      if (row.mass.empty()) allocate(row, v.y - 1);
      const auto i = static_cast<std::size_t>(v.x - dx + v.y - 1);
      add(row.mass[i], w[dx + 1], after, 0);
      if (keep_pmf) add_shifted(row.pmf[i], waited, w[dx + 1], 0);
    }
  }

  const ExactStrategy& strategy_;
  const plume::LatticeWorld& world_;
  const plume::ExactSampler& sampler_;
  ExactOptions options_;
  std::vector<Row> rows_;
  std::vector<RowLaw> rows_law_;
  Gather gather_;
  std::vector<double> padded_;  // flush_pmf's copy of a vertex's pmf with two zeros each side
  Mass found_;
  std::vector<double> found_pmf_;
  ExactLaw law_;
  long live_rows_ = 0;
  long bytes_ = 0;
  long peak_bytes_ = 0;
};

}  // namespace

const char* to_string(ExactMethod method) {
  return method == ExactMethod::row_sweep ? "row-sweep" : "per-contact";
}

ExactMethod parse_exact_method(const std::string& name) {
  if (name == "row-sweep") return ExactMethod::row_sweep;
  if (name == "per-contact") return ExactMethod::per_contact;
  throw std::invalid_argument("the exact evaluator's method is row-sweep or per-contact, not '" + name + "'");
}

void ExactOptions::validate() const {
  if (tmax < 0) throw std::invalid_argument("the exact pmf's horizon tmax must be >= 0, got " + std::to_string(tmax));
  if (!(hit_floor >= 0 && hit_floor < 1)) {
    throw std::invalid_argument("the exact evaluator's hit floor must lie in [0, 1), got " + std::to_string(hit_floor));
  }
  if (!(cut >= 0 && cut < 1)) {
    throw std::invalid_argument("the exact evaluator's cut must lie in [0, 1), got " +
                                std::to_string(static_cast<double>(cut)));
  }
  if (!(pmf_trim >= 0 && pmf_trim < 1)) {
    throw std::invalid_argument("the exact evaluator's pmf trim must lie in [0, 1), got " +
                                std::to_string(static_cast<double>(pmf_trim)));
  }
}

ExactLaw exact_law(const policies::Policy& policy, const plume::LatticeWorld& world, const ExactOptions& options) {
  options.validate();
  const ExactStrategy strategy = exact_strategy(policy, world);
  ExactLaw law = strategy.kind == ExactStrategyKind::sweep && options.method == ExactMethod::row_sweep
                     ? sweep_law_by_rows(strategy, world, options)
                     : Recursion(strategy, world, options).run();
  law.policy = strategy.spec;
  law.recursion = strategy.kind == ExactStrategyKind::passive ? "per-vertex" : to_string(options.method);
  law.start = world.start();
  law.wind = world.params();
  law.cut = options.cut;
  law.pmf_trim = options.tmax > 0 ? options.pmf_trim : 0.0L;
  law.hit_floor = strategy.kind == ExactStrategyKind::sweep ? options.hit_floor : 0.0;
  return law;
}

ExactLaw exact_law(const policies::Policy& policy, const plume::PlumeParams& wind, plume::Site start,
                   const ExactOptions& options) {
  const plume::LatticeWorld world(wind, start);
  return exact_law(policy, world, options);
}

ExactLaw exact_law_with_pmf(const policies::Policy& policy, const plume::LatticeWorld& world,
                            const ExactOptions& given) {
  ExactOptions options = given;
  options.tmax = 0;
  const ExactLaw moments = exact_law(policy, world, options);
  options.tmax = default_tmax(moments);
  ExactLaw law = exact_law(policy, world, options);
  law.cost.seconds += moments.cost.seconds;
  return law;
}

long default_tmax(const ExactLaw& moments) {
  const double mean = moments.mean();
  const double sd = moments.std();
  if (!std::isfinite(mean)) return 1000;
  // Passive's law has a variance dominated by astronomically long waits at sites of tiny
  // hit probability (its std exceeds 10^11 steps from (0, 200)), so the horizon is capped
  // at 40 means; the mass beyond it is reported (ExactLaw::beyond_tmax).
  return static_cast<long>(std::ceil(std::min(std::max(mean + 12.0 * sd, 4.0 * mean), 40.0 * mean))) + 10;
}

}  // namespace olfsearch::eval
