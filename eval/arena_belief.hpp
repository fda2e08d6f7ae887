// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The belief of the worlds whose plume has a state (the filament plume, recorded movies):
// the searcher is assumed to know the arena the source lies in, so the prior after the
// first contact is uniform over the arena's cells but the searcher's, times the
// likelihood of that contact. The likelihood is a model of a plume that is not one
// (DESIGN §8): a table measured from the world (inference/measured_likelihood.hpp) or
// the isotropic Poisson formula with set L and I (plume/isotropic_model.hpp), which is
// wrong on purpose (no wind, no intermittency), or the windy Poisson formula with set D,
// V, R (eval/windy_formula.hpp), also wrong on purpose (a steady plume, no filaments).
// All forget the plume's time correlations; describe() names the one used.

#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "eval/scenario.hpp"
#include "eval/windy_formula.hpp"
#include "inference/likelihood.hpp"
#include "inference/posterior.hpp"

namespace olfsearch::eval {

// Which likelihood the posterior uses, as values.
struct BeliefChoice {
  // A measured table's file; empty: the windy formula when set, else the isotropic one.
  std::string table;
  double isotropic_lambda = 20.0;    // L, cells
  double isotropic_intensity = 1.0;  // I
  std::optional<WindyFormula> windy;

  bool measured() const { return !table.empty(); }
  // "measured table FILE", "isotropic formula L .., I .." or WindyFormula::name().
  std::string name() const;
  // Writes "likelihood", and "table", "isotropic_lambda" and "isotropic_intensity", or
  // "windy" (WindyFormula::to_json()).
  void write(nlohmann::json& config) const;
  // Throws std::invalid_argument for missing or mistyped keys.
  static BeliefChoice read(const nlohmann::json& config);
};

// The likelihood of `choice` for a world with `hit_levels` outcomes over `arena`: the
// table read from its file (its hit levels must match), the isotropic formula with a
// grid as large as the arena, or the windy formula (resolved, on the world's `frame`)
// over every offset between two cells of the arena. Throws std::invalid_argument for a
// missing or malformed table, a mismatch, or a windy formula without a frame.
std::shared_ptr<const inference::Likelihood> arena_likelihood(const BeliefChoice& choice,
                                                              const inference::SiteBox& arena, int hit_levels,
                                                              const std::optional<WindyFrame>& frame = std::nullopt);

// The prior described above; throws as arena_likelihood() does.
std::shared_ptr<const BeliefFactory> make_arena_belief(const BeliefChoice& choice, const inference::SiteBox& arena,
                                                       int hit_levels,
                                                       const std::optional<WindyFrame>& frame = std::nullopt);

}  // namespace olfsearch::eval
