# The mission's libraries, found the modern way, each with a message that says how to get it.

function(olfsearch_require found package debian)
  if(NOT ${found})
    message(FATAL_ERROR "olfsearch needs ${package}: install the Debian package(s) '${debian}' "
                        "(scripts/install-deps does it for you).")
  endif()
endfunction()

find_package(Eigen3 3.3 QUIET NO_MODULE)
olfsearch_require(Eigen3_FOUND "Eigen 3.4" "libeigen3-dev")
find_package(NLopt QUIET)
olfsearch_require(NLopt_FOUND "NLopt" "libnlopt-dev libnlopt-cxx-dev")
find_package(Boost 1.74 QUIET)
olfsearch_require(Boost_FOUND "Boost.Math" "libboost-dev")
find_package(CLI11 QUIET)
olfsearch_require(CLI11_FOUND "CLI11" "libcli11-dev")
find_package(nlohmann_json 3 QUIET)
olfsearch_require(nlohmann_json_FOUND "nlohmann-json" "nlohmann-json3-dev")
find_package(Threads REQUIRED)
# FindHDF5 compiles a C probe of the library.
enable_language(C)
find_package(HDF5 QUIET COMPONENTS C)
olfsearch_require(HDF5_FOUND "HDF5" "libhdf5-dev")

find_path(PCG_INCLUDE_DIR pcg_random.hpp)
olfsearch_require(PCG_INCLUDE_DIR "PCG random engines" "libpcg-cpp-dev")
if(NOT TARGET olfsearch_pcg)
  add_library(olfsearch_pcg INTERFACE)
  target_include_directories(olfsearch_pcg SYSTEM INTERFACE ${PCG_INCLUDE_DIR})
endif()

if(OLFSEARCH_BUILD_TESTS)
  find_package(GTest QUIET)
  olfsearch_require(GTest_FOUND "GoogleTest" "libgtest-dev libgmock-dev")
  include(GoogleTest)
endif()
if(OLFSEARCH_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  olfsearch_require(benchmark_FOUND "Google Benchmark" "libbenchmark-dev")
endif()

find_package(SQLite3 QUIET)
find_package(MPI QUIET COMPONENTS CXX)
