// SPDX-License-Identifier: BSD-3-Clause
#include "plume/plume_params.hpp"

#include "plume/numbers.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace olfsearch::plume {

namespace {

std::string show(double v) { return shortest(v); }

void require_probability(const char* name, double v) {
  if (!(v >= 0.0 && v <= 1.0)) {  // also refuses NaN
    throw std::invalid_argument(std::string("plume parameter ") + name +
                                " is a probability and must lie in [0, 1], got " + show(v));
  }
}

double parse_probability(const std::string& field, const std::string& whole) {
  // Blanks around a field are tolerated ("0.3, 0.4, 0.3"); the number itself is strict.
  std::string_view text = field;
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  const std::optional<double> v = read_real(text);
  if (!v) {
    throw std::invalid_argument("malformed wind '" + whole + "': '" + field +
                                "' is not a number (expected pL,p0,pR, e.g. 0.3,0.4,0.3)");
  }
  return *v;
}

}  // namespace

void PlumeParams::validate() const {
  require_probability("p_left (pL)", p_left);
  require_probability("p_stay (p0)", p_stay);
  require_probability("p_right (pR)", p_right);
  require_probability("p_stall", p_stall);
  require_probability("decay", decay);
  const double sum = p_left + p_stay + p_right;
  if (std::abs(sum - 1.0) > 1e-9) {
    throw std::invalid_argument("the x increment probabilities pL + p0 + pR must sum to 1, got " +
                                show(p_left) + " + " + show(p_stay) + " + " + show(p_right) +
                                " = " + show(sum));
  }
}

PlumeParams parse_wind(const std::string& text) {
  std::vector<std::string> fields;
  std::string::size_type start = 0;
  while (true) {
    const auto comma = text.find(',', start);
    fields.push_back(
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (fields.size() != 3) {
    throw std::invalid_argument("malformed wind '" + text +
                                "': expected three probabilities pL,p0,pR, got " +
                                std::to_string(fields.size()) + " field(s)");
  }
  PlumeParams params;
  params.p_left = parse_probability(fields[0], text);
  params.p_stay = parse_probability(fields[1], text);
  params.p_right = parse_probability(fields[2], text);
  params.validate();
  return params;
}

}  // namespace olfsearch::plume
