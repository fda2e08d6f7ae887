# One Google Benchmark binary for every kernel, so that throughputs and the
# memory-bandwidth reference are measured in the same run.
add_executable(olfsearch_bench
  bandwidth_bench.cpp
  plume_bench.cpp
  inference_bench.cpp
  policies_bench.cpp
  infotaxis_bench.cpp
  deep_prior_bench.cpp
  isotropic_bench.cpp
  filament_bench.cpp
  eval_bench.cpp
  solve_bench.cpp)
target_link_libraries(olfsearch_bench PRIVATE olfsearch::reproduce olfsearch::solve benchmark::benchmark
                                              benchmark::benchmark_main)
