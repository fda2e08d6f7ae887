cmake_minimum_required(VERSION 3.25)
project(olfsearch VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Bayesian olfactory search: plumes, posteriors, policies, one evaluator")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OLFSEARCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(OLFSEARCH_BUILD_BENCHMARKS "Build the Google Benchmark kernels" ON)
option(OLFSEARCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OLFSEARCH_BUILD_PYTHON "Build the Python module when pybind11 is found" ON)
option(OLFSEARCH_NATIVE "Tune for the building machine (-march=native)" OFF)
# CMake's own switch: the olfsearch libraries as shared objects (libolfsearch_*.so) instead
# of static archives. Either way they are position-independent, so a policy plugin
# (policies/plugin.hpp) may link them.
option(BUILD_SHARED_LIBS "Build the olfsearch libraries as shared libraries" OFF)
if(BUILD_SHARED_LIBS)
  # The installed command and libraries find each other from PREFIX/bin and PREFIX/lib.
  include(GNUInstallDirs)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

include(cmake/olfsearch_dependencies.cmake)
include(cmake/olfsearch_module.cmake)

add_compile_options(-Wall -Wextra -Wpedantic)
if(OLFSEARCH_NATIVE)
  add_compile_options(-march=native)
endif()
if(OLFSEARCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Modules, in the one direction their dependencies flow:
# plume <- inference <- policies <- eval <- stats <- run <- {tune, reproduce, solve} <- cli
# (testing: the policy conformance checks, on eval).
add_subdirectory(plume)
add_subdirectory(inference)
add_subdirectory(policies)
add_subdirectory(eval)
add_subdirectory(testing)
add_subdirectory(stats)
add_subdirectory(run)
add_subdirectory(tune)
add_subdirectory(reproduce)
add_subdirectory(solve)
add_subdirectory(cli)
# Not under the sanitizers: a Python interpreter cannot load a sanitized extension unpreloaded.
if(OLFSEARCH_BUILD_PYTHON AND NOT OLFSEARCH_SANITIZE)
  add_subdirectory(python)
endif()

if(OLFSEARCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OLFSEARCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

include(cmake/olfsearch_install.cmake)
