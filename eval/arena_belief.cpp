// SPDX-License-Identifier: BSD-3-Clause
#include "eval/arena_belief.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "inference/isotropic_likelihood.hpp"
#include "inference/measured_likelihood.hpp"
#include "plume/isotropic_model.hpp"
#include "inference/posterior.hpp"

namespace olfsearch::eval {

namespace {

class ArenaBelief final : public BeliefFactory {
 public:
  ArenaBelief(std::shared_ptr<const inference::Likelihood> likelihood, inference::SiteBox arena, std::string name)
      : likelihood_(std::move(likelihood)), arena_(arena), name_(std::move(name)) {}

  inference::Posterior prior(const plume::Start& start) const override {
    inference::Posterior posterior(likelihood_, arena_);
    posterior.update(start.searcher, start.contact);
    return posterior;
  }

  std::string describe() const override {
    return name_ + " (knowingly wrong about time correlations), prior uniform over the arena times the contact";
  }

 private:
  std::shared_ptr<const inference::Likelihood> likelihood_;
  inference::SiteBox arena_;
  std::string name_;
};

}  // namespace

std::string BeliefChoice::name() const {
  if (measured()) return "measured table " + table;
  if (windy) return windy->name();
  std::ostringstream os;
  os << "isotropic formula L " << isotropic_lambda << ", I " << isotropic_intensity;
  return os.str();
}

void BeliefChoice::write(nlohmann::json& config) const {
  if (measured()) {
    config["likelihood"] = "measured";
    config["table"] = table;
  } else if (windy) {
    config["likelihood"] = "windy";
    config["windy"] = windy->to_json();
  } else {
    config["likelihood"] = "isotropic";
    config["isotropic_lambda"] = isotropic_lambda;
    config["isotropic_intensity"] = isotropic_intensity;
  }
}

BeliefChoice BeliefChoice::read(const nlohmann::json& config) {
  BeliefChoice c;
  try {
    const std::string kind = config.at("likelihood").get<std::string>();
    if (kind == "measured") {
      c.table = config.at("table").get<std::string>();
      if (c.table.empty()) throw std::invalid_argument("a measured likelihood needs its table's file");
    } else if (kind == "isotropic") {
      c.isotropic_lambda = config.at("isotropic_lambda").get<double>();
      c.isotropic_intensity = config.at("isotropic_intensity").get<double>();
    } else if (kind == "windy") {
      c.windy = WindyFormula::from_json(config.at("windy"));
    } else {
      throw std::invalid_argument("unknown likelihood '" + kind + "': measured, isotropic or windy");
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("scenario config: the likelihood's keys: ") + e.what());
  }
  return c;
}

std::shared_ptr<const inference::Likelihood> arena_likelihood(const BeliefChoice& choice,
                                                              const inference::SiteBox& arena, int hit_levels,
                                                              const std::optional<WindyFrame>& frame) {
  if (choice.measured()) {
    const inference::LikelihoodTable table = inference::read_likelihood_table(choice.table);
    if (table.hit_levels != hit_levels) {
      throw std::invalid_argument("the likelihood table '" + choice.table + "' has " +
                                  std::to_string(table.hit_levels) + " hit levels, the world " +
                                  std::to_string(hit_levels));
    }
    return inference::measured_likelihood(table, choice.name());
  }
  if (choice.windy) {
    if (!frame) throw std::invalid_argument("the windy formula needs the world's cell, step and wind");
    // Every offset e = source - searcher between two cells of the arena.
    const inference::OffsetBox box{arena.lo - arena.hi, arena.hi - arena.lo};
    return windy_formula_likelihood(*choice.windy, *frame, box, hit_levels);
  }
  plume::IsotropicParams p;
  p.dims = 2;
  p.lambda = choice.isotropic_lambda;
  p.intensity = choice.isotropic_intensity;
  p.hit_levels = hit_levels;
  // Tables over every offset between two cells of the arena.
  const int side = std::max(arena.width(), arena.rows());
  p.grid_size = side % 2 == 1 ? side : side + 1;
  return inference::make_isotropic_likelihood(p);
}

std::shared_ptr<const BeliefFactory> make_arena_belief(const BeliefChoice& choice, const inference::SiteBox& arena,
                                                       int hit_levels, const std::optional<WindyFrame>& frame) {
  return std::make_shared<const ArenaBelief>(arena_likelihood(choice, arena, hit_levels, frame), arena,
                                             choice.name());
}

}  // namespace olfsearch::eval
