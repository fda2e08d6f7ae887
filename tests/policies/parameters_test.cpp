// SPDX-License-Identifier: BSD-3-Clause
#include "policies/parameters.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace olfsearch::policies {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

ParameterSet threshold_and_depth() {
  ParameterSet set;
  set.declare({.name = "p_c", .default_value = 0.01, .lower = 0.0, .upper = 1.0, .meaning = "threshold"});
  set.declare({.name = "depth", .default_value = 2, .lower = 1, .upper = 10, .meaning = "lookahead", .integer = true});
  return set;
}

std::string message_of_set(ParameterSet set, const std::string& name, double value) {
  try {
    set.set(name, value);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ParameterSet, StartsAtTheDeclaredDefaultsInDeclarationOrder) {
  const ParameterSet set = threshold_and_depth();
  EXPECT_EQ(set.get("p_c"), 0.01);
  EXPECT_EQ(set.get("depth"), 2.0);
  const auto values = set.values();
  ASSERT_EQ(values.size(), 2U);
  EXPECT_EQ(values[0].first, "p_c");
  EXPECT_EQ(values[1].first, "depth");
  EXPECT_TRUE(set.has("p_c"));
  EXPECT_FALSE(set.has("q"));
}

TEST(ParameterSet, SetChangesAValueWithinItsBoundsInclusive) {
  ParameterSet set = threshold_and_depth();
  set.set("p_c", 0.0);
  EXPECT_EQ(set.get("p_c"), 0.0);
  set.set("p_c", 1.0);
  EXPECT_EQ(set.get("p_c"), 1.0);
  set.set("depth", 10);
  EXPECT_EQ(set.get("depth"), 10.0);
  set.reset_to_defaults();
  EXPECT_EQ(set.get("p_c"), 0.01);
  EXPECT_EQ(set.get("depth"), 2.0);
}

TEST(ParameterSet, RefusesAnUnknownNameListingTheDeclaredOnes) {
  EXPECT_THAT(message_of_set(threshold_and_depth(), "pc", 0.1),
              AllOf(HasSubstr("unknown parameter 'pc'"), HasSubstr("p_c"), HasSubstr("depth")));
  EXPECT_THROW(threshold_and_depth().get("pc"), std::invalid_argument);
  EXPECT_THAT(message_of_set(ParameterSet{}, "x", 1.0), HasSubstr("declares none"));
}

TEST(ParameterSet, RefusesValuesOutOfBoundsNotFiniteOrNotWhole) {
  EXPECT_THAT(message_of_set(threshold_and_depth(), "p_c", 1.5),
              AllOf(HasSubstr("'p_c'"), HasSubstr("[0, 1]"), HasSubstr("1.5")));
  EXPECT_THAT(message_of_set(threshold_and_depth(), "p_c", -0.1), HasSubstr("[0, 1]"));
  EXPECT_THAT(message_of_set(threshold_and_depth(), "p_c", std::nan("")), HasSubstr("finite"));
  EXPECT_THAT(message_of_set(threshold_and_depth(), "p_c", std::numeric_limits<double>::infinity()),
              HasSubstr("finite"));
  EXPECT_THAT(message_of_set(threshold_and_depth(), "depth", 2.5), HasSubstr("whole numbers"));
}

TEST(ParameterSet, AFailedSetLeavesTheValueUnchanged) {
  ParameterSet set = threshold_and_depth();
  EXPECT_THROW(set.set("p_c", 2.0), std::invalid_argument);
  EXPECT_EQ(set.get("p_c"), 0.01);
}

TEST(ParameterSet, ItsRevisionMovesWithEveryChangeAndPastBothSetsOnAssignment) {
  ParameterSet set = threshold_and_depth();
  const std::uint64_t declared = set.revision();
  set.set("p_c", 0.2);
  const std::uint64_t after_set = set.revision();
  EXPECT_GT(after_set, declared);
  EXPECT_THROW(set.set("p_c", 2.0), std::invalid_argument);
  EXPECT_EQ(set.revision(), after_set);  // a refused value changes nothing
  set.reset_to_defaults();
  EXPECT_GT(set.revision(), after_set);
  const ParameterSet copy = set;
  EXPECT_EQ(copy.revision(), set.revision());

  // Two sets at the same revision with different values: the assigned one must not look
  // unchanged to a cache of its own old values.
  ParameterSet a = threshold_and_depth();
  ParameterSet b = threshold_and_depth();
  b.set("p_c", 0.5);
  a.set("p_c", 0.3);
  ASSERT_EQ(a.revision(), b.revision());
  const std::uint64_t before = a.revision();
  a = b;
  EXPECT_GT(a.revision(), before);
  EXPECT_EQ(a.get("p_c"), 0.5);
}

TEST(ParameterSet, RefusesABadDeclarationAsAProgrammingError) {
  ParameterSet set = threshold_and_depth();
  EXPECT_THROW(set.declare({.name = "p_c", .default_value = 0.5, .lower = 0, .upper = 1, .meaning = "x"}), std::logic_error);
  EXPECT_THROW(set.declare({.name = "q", .default_value = 2.0, .lower = 0, .upper = 1, .meaning = "x"}), std::logic_error);
  EXPECT_THROW(set.declare({.name = "r", .default_value = 0.0, .lower = 1, .upper = 0, .meaning = "x"}), std::logic_error);
  EXPECT_THROW(set.declare({.name = "s", .default_value = 0.5, .lower = 0, .upper = 1, .meaning = "x", .integer = true}),
               std::logic_error);
  EXPECT_THROW(set.declare({.name = "", .default_value = 0.0, .lower = 0, .upper = 1, .meaning = "x"}), std::logic_error);
}

}  // namespace
}  // namespace olfsearch::policies
