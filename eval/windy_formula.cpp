// SPDX-License-Identifier: BSD-3-Clause
#include "eval/windy_formula.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "inference/windy_likelihood.hpp"

namespace olfsearch::eval {

namespace {

double positive(const std::optional<double>& v, const char* what) {
  if (!v) throw std::invalid_argument(std::string("the windy formula's ") + what + " is not set");
  if (!(*v > 0.0) || !std::isfinite(*v)) {
    throw std::invalid_argument(std::string("the windy formula's ") + what + " must be positive and finite, got " +
                                std::to_string(*v));
  }
  return *v;
}

std::optional<double> optional_number(const nlohmann::json& json, const char* key) {
  if (!json.contains(key)) return std::nullopt;
  return json.at(key).get<double>();
}

}  // namespace

bool WindyFormula::resolved() const { return diffusivity && wind_speed && emission && lifetime && agent_size; }

void WindyFormula::resolve(const WindyDefaults& defaults) {
  const WindyValues& d = defaults.values;
  if (!diffusivity) diffusivity = d.diffusivity;
  if (!wind_speed) wind_speed = d.wind_speed;
  if (!emission) emission = d.emission;
  if (!lifetime) lifetime = d.lifetime;
  if (!agent_size) agent_size = d.agent_size;
}

WindyValues WindyFormula::used() const {
  factors.validate();
  WindyValues v;
  v.diffusivity = positive(diffusivity, "diffusivity D (--windy-d, m^2/s)") * factors.diffusivity;
  v.wind_speed = positive(wind_speed, "wind speed V (--windy-v, m/s)") * factors.wind_speed;
  v.emission = positive(emission, "emission rate R (--windy-r, per s)") * factors.emission;
  v.lifetime = positive(lifetime, "lifetime tau (--windy-lifetime, s)");
  v.agent_size = positive(agent_size, "searcher size a (--windy-size, m)");
  return v;
}

plume::WindyParams WindyFormula::params(const WindyFrame& frame, int hit_levels) const {
  const WindyValues v = used();
  if (!(frame.cell > 0.0) || !(frame.step > 0.0)) {
    throw std::invalid_argument("the windy formula needs the world's cell and step");
  }
  plume::WindyParams p;
  p.kernel = kernel;
  p.v_bar = v.wind_speed * frame.cell / v.diffusivity;
  p.tau_bar = v.wind_speed * v.wind_speed * v.lifetime / v.diffusivity;
  p.dx_over_a = frame.cell / v.agent_size;
  p.r_bar = kernel == plume::WindyKernel::two_d ? v.emission * frame.step
                                                : v.emission * v.agent_size * frame.step / frame.cell;
  p.hit_levels = hit_levels;
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("the " + name() + ": " + e.what());
  }
  return p;
}

std::string WindyFormula::name() const {
  std::ostringstream os;
  const auto show = [&os](const char* symbol, const std::optional<double>& v, const char* unit) {
    os << ' ' << symbol << ' ';
    if (v) {
      os << *v;
    } else {
      os << "(world's)";
    }
    os << unit;
  };
  os << "windy formula";
  show("D", diffusivity, " m^2/s,");
  show("V", wind_speed, " m/s,");
  show("R", emission, " /s,");
  show("tau", lifetime, " s,");
  show("a", agent_size, " m");
  os << " (" << plume::to_string(kernel) << " kernel)";
  if (!factors.exact()) {
    os << ", model factors D x " << factors.diffusivity << ", V x " << factors.wind_speed << ", R x "
       << factors.emission;
  }
  return os.str();
}

nlohmann::json WindyFormula::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  if (diffusivity) out["D"] = *diffusivity;
  if (wind_speed) out["V"] = *wind_speed;
  if (emission) out["R"] = *emission;
  if (lifetime) out["lifetime"] = *lifetime;
  if (agent_size) out["agent_size"] = *agent_size;
  out["kernel"] = plume::to_string(kernel);
  if (!factors.exact()) {
    out["factors"] = {{"D", factors.diffusivity}, {"V", factors.wind_speed}, {"R", factors.emission}};
  }
  return out;
}

WindyFormula WindyFormula::from_json(const nlohmann::json& json) {
  WindyFormula f;
  try {
    f.diffusivity = optional_number(json, "D");
    f.wind_speed = optional_number(json, "V");
    f.emission = optional_number(json, "R");
    f.lifetime = optional_number(json, "lifetime");
    f.agent_size = optional_number(json, "agent_size");
    f.kernel = plume::parse_windy_kernel(json.at("kernel").get<std::string>());
    if (json.contains("factors")) {
      const nlohmann::json& m = json.at("factors");
      f.factors = {m.at("D").get<double>(), m.at("V").get<double>(), m.at("R").get<double>()};
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("scenario config: the windy formula's keys: ") + e.what());
  }
  f.factors.validate();
  return f;
}

std::shared_ptr<const inference::Likelihood> windy_formula_likelihood(const WindyFormula& formula,
                                                                      const WindyFrame& frame,
                                                                      const inference::OffsetBox& box,
                                                                      int hit_levels) {
  return inference::make_windy_likelihood(formula.params(frame, hit_levels), box, frame.downwind, formula.name());
}

}  // namespace olfsearch::eval
