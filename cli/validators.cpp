// SPDX-License-Identifier: BSD-3-Clause
#include "cli/validators.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "plume/numbers.hpp"
#include "plume/plume_params.hpp"

namespace olfsearch::cli {

namespace {

std::string shown(double v) { return plume::shortest(v); }

bool all_digits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

// The count `text` stands for, or the reason it stands for none. Scientific notation goes
// through a double, exact for whole numbers up to 2^53; larger ones must be written in
// digits (and are beyond every limit of the command line anyway).
std::string read_count(const std::string& text, std::uint64_t lowest, std::uint64_t highest, std::uint64_t& value,
                       bool scientific = true) {
  const std::string wanted = "a whole number in [" + std::to_string(lowest) + ", " + std::to_string(highest) + "]";
  if (text.empty()) return "expects " + wanted + ", got nothing";
  if (const std::optional<unsigned long long> whole = plume::read_unsigned(text)) {
    value = *whole;
  } else if (all_digits(text)) {
    return "must be at most " + std::to_string(highest) + ", got " + text;
  } else if (!scientific) {
    return "expects " + wanted + ", got '" + text + "'";
  } else {
    const std::optional<double> real = plume::read_real(text);
    if (!real) return "expects " + wanted + ", got '" + text + "'";
    if (*real != std::floor(*real)) return "expects a whole number, got " + text;
    if (*real < static_cast<double>(lowest)) return "must be at least " + std::to_string(lowest) + ", got " + text;
    if (*real > static_cast<double>(highest) || *real > 9007199254740992.0) {
      return "must be at most " + std::to_string(highest) + ", got " + text;
    }
    value = static_cast<std::uint64_t>(*real);
  }
  if (value < lowest) return "must be at least " + std::to_string(lowest) + ", got " + text;
  if (value > highest) return "must be at most " + std::to_string(highest) + ", got " + text;
  return {};
}

}  // namespace

CLI::Validator count_in(std::uint64_t lowest, std::uint64_t highest) {
  return CLI::Validator(
      [lowest, highest](std::string& text) {
        std::uint64_t value = 0;
        std::string error = read_count(text, lowest, highest, value);
        if (error.empty()) text = std::to_string(value);
        return error;
      },
      "in [" + std::to_string(lowest) + ", " + std::to_string(highest) + "]");
}

CLI::Validator unsigned_in(std::uint64_t lowest, std::uint64_t highest) {
  return CLI::Validator(
      [lowest, highest](std::string& text) {
        std::uint64_t value = 0;
        std::string error = read_count(text, lowest, highest, value, false);
        if (error.empty()) text = std::to_string(value);
        return error;
      },
      "in [" + std::to_string(lowest) + ", " + std::to_string(highest) + "]");
}

CLI::Validator count_or(std::string word, std::uint64_t lowest, std::uint64_t highest) {
  return CLI::Validator(
      [word, lowest, highest](std::string& text) {
        if (text == word) return std::string();
        std::uint64_t value = 0;
        std::string error = read_count(text, lowest, highest, value);
        if (error.empty()) {
          text = std::to_string(value);
        } else {
          error += " (or " + word + ")";
        }
        return error;
      },
      word + " or in [" + std::to_string(lowest) + ", " + std::to_string(highest) + "]");
}

CLI::Validator whole_in(long long lowest, long long highest) {
  return CLI::Validator(
      [lowest, highest](std::string& text) {
        try {
          text = std::to_string(parse_integer(text, "", lowest, highest));
        } catch (const std::exception&) {
          return "expects a whole number in [" + std::to_string(lowest) + ", " + std::to_string(highest) +
                 "], got '" + text + "'";
        }
        return std::string();
      },
      "in [" + std::to_string(lowest) + ", " + std::to_string(highest) + "]");
}

CLI::Validator real_in(double lowest, double highest) {
  return CLI::Validator(
      [lowest, highest](std::string& text) {
        const std::optional<double> value = plume::read_real(text);
        if (!value) return "expects a finite number, got '" + text + "'";
        if (*value < lowest || *value > highest) {
          return "must lie in [" + shown(lowest) + ", " + shown(highest) + "], got " + text;
        }
        return std::string();
      },
      "in [" + shown(lowest) + ", " + shown(highest) + "]");
}

CLI::Validator finite_real() {
  const double big = std::numeric_limits<double>::max();
  CLI::Validator v = real_in(-big, big);
  v.description("");
  return v;
}

CLI::Validator site_text() {
  return CLI::Validator(
      [](std::string& text) {
        try {
          parse_site(text, "");
        } catch (const std::exception&) {
          return "expects two whole numbers X,Y, got '" + text + "'";
        }
        return std::string();
      },
      "X,Y");
}

CLI::Validator wind_text() {
  return CLI::Validator(
      [](std::string& text) {
        try {
          plume::parse_wind(text);
        } catch (const std::exception& e) {
          return std::string(e.what());
        }
        return std::string();
      },
      "pL,p0,pR");
}

}  // namespace olfsearch::cli
