// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A report without what depends on how it ran, for tests that compare two runs of the
// same work: the results of a JSON document (cli/provenance.hpp) with their time, threads
// and ranks removed at every depth, and the keys `also` names (e.g. notes that carry
// durations).

#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

namespace olfsearch::test {

inline nlohmann::json without_cost(nlohmann::json report, std::initializer_list<const char*> also = {}) {
  if (report.is_object() && report.contains("results")) return without_cost(report["results"], also);
  if (report.is_array()) {
    for (auto& r : report) r = without_cost(r, also);
  } else if (report.is_object()) {
    for (const char* key : {"wall_seconds", "episodes_per_second", "threads", "ranks"}) report.erase(key);
    for (const char* key : also) report.erase(key);
    for (auto& [key, value] : report.items()) value = without_cost(value, also);
  }
  return report;
}

}  // namespace olfsearch::test
