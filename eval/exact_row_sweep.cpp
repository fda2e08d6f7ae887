// SPDX-License-Identifier: BSD-3-Clause
#include "eval/exact_row_sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <vector>

#include "eval/exact_contact_rows.hpp"

namespace olfsearch::eval {

namespace {

using exact_detail::Mass;
using exact_detail::Pmf;
using exact_detail::RowLaw;

// gamma_n = n u / (1 - n u): the relative bound of n rounded additions.
template <typename Real>
long double rounding_gamma(long n) {
  const long double u = std::numeric_limits<Real>::epsilon() / 2;
  const long double nu = static_cast<long double>(n) * u;
  return nu < 1 ? nu / (1 - nu) : std::numeric_limits<long double>::infinity();
}

// A row's prefix and suffix products of (1 - h) over its followed sites lo .. hi:
// before[i] = prod_{j < i}, after[i] = prod_{j >= i}, i = 0 .. n.
struct RowSurvival {
  std::vector<long double> before;
  std::vector<long double> after;
};

// A processed vertex, kept while legs of its path wait for their rows' sweeps.
struct VertexLaw {
  Mass mass;
  Pmf pmf;
  long double pmf_l1 = 0;          // sum of |entries|
  std::vector<double> cumulative;  // cumulative[i] = sum of |entries| before entry i
  int pending = 0;         // legs not yet swept
};

// One leg's followed sites a .. b of a contact row, as that row's sweep reads them.
struct Leg {
  int vertex = 0;
  int a = 0;
  int b = 0;
  bool forward = true;    // swept toward +x
  long shift = 0;         // c: its vector on the sheared time is f(u - c)
  long double scale = 0;  // s / Q(a) (forward) or s / Q'(b) (backward)
  long first = 0;         // the entries first .. last of the vertex's pmf that the leg carries
  long last = -1;
};

// The vertices of one row, x = -y .. y.
struct Row {
  std::vector<Mass> mass;
  std::vector<Pmf> pmf;
};

class RowSweep {
 public:
  RowSweep(const ExactStrategy& strategy, const plume::LatticeWorld& world,
           const ExactOptions& options)
      : strategy_(strategy),
        world_(world),
        sampler_(world.sampler()),
        options_(options),
        rows_law_(exact_detail::contact_row_laws(sampler_, world.start().y, options.hit_floor)),
        legs_(static_cast<std::size_t>(world.start().y) + 1) {
    survival_.resize(rows_law_.size());
    for (std::size_t y = 1; y < rows_law_.size(); ++y) {
      const RowLaw& r = rows_law_[y];
      const std::size_t n = r.sites.size();
      RowSurvival& s = survival_[y];
      s.before.assign(n + 1, 1.0L);
      s.after.assign(n + 1, 1.0L);
      for (std::size_t i = 0; i < n; ++i) s.before[i + 1] = s.before[i] * (1.0L - r.sites[i].h);
      for (std::size_t i = n; i-- > 0;) s.after[i] = s.after[i + 1] * (1.0L - r.sites[i].h);
    }
    law_.tmax = options.tmax;
    if (pmf_on()) found_pmf_.assign(static_cast<std::size_t>(options.tmax) + 1, 0.0);
  }

  ExactLaw run() {
    const auto began = std::chrono::steady_clock::now();
    const int y0 = world_.start().y;
    start();
    for (int y = y0 - 1; y >= 0; --y) {
      Row row = std::move(target_);
      target_ = Row{};
      if (!row.mass.empty()) {
        for (int x = -y; x <= y; ++x) {
          const auto i = static_cast<std::size_t>(x + y);
          if (row.mass[i].m0 > 0) process({x, y}, row.mass[i], pmf_on() ? &row.pmf[i] : nullptr);
        }
        track(-row_bytes(row));
      }
      row = Row{};
      if (y >= 1) sweep(y);
    }
    law_.found = found_.m0;
    law_.time_sum = found_.m1;
    law_.time_square_sum = found_.m2;
    law_.pmf = std::move(found_pmf_);
    law_.time_bound = strategy_.time_bound(y0) + 1;
    // The moments' running sums carry times up to the sheared delay, at most time_bound
    // plus a row's width; their bound is stated relative to time_bound^2.
    const long double stretch = (law_.time_bound + 2.0L * y0 + 2) / law_.time_bound;
    law_.rounding = std::max(pmf_rounding_, mass_rounding_ * stretch * stretch);
    law_.cost.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    law_.cost.peak_megabytes = static_cast<double>(peak_bytes_) / 1e6;
    return std::move(law_);
  }

 private:
  bool pmf_on() const { return options_.tmax > 0; }

  Row& target_row(int y) {
    if (target_.mass.empty()) {
      const auto width = static_cast<std::size_t>(2 * y + 1);
      target_.mass.assign(width, Mass{});
      if (pmf_on()) target_.pmf.assign(width, Pmf{});
      track(static_cast<long>(width * (sizeof(Mass) + (pmf_on() ? sizeof(Pmf) : 0))));
    }
    return target_;
  }

  long row_bytes(const Row& row) const {
    long bytes = static_cast<long>(row.mass.size() * sizeof(Mass) + row.pmf.size() * sizeof(Pmf));
    for (const Pmf& p : row.pmf) bytes += static_cast<long>(p.p.size()) * 8;
    return bytes;
  }

  void track(long bytes) {
    bytes_ += bytes;
    peak_bytes_ = std::max(peak_bytes_, bytes_);
  }

  // The first contact at r0: its direction from the sampler's law, its vertex reached at t = 1.
  void start() {
    const plume::Site r0 = world_.start();
    const auto w = exact_detail::direction_weights(sampler_, r0.x, r0.y);
    Row& row = target_row(r0.y - 1);
    for (int dx = -1; dx <= 1; ++dx) {
      if (!(w[dx + 1] > 0)) continue;
      const auto i = static_cast<std::size_t>(r0.x - dx + r0.y - 1);
      exact_detail::add_delayed(row.mass[i], w[dx + 1], Mass{1.0L, 0.0L, 0.0L}, 1);
      if (pmf_on() && options_.tmax >= 1) {
        Pmf& p = row.pmf[i];
        track(exact_detail::extend(p, 1, 1) * 8);
        p.p[0] += static_cast<double>(w[dx + 1]);
      }
    }
  }

  int store(const Mass& m, Pmf* pmf) {
    int slot = 0;
    if (free_.empty()) {
      slot = static_cast<int>(vertices_.size());
      vertices_.emplace_back();
    } else {
      slot = free_.back();
      free_.pop_back();
    }
    VertexLaw& v = vertices_[static_cast<std::size_t>(slot)];
    v.mass = m;
    v.pending = 0;
    v.pmf_l1 = 0;
    if (pmf != nullptr) {
      v.pmf = std::move(*pmf);
      v.cumulative.assign(v.pmf.p.size() + 1, 0.0);
      for (std::size_t i = 0; i < v.pmf.p.size(); ++i) v.cumulative[i + 1] = v.cumulative[i] + std::abs(v.pmf.p[i]);
      v.pmf_l1 = v.cumulative.back();
      track(static_cast<long>(v.cumulative.size()) * 8);
    }
    return slot;
  }

  void release(int slot) {
    VertexLaw& v = vertices_[static_cast<std::size_t>(slot)];
    track(-static_cast<long>(v.pmf.p.size() + v.cumulative.size()) * 8);
    v.pmf = Pmf{};
    v.cumulative = {};
    free_.push_back(slot);
  }

  // Walks V's path leg by leg: what each leg's contacts send is left for its row's sweep;
  // what survives the whole path is found or missed here.
  void process(plume::Site v, const Mass& m, Pmf* pmf) {
    if (m.m0 < options_.cut) {
      law_.unresolved += m.m0;
      law_.pmf_unresolved += m.m0;
      ++law_.cost.dropped_vertices;
      return;
    }
    ++law_.cost.vertices;
    if (pmf != nullptr) {
      const long before = law_.cost.trimmed_entries;
      law_.pmf_unresolved +=
          exact_detail::trim_tails(*pmf, options_.pmf_trim * m.m0, law_.cost.trimmed_entries);
      track(-(law_.cost.trimmed_entries - before) * 8);
    }
    int slot = -1;
    SweepPathWalker walk(v, strategy_.span);
    long double survival = 1.0L;
    while (const std::optional<PathLeg> leg = walk.next()) {
      ++law_.cost.legs;
      if (leg->y < 1) continue;  // no patch is ever detected in the source's row
      const RowLaw& r = rows_law_[static_cast<std::size_t>(leg->y)];
      const int leg_lo = std::min(leg->x_first, leg->x_last());
      const int leg_hi = std::max(leg->x_first, leg->x_last());
      const long below_floor = overlap(leg_lo, leg_hi, r.possible_lo, r.possible_hi) -
                               overlap(leg_lo, leg_hi, r.lo, r.hi);
      if (below_floor > 0) law_.skipped += m.m0 * survival * options_.hit_floor * below_floor;
      int a = std::max(leg_lo, r.lo);
      int b = std::min(leg_hi, r.hi);
      if (a > b) continue;
      const bool forward = leg->dir >= 0;
      const RowSurvival& q = survival_[static_cast<std::size_t>(leg->y)];
      // Survival after the leg's site x: survival x (the row's products from the leg's
      // first followed site through x).
      const long double base = forward ? q.before[static_cast<std::size_t>(a - r.lo)]
                                       : q.after[static_cast<std::size_t>(b - r.lo + 1)];
      const auto after = [&](int x) {
        return survival *
               (forward ? q.before[static_cast<std::size_t>(x - r.lo + 1)]
                        : q.after[static_cast<std::size_t>(x - r.lo)]) /
               base;
      };
      // The cut: the path ends at the first site after which its mass falls below it
      // (the survival only falls along the leg, so a bisection finds it).
      bool cut_off = false;
      if (m.m0 * after(forward ? b : a) < options_.cut) {
        cut_off = true;
        int lo = a;
        int hi = b;
        if (forward) {  // first x in a .. b with m0 after(x) < cut
          while (lo < hi) {
            const int mid = lo + (hi - lo) / 2;
            if (m.m0 * after(mid) < options_.cut)
              hi = mid;
            else
              lo = mid + 1;
          }
          b = lo;
        } else {  // last x in a .. b (first swept) with m0 after(x) < cut
          while (lo < hi) {
            const int mid = lo + (hi - lo + 1) / 2;
            if (m.m0 * after(mid) < options_.cut)
              lo = mid;
            else
              hi = mid - 1;
          }
          a = lo;
        }
      }
      if (slot < 0) slot = store(m, pmf);
      Leg l;
      l.vertex = slot;
      l.a = a;
      l.b = b;
      l.forward = forward;
      // Sheared time: forward u = t - (x - r.hi), backward u = t + (x - r.lo); t = tau +
      // offset_at(x) + 1.
      l.shift =
          forward ? leg->offset - leg->x_first + 1 + r.hi : leg->offset + leg->x_first + 1 - r.lo;
      l.scale = survival / base;
      if (pmf_on()) window(l, survival - after(forward ? b : a));
      legs_[static_cast<std::size_t>(leg->y)].push_back(l);
      ++vertices_[static_cast<std::size_t>(slot)].pending;
      law_.cost.contact_sites += b - a + 1;
      survival = after(forward ? b : a);
      if (cut_off) {
        law_.unresolved += m.m0 * survival;
        law_.pmf_unresolved += m.m0 * survival;
        return;
      }
    }
    if (walk.end() == PathEnd::source) {
      exact_detail::add_delayed(found_, survival, m, walk.source_offset());
      if (pmf_on()) {
        const Pmf& f = slot >= 0 ? vertices_[static_cast<std::size_t>(slot)].pmf : *pmf;
        for (std::size_t j = 0; j < f.p.size(); ++j) {
          const long t = f.lo + static_cast<long>(j) + walk.source_offset();
          if (t > options_.tmax) break;
          found_pmf_[static_cast<std::size_t>(t)] += static_cast<double>(survival) * f.p[j];
        }
      }
    } else {
      law_.missed += m.m0 * survival;
    }
  }

  // The entries of the vertex's pmf that leg l carries: its contacts pass on the fraction
  // `contact` of every entry, and the longest head and the longest tail whose parts so
  // passed on are each below the cut are left out (counted in pmf_unresolved), as the cut
  // drops any other piece: a leg far along its path carries only the body of the pmf.
  void window(Leg& l, long double contact) {
    const VertexLaw& v = vertices_[static_cast<std::size_t>(l.vertex)];
    const auto n = static_cast<long>(v.pmf.p.size());
    l.first = 0;
    l.last = n - 1;
    if (n == 0 || !(options_.cut > 0)) return;
    const std::vector<double>& c = v.cumulative;
    const long double total = c[static_cast<std::size_t>(n)];
    if (contact * total < options_.cut) {
      law_.pmf_unresolved += contact * total;
      l.last = -1;
      return;
    }
    // head: the largest i with contact c[i] <= cut; tail: the smallest j with contact (total - c[j]) <= cut.
    const double head = static_cast<double>(options_.cut / contact);
    const double tail = static_cast<double>(total - options_.cut / contact);
    const auto i = std::upper_bound(c.begin(), c.end(), head) - c.begin() - 1;
    const auto j = std::lower_bound(c.begin(), c.end(), tail) - c.begin();
    l.first = std::max<long>(i, 0);
    l.last = std::min<long>(j, n) - 1;
    if (l.first > l.last) {  // cannot happen while contact x total >= cut, kept for safety
      law_.pmf_unresolved += contact * total;
      l.last = -1;
      return;
    }
    law_.pmf_unresolved += contact * (c[static_cast<std::size_t>(l.first)] + total - c[static_cast<std::size_t>(l.last + 1)]);
  }

  static long overlap(int a_lo, int a_hi, int b_lo, int b_hi) {
    const int lo = std::max(a_lo, b_lo);
    const int hi = std::min(a_hi, b_hi);
    return hi >= lo ? hi - lo + 1 : 0;
  }

  // The contacts of every leg in row y, sent to the vertices of row y - 1.
  void sweep(int y) {
    std::vector<Leg>& legs = legs_[static_cast<std::size_t>(y)];
    if (legs.empty()) return;
    sweep_direction(y, legs, true);
    sweep_direction(y, legs, false);
    for (const Leg& l : legs) {
      if (--vertices_[static_cast<std::size_t>(l.vertex)].pending == 0) release(l.vertex);
    }
    std::vector<Leg>().swap(legs);
  }

  // The legs of row y swept in one direction: first their moments (scalars, every leg),
  // which also say at which sites a pmf deposit is worth making (what each would carry
  // is at most its weight times the open legs' mass; below the cut it is dropped and
  // counted, as the cut drops any piece); then the pmf of only the legs that reach such a
  // site, opened at the first of them and closed after the last.
  void sweep_direction(int y, const std::vector<Leg>& legs, bool forward) {
    const RowLaw& r = rows_law_[static_cast<std::size_t>(y)];
    const RowSurvival& q = survival_[static_cast<std::size_t>(y)];
    const int n = static_cast<int>(r.sites.size());
    // Legs by the site where the sweep meets them first and the one past which it leaves them.
    std::vector<std::vector<int>> opens(static_cast<std::size_t>(n));
    std::vector<std::vector<int>> closes(static_cast<std::size_t>(n));
    int first = n;
    int last = -1;
    long events = 0;
    long double mass_through = 0;  // sum over legs of scale x m0
    for (std::size_t j = 0; j < legs.size(); ++j) {
      const Leg& l = legs[j];
      if (l.forward != forward) continue;
      const int open = (forward ? l.a : l.b) - r.lo;
      const int close = (forward ? l.b : l.a) - r.lo;
      opens[static_cast<std::size_t>(open)].push_back(static_cast<int>(j));
      closes[static_cast<std::size_t>(close)].push_back(static_cast<int>(j));
      first = std::min(first, std::min(open, close));
      last = std::max(last, std::max(open, close));
      events += 2;
      mass_through += l.scale * vertices_[static_cast<std::size_t>(l.vertex)].mass.m0;
    }
    if (last < 0) return;
    // wanted[i]: bit dx + 1 when site i's deposit to x - dx carries its pmf.
    std::vector<unsigned char> wanted(pmf_on() ? static_cast<std::size_t>(n) : 0, 0);
    Mass running;  // the open legs' moments on the sheared time
    int open = 0;
    long double hits = 0;
    Row& targets = target_row(y - 1);
    const int step = forward ? 1 : -1;
    const int from = forward ? first : last;
    const int to = forward ? last : first;
    for (int i = from; forward ? i <= to : i >= to; i += step) {
      for (const int j : opens[static_cast<std::size_t>(i)]) {
        add_moments(running, legs[static_cast<std::size_t>(j)], 1.0L);
        ++open;
      }
      if (open > 0) {
        const int x = r.lo + i;
        const double h = r.sites[static_cast<std::size_t>(i)].h;
        const long double q_x =
            forward ? q.before[static_cast<std::size_t>(i)] : q.after[static_cast<std::size_t>(i + 1)];
        // Target arrival t = u - d.
        const long double d = forward ? r.hi - x : x - r.lo;
        const Mass at{running.m0, running.m1 - d * running.m0, running.m2 - 2 * d * running.m1 + d * d * running.m0};
        for (int dx = -1; dx <= 1; ++dx) {
          const double w = r.sites[static_cast<std::size_t>(i)].w[static_cast<std::size_t>(dx + 1)];
          if (!(w > 0)) continue;
          const long double weight = q_x * h * w;
          Mass& m = targets.mass[static_cast<std::size_t>(x - dx + y - 1)];
          m.m0 += weight * at.m0;
          m.m1 += weight * at.m1;
          m.m2 += weight * at.m2;
          if (!pmf_on()) continue;
          if (weight * running.m0 < options_.cut) {
            law_.pmf_unresolved += weight * running.m0;
          } else {
            wanted[static_cast<std::size_t>(i)] |= static_cast<unsigned char>(1u << (dx + 1));
          }
        }
        hits += h;
      }
      for (const int j : closes[static_cast<std::size_t>(i)]) {
        add_moments(running, legs[static_cast<std::size_t>(j)], -1.0L);
        --open;
      }
      if (open == 0) running = Mass{};  // what the removals leave is rounding
    }
    mass_rounding_ += rounding_gamma<long double>(events + 3) * 2 * mass_through * hits;
    if (pmf_on()) sweep_pmf(y, legs, forward, wanted, from, to);
  }

  // The pmf part of sweep_direction, over the sites `wanted` marks.
  void sweep_pmf(int y, const std::vector<Leg>& legs, bool forward, const std::vector<unsigned char>& wanted, int from,
                 int to) {
    const RowLaw& r = rows_law_[static_cast<std::size_t>(y)];
    const RowSurvival& q = survival_[static_cast<std::size_t>(y)];
    const int n = static_cast<int>(r.sites.size());
    const int step = forward ? 1 : -1;
    // The next wanted site at or after each site in sweep order, and the last at or before it.
    std::vector<int> next(static_cast<std::size_t>(n) + 2, -1);
    std::vector<int> previous(static_cast<std::size_t>(n) + 2, -1);
    {
      int seen = -1;
      for (int i = to; forward ? i >= from : i <= from; i -= step) {
        if (wanted[static_cast<std::size_t>(i)] != 0) seen = i;
        next[static_cast<std::size_t>(i)] = seen;
      }
      seen = -1;
      for (int i = from; forward ? i <= to : i >= to; i += step) {
        if (wanted[static_cast<std::size_t>(i)] != 0) seen = i;
        previous[static_cast<std::size_t>(i)] = seen;
      }
    }
    std::vector<std::vector<int>> opens(static_cast<std::size_t>(n));
    std::vector<std::vector<int>> closes(static_cast<std::size_t>(n));
    long u_lo = std::numeric_limits<long>::max();
    long u_hi = std::numeric_limits<long>::min();
    // Sheared times past this reach the row below only after tmax.
    const long u_cap = options_.tmax + (r.hi - r.lo);
    long events = 0;
    long double pmf_through = 0;  // sum over the legs carried of scale x |f|_1
    for (std::size_t j = 0; j < legs.size(); ++j) {
      const Leg& l = legs[j];
      if (l.forward != forward || l.first > l.last) continue;
      const int enter = (forward ? l.a : l.b) - r.lo;
      const int leave = (forward ? l.b : l.a) - r.lo;
      const int open = next[static_cast<std::size_t>(enter)];
      const int close = previous[static_cast<std::size_t>(leave)];
      if (open < 0 || close < 0 || (forward ? open > close : open < close)) continue;
      const VertexLaw& v = vertices_[static_cast<std::size_t>(l.vertex)];
      const long lo = v.pmf.lo + l.first + l.shift;
      const long hi = std::min(v.pmf.lo + l.last + l.shift, u_cap);
      if (lo > hi) continue;
      opens[static_cast<std::size_t>(open)].push_back(static_cast<int>(j));
      closes[static_cast<std::size_t>(close)].push_back(static_cast<int>(j));
      u_lo = std::min(u_lo, lo);
      u_hi = std::max(u_hi, hi);
      events += 2;
      pmf_through += l.scale * v.pmf_l1;
    }
    if (u_lo > u_hi) return;
    std::vector<double> sum(static_cast<std::size_t>(u_hi - u_lo + 1), 0.0);  // u = u_lo ..
    track(static_cast<long>(sum.size()) * 8);
    std::multiset<long> open_lo;
    std::multiset<long> open_hi;
    long double hits = 0;
    Row& targets = target_row(y - 1);
    for (int i = from; forward ? i <= to : i >= to; i += step) {
      const auto site = static_cast<std::size_t>(i);
      if (wanted[site] == 0) continue;
      for (const int j : opens[site]) open_vector(sum, u_lo, u_cap, legs[static_cast<std::size_t>(j)], open_lo, open_hi, 1.0);
      if (!open_lo.empty()) {
        const int x = r.lo + i;
        const double h = r.sites[site].h;
        hits += h;
        const long double q_x = forward ? q.before[site] : q.after[site + 1];
        const long d = forward ? r.hi - x : x - r.lo;
        for (int dx = -1; dx <= 1; ++dx) {
          if ((wanted[site] & (1u << (dx + 1))) == 0) continue;
          const double weight = static_cast<double>(q_x * h * r.sites[site].w[static_cast<std::size_t>(dx + 1)]);
          deposit(targets.pmf[static_cast<std::size_t>(x - dx + y - 1)], sum, u_lo, *open_lo.begin(),
                  *open_hi.rbegin(), d, weight);
        }
      }
      for (const int j : closes[site]) open_vector(sum, u_lo, u_cap, legs[static_cast<std::size_t>(j)], open_lo, open_hi, -1.0);
    }
    pmf_rounding_ += rounding_gamma<double>(events) * 2 * pmf_through * hits;
    track(-static_cast<long>(sum.size()) * 8);
  }

  // Adds (sign +1) or removes (-1) a leg's moments on the sheared time: scale x (its
  // vertex's mass delayed by the leg's shift), computed here rather than kept per leg.
  void add_moments(Mass& to, const Leg& l, long double sign) const {
    Mass m;
    exact_detail::add_delayed(m, sign * l.scale, vertices_[static_cast<std::size_t>(l.vertex)].mass, l.shift);
    to.m0 += m.m0;
    to.m1 += m.m1;
    to.m2 += m.m2;
  }

  // Adds (sign +1) or removes (-1) a leg's vector scale f(u - shift) to the running sum,
  // keeping the span of the open vectors; entries left outside it are reset to zero.
  void open_vector(std::vector<double>& sum, long u_lo, long u_cap, const Leg& l,
                   std::multiset<long>& open_lo, std::multiset<long>& open_hi, double sign) {
    const VertexLaw& v = vertices_[static_cast<std::size_t>(l.vertex)];
    if (l.first > l.last) return;
    const long lo = v.pmf.lo + l.first + l.shift;
    const long hi = std::min(v.pmf.lo + l.last + l.shift, u_cap);
    if (lo > hi) return;
    const double w = sign * static_cast<double>(l.scale);
    double* out = sum.data() + (lo - u_lo);
    const double* in = v.pmf.p.data() + l.first;
    const long count = hi - lo + 1;
    for (long k = 0; k < count; ++k) out[k] += w * in[k];
    if (sign > 0) {
      open_lo.insert(lo);
      open_hi.insert(hi);
      return;
    }
    const long before_lo = *open_lo.begin();
    const long before_hi = *open_hi.rbegin();
    open_lo.erase(open_lo.find(lo));
    open_hi.erase(open_hi.find(hi));
    const long now_lo = open_lo.empty() ? before_hi + 1 : *open_lo.begin();
    const long now_hi = open_hi.empty() ? before_hi : *open_hi.rbegin();
    for (long u = before_lo; u < std::min(now_lo, before_hi + 1); ++u)
      sum[static_cast<std::size_t>(u - u_lo)] = 0.0;
    for (long u = std::max(now_hi + 1, now_lo); u <= before_hi; ++u)
      sum[static_cast<std::size_t>(u - u_lo)] = 0.0;
  }

  // to(u - d) += weight x sum(u) for the open span lo .. hi, up to tmax.
  void deposit(Pmf& to, const std::vector<double>& sum, long u_lo, long lo, long hi, long d,
               double weight) {
    const long first = lo - d;
    const long last = std::min(hi - d, options_.tmax);
    if (first > last) return;
    track(exact_detail::extend(to, first, last) * 8);
    double* out = to.p.data() + (first - to.lo);
    const double* in = sum.data() + (lo - u_lo);
    const long count = last - first + 1;
    for (long k = 0; k < count; ++k) out[k] += weight * in[k];
  }

  const ExactStrategy& strategy_;
  const plume::LatticeWorld& world_;
  const plume::ExactSampler& sampler_;
  ExactOptions options_;
  std::vector<RowLaw> rows_law_;
  std::vector<RowSurvival> survival_;
  std::vector<std::vector<Leg>> legs_;  // by contact row
  std::vector<VertexLaw> vertices_;
  std::vector<int> free_;
  Row target_;
  Mass found_;
  std::vector<double> found_pmf_;
  ExactLaw law_;
  long double pmf_rounding_ = 0;
  long double mass_rounding_ = 0;
  long bytes_ = 0;
  long peak_bytes_ = 0;
};

}  // namespace

ExactLaw sweep_law_by_rows(const ExactStrategy& strategy, const plume::LatticeWorld& world,
                           const ExactOptions& options) {
  return RowSweep(strategy, world, options).run();
}

}  // namespace olfsearch::eval
