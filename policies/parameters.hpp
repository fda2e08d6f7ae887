// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A policy's numeric parameters, declared once (name, default, bounds, meaning) and then
// read by the command line, config files, reports and the tuner.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace olfsearch::policies {

struct ParameterSpec {
  std::string name;
  double default_value = 0.0;
  double lower = 0.0;  // inclusive
  double upper = 0.0;  // inclusive
  std::string meaning;
  bool integer = false;  // only whole numbers are accepted
};

class ParameterSet {
 public:
  ParameterSet() = default;
  ParameterSet(const ParameterSet&) = default;
  // An assigned set's revision moves past both sets', so that nothing cached from the
  // values it held before can pass for current.
  ParameterSet& operator=(const ParameterSet& other);

  // Throws std::logic_error for a duplicate name or a default outside its bounds.
  void declare(ParameterSpec spec);

  // Throws std::invalid_argument naming the parameter (and listing the declared ones
  // for an unknown name) when the name is unknown or the value is out of bounds, not
  // finite, or not whole for an integer parameter.
  void set(const std::string& name, double value);
  double get(const std::string& name) const;
  bool has(const std::string& name) const;

  const std::vector<ParameterSpec>& specs() const { return specs_; }
  const ParameterSpec& spec(const std::string& name) const;
  // Current values in declaration order.
  std::vector<std::pair<std::string, double>> values() const;
  void reset_to_defaults();

  // Counts the changes made to this set (declarations, values set, resets, assignments);
  // a copy made by construction keeps its original's count. A policy that reads its values into a struct at every decision
  // reads them again only when the count has moved: get() looks a name up.
  std::uint64_t revision() const { return revision_; }

 private:
  std::vector<ParameterSpec> specs_;
  std::map<std::string, double> values_;
  std::uint64_t revision_ = 0;
};

}  // namespace olfsearch::policies
