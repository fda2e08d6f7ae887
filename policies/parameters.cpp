// SPDX-License-Identifier: BSD-3-Clause
#include "policies/parameters.hpp"

#include "plume/numbers.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace olfsearch::policies {

namespace {

// So that messages show what was given.
std::string show(double v) { return plume::shortest(v); }

std::string declared_names(const std::vector<ParameterSpec>& specs) {
  if (specs.empty()) return "it declares none";
  std::string names = "declared: ";
  for (std::size_t i = 0; i < specs.size(); ++i) names += (i == 0 ? "" : ", ") + specs[i].name;
  return names;
}

}  // namespace

void ParameterSet::declare(ParameterSpec spec) {
  if (spec.name.empty()) throw std::logic_error("a parameter needs a name");
  if (has(spec.name)) throw std::logic_error("parameter '" + spec.name + "' is declared twice");
  if (!(spec.lower <= spec.upper)) {
    throw std::logic_error("parameter '" + spec.name + "' has bounds [" + show(spec.lower) + ", " +
                           show(spec.upper) + "] that hold no value");
  }
  if (!(spec.default_value >= spec.lower && spec.default_value <= spec.upper)) {
    throw std::logic_error("parameter '" + spec.name + "' has default " + show(spec.default_value) +
                           " outside its bounds [" + show(spec.lower) + ", " + show(spec.upper) + "]");
  }
  if (spec.integer && std::floor(spec.default_value) != spec.default_value) {
    throw std::logic_error("integer parameter '" + spec.name + "' has default " +
                           show(spec.default_value) + " that is not whole");
  }
  values_[spec.name] = spec.default_value;
  specs_.push_back(std::move(spec));
  ++revision_;
}

void ParameterSet::set(const std::string& name, double value) {
  const ParameterSpec& s = spec(name);
  if (!std::isfinite(value)) {
    throw std::invalid_argument("parameter '" + name + "' must be a finite number, got " + show(value));
  }
  if (value < s.lower || value > s.upper) {
    throw std::invalid_argument("parameter '" + name + "' must lie in [" + show(s.lower) + ", " +
                                show(s.upper) + "], got " + show(value));
  }
  if (s.integer && std::floor(value) != value) {
    throw std::invalid_argument("parameter '" + name + "' takes whole numbers only, got " + show(value));
  }
  values_[name] = value;
  ++revision_;
}

double ParameterSet::get(const std::string& name) const {
  spec(name);  // throws for an unknown name
  return values_.at(name);
}

bool ParameterSet::has(const std::string& name) const { return values_.contains(name); }

const ParameterSpec& ParameterSet::spec(const std::string& name) const {
  for (const ParameterSpec& s : specs_) {
    if (s.name == name) return s;
  }
  throw std::invalid_argument("unknown parameter '" + name + "' (" + declared_names(specs_) + ")");
}

std::vector<std::pair<std::string, double>> ParameterSet::values() const {
  std::vector<std::pair<std::string, double>> out;
  out.reserve(specs_.size());
  for (const ParameterSpec& s : specs_) out.emplace_back(s.name, values_.at(s.name));
  return out;
}

ParameterSet& ParameterSet::operator=(const ParameterSet& other) {
  const std::uint64_t next = std::max(revision_, other.revision_) + 1;
  specs_ = other.specs_;
  values_ = other.values_;
  revision_ = next;
  return *this;
}

void ParameterSet::reset_to_defaults() {
  for (const ParameterSpec& s : specs_) values_[s.name] = s.default_value;
  ++revision_;
}

}  // namespace olfsearch::policies
