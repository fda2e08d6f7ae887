// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The windy Poisson-hit formula (plume/windy_model.hpp) as the likelihood of a world whose
// truth is not that model (the filament plume, recorded movies): wrong on purpose. The
// user sets its physical parameters; each one left unset takes the world's own value
// where the world declares one (WindyDefaults), and the model factors (ModelFactors)
// multiply D, V and R after that, so that a robustness study sets "D wrong by 2" without
// knowing the world's D.
//
// In cells of dx metres and steps of dt seconds the formula's dimensionless parameters are
// V_bar = V dx / D, tau_bar = V^2 tau / D, dx / a, and R_bar = R dt (the 2d kernel: a
// planar world, as these are) or R a dt / dx (the 3d kernel). Its outcomes are the hit
// counts 0 .. H - 1 of the world (H its hit levels), the capped Poisson law of the
// formula's mean: with H = 2, "no detection" has probability exp(-mu) and "detection"
// 1 - exp(-mu).

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "eval/windy_scenario.hpp"
#include "inference/likelihood.hpp"
#include "plume/site.hpp"
#include "plume/windy_model.hpp"

namespace olfsearch::eval {

// The formula's physical parameters, each in SI units.
struct WindyValues {
  double diffusivity = 0.0;  // D, m^2/s
  double wind_speed = 0.0;   // V, m/s
  double emission = 0.0;     // R, per s
  double lifetime = 0.0;     // tau, s
  double agent_size = 0.0;   // a, m
};

// A world's own values, and where each comes from (for reports and docs).
struct WindyDefaults {
  WindyValues values;
  std::string origin;  // e.g. "D, V declared by the filament world; R its release rate; ..."
};

// The grid and clock of a world: what turns SI units into cells and steps.
struct WindyFrame {
  double cell = 0.0;  // dx, m
  double step = 0.0;  // dt, s
  plume::Offset downwind{0, 1, 0};
};

// The user's choice: unset values take the world's.
struct WindyFormula {
  std::optional<double> diffusivity;
  std::optional<double> wind_speed;
  std::optional<double> emission;
  std::optional<double> lifetime;
  std::optional<double> agent_size;
  plume::WindyKernel kernel = plume::WindyKernel::two_d;
  ModelFactors factors;

  // Whether every value is set (after resolve()).
  bool resolved() const;
  // Fills the unset values from `defaults`; the factors stay apart.
  void resolve(const WindyDefaults& defaults);
  // The values the likelihood uses: the set ones times the factors. Throws
  // std::invalid_argument when a value is unset, not positive and finite, or a factor is
  // out of range.
  WindyValues used() const;
  // The formula's parameters on `frame`'s grid (hit levels H); throws std::invalid_argument
  // as used() does and when they are not a valid windy model (the 2d kernel needs a < lambda).
  plume::WindyParams params(const WindyFrame& frame, int hit_levels) const;
  // "windy formula D 0.185 m^2/s, V 1 m/s, R 10 /s, tau 20 s, a 0.025 m (2d kernel)"
  // and the factors when not all 1.
  std::string name() const;

  // {"D", "V", "R", "lifetime", "agent_size", "kernel"} (the set ones) and "factors"
  // {"D", "V", "R"} when not all 1.
  nlohmann::json to_json() const;
  // The inverse; throws std::invalid_argument for mistyped keys or bad values.
  static WindyFormula from_json(const nlohmann::json& json);
};

// The likelihood over `box` for a world of `hit_levels` outcomes on `frame` (resolved
// formula); throws as WindyFormula::params() does.
std::shared_ptr<const inference::Likelihood> windy_formula_likelihood(const WindyFormula& formula,
                                                                      const WindyFrame& frame,
                                                                      const inference::OffsetBox& box,
                                                                      int hit_levels);

}  // namespace olfsearch::eval
