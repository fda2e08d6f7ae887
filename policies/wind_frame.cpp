// SPDX-License-Identifier: BSD-3-Clause
#include "policies/wind_frame.hpp"
#include "plume/world.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace olfsearch::policies {

namespace {

long dot(plume::Offset a, plume::Offset b) {
  return static_cast<long>(a.x) * b.x + static_cast<long>(a.y) * b.y + static_cast<long>(a.z) * b.z;
}

}  // namespace

long WindFrame::upwind_distance(plume::Site origin, plume::Site at) const { return dot(origin - at, downwind); }

long WindFrame::crosswind_offset(plume::Site origin, plume::Site at) const { return dot(at - origin, crosswind); }

WindFrame require_wind(const plume::World* world, std::string_view policy) {
  const std::string who = "policy '" + std::string(policy) + "'";
  if (world == nullptr) throw std::invalid_argument(who + " was started without a world");
  const auto wind = world->wind();
  const auto transport = world->transport();
  if (!wind) {
    throw std::invalid_argument(who + " steers by the mean wind, which world '" + world->name() + "' does not have");
  }
  if (!transport) {
    throw std::invalid_argument(who + " scales its sweeps by the plume's transport (D, V), which world '" +
                                world->name() + "' does not declare");
  }
  const plume::Offset w = *wind;
  if (w.z != 0 || std::abs(w.x) + std::abs(w.y) != 1) {
    throw std::invalid_argument(who + " needs a wind along x or y, world '" + world->name() + "' has " +
                                plume::to_string(w));
  }
  if (!(transport->diffusivity > 0.0) || !(transport->wind_speed > 0.0)) {
    throw std::invalid_argument(who + " needs a positive diffusivity and wind speed in world '" + world->name() + "'");
  }
  WindFrame frame;
  frame.downwind = w;
  frame.crosswind = {w.y, -w.x, 0};
  const auto moves = world->moves();
  const auto find = [&](plume::Offset step, const char* what) {
    const auto it = std::find_if(moves.begin(), moves.end(), [&](plume::Move m) { return m.offset() == step; });
    if (it == moves.end()) {
      throw std::invalid_argument(who + " needs a move " + what + " in world '" + world->name() + "'");
    }
    return *it;
  };
  frame.upwind = find(-w, "upwind");
  frame.toward_plus = find(frame.crosswind, "crosswind");
  frame.toward_minus = find(-frame.crosswind, "crosswind");
  frame.diffusion_length = transport->diffusion_length();
  return frame;
}

}  // namespace olfsearch::policies
