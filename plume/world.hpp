#pragma once
// A world: where the source is, what the searcher senses, and how moves act. The
// episode loop (eval/) and the conformance tests see worlds only through this interface,
// so the paper's lattice plume and the isotropic Poisson-hit benchmark are two
// implementations of it, not two code paths.
//
// A world is immutable after construction and shared by the threads of a run; every
// random draw comes from the Rng handed in, so a world is deterministic given its stream.

#include <memory>
#include <optional>
#include <span>
#include <string>

#include "plume/move.hpp"
#include "plume/observation.hpp"
#include "plume/random.hpp"
#include "plume/site.hpp"

namespace olfsearch::plume {

// The state at t = 0: where the source is (hidden from the searcher), where the searcher
// stands, and the contact it has just made there.
struct Start {
  Site source;
  Site searcher;
  Observation contact;
};

// The transport of odor by a world's mean flow, in cells and steps: the eddy diffusivity
// D (cells^2 per step) and the mean wind speed V (cells per step). Policies that scale their
// moves by the plume's width, sqrt(D y / V) at a distance y downwind of the source, read it
// here. The lattice has D = (pL + pR) / 2 and V = 1 (one row per step).
struct Transport {
  double diffusivity = 0.0;
  double wind_speed = 0.0;
  // D / V in cells: the plume's squared half-width grows by 2 D / V per cell downwind.
  double diffusion_length() const { return diffusivity / wind_speed; }
};

class World {
 public:
  virtual ~World() = default;

  virtual std::string name() const = 0;
  virtual int dimensions() const = 0;

  // The mean wind: the unit offset along which odor is carried (downwind), or none for a
  // world without a mean flow (the isotropic benchmark). Policies that steer by the wind
  // (cone, pruned, counterturning, cast-and-surge) read it here and refuse a world
  // without one. The lattice's wind blows toward +y.
  virtual std::optional<Offset> wind() const { return std::nullopt; }
  // The mean flow's transport parameters, for a world with a wind (none otherwise).
  virtual std::optional<Transport> transport() const { return std::nullopt; }

  // The moves the searcher may choose from, in the world's fixed tie-break order.
  virtual std::span<const Move> moves() const = 0;
  // Where `m` leads from `from`. The lattice adds the step; a bounded world keeps the
  // searcher in place when the step would leave it.
  virtual Site apply(Site from, Move m) const = 0;

  // Draws the hidden source, the start and the first contact.
  virtual Start first_contact(Rng& rng) const = 0;
  // Draws what the searcher senses at `searcher` when the source is at `source` (the
  // searcher is not on the source: that ends the episode before any observation).
  virtual Observation observe(Site source, Site searcher, Rng& rng) const = 0;

  // Whether a searcher at `from` can still reach `source` under the move rules. The
  // lattice searcher never moves downwind, so once it is upwind of the source's row the
  // source is stranded for good and the episode can end at once with that status.
  virtual bool can_reach(Site /*source*/, Site /*from*/) const { return true; }

  // The least number of moves from `from` to `to` when `to` can be reached (planners
  // weigh distance with it). The default counts unit steps along one axis at a time
  // (Manhattan); the lattice allows diagonal steps upwind.
  virtual long min_steps(Site from, Site to) const { return (to - from).manhattan(); }

  // min_steps from `from` to every site of row (y, z) at once, as max(|x - from.x| + a, b):
  // what a planner sums over a row without a call per site. Every world's distance has
  // this form along a row (Manhattan: a = |dy| + |dz|, b = 0; the lattice's diagonal
  // steps: a = 0, b = dy); a world that overrides min_steps overrides this to match
  // (tested site by site against min_steps).
  struct RowSteps {
    long a = 0;
    long b = 0;
    long at(long dx) const {
      const long d = (dx < 0 ? -dx : dx) + a;
      return d > b ? d : b;
    }
  };
  virtual RowSteps min_steps_along_row(Site from, int y, int z) const {
    const long dy = y > from.y ? y - from.y : from.y - y;
    const long dz = z > from.z ? z - from.z : from.z - z;
    return {dy + dz, 0};
  }
};

}  // namespace olfsearch::plume
