# A policy written outside olfsearch, built against the installed package:
#
#   cmake --install build --prefix /tmp/olfsearch
#   cmake -S examples -B build-example -DCMAKE_PREFIX_PATH=/tmp/olfsearch
#   cmake --build build-example && build-example/casting_example 200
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
target_link_libraries(casting_example PRIVATE olfsearch::stats)
