add_executable(olfsearch
  main.cpp
  options.cpp
  policies_command.cpp
  evaluate_command.cpp
  compare_command.cpp
  trajectory_command.cpp
  tune_command.cpp
  plume_command.cpp
  batch_recorder.cpp
  report_command.cpp)
target_link_libraries(olfsearch PRIVATE olfsearch::eval CLI11::CLI11)
