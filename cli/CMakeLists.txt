add_executable(olfsearch
  main.cpp
  options.cpp
  policies_command.cpp
  evaluate_command.cpp
  compare_command.cpp
  trajectory_command.cpp
  tune_command.cpp
  plume_command.cpp
  recording.cpp
  report_command.cpp
  scaling_command.cpp
  reproduce_command.cpp
  exact_options.cpp
  exact_command.cpp
  solve_command.cpp
  stateful_options.cpp
  likelihood_command.cpp)
target_link_libraries(olfsearch PRIVATE olfsearch::tune olfsearch::reproduce olfsearch::solve CLI11::CLI11)
# reproduce finds the plotting script in this source tree when it is not installed beside it.
target_compile_definitions(olfsearch PRIVATE OLFSEARCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
