# A policy written outside olfsearch, built against the installed package:
#
#   cmake --install build --prefix /tmp/olfsearch
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=/tmp/olfsearch
#   cmake --build build-example && build-example/casting_example 200
#   /tmp/olfsearch/bin/olfsearch --plugin build-example/libcasting_plugin.so evaluate --policy casting --start 0,50
cmake_minimum_required(VERSION 3.25)
project(olfsearch_casting_example LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(olfsearch 0.1 REQUIRED)

add_executable(casting_example main.cpp casting_policy.cpp)
# The policy needs olfsearch::eval; the example's report (stats::make_report) needs
# olfsearch::stats. Neither links SQLite nor MPI.
target_link_libraries(casting_example PRIVATE olfsearch::stats olfsearch::testing)

# The same policy as a plugin of the olfsearch command (policies/plugin.hpp): a module the
# command loads with --plugin. It links the policies library it builds on (position-
# independent, so a shared object may hold it).
add_library(casting_plugin MODULE casting_plugin.cpp casting_policy.cpp)
target_link_libraries(casting_plugin PRIVATE olfsearch::policies)

# The library's conformance suite (olfsearch::testing) run on the casting policy with
# GoogleTest, as an outside project's tests would.
find_package(GTest)
if(GTest_FOUND)
  add_executable(casting_conformance_test casting_conformance_test.cpp casting_policy.cpp)
  target_link_libraries(casting_conformance_test PRIVATE olfsearch::testing GTest::gtest_main)
endif()
