# olfsearch::testing: the policy conformance checks (testing/conformance.hpp), for the
# library's own suite and for the tests of a project that writes its own policy. Plain
# C++ (no GoogleTest inside); testing/gtest.hpp adapts them to GoogleTest.
olfsearch_module(testing
  SOURCES
    conformance.cpp
  DEPENDS
    olfsearch::eval)
