add_executable(olfsearch
  main.cpp
  options.cpp
  validators.cpp
  threads.cpp
  suggestions.cpp
  provenance.cpp
  plugins.cpp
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
target_link_libraries(olfsearch PRIVATE olfsearch::tune olfsearch::reproduce olfsearch::solve CLI11::CLI11 ${CMAKE_DL_LIBS})
# reproduce finds the plotting script in this source tree when it is not installed beside it.
target_compile_definitions(olfsearch PRIVATE OLFSEARCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The git commit of this build, for --version and the JSON outputs' provenance: read when
# CMake configures (rerun cmake after a commit to refresh it), "unknown" outside a git
# checkout. Only provenance.cpp is compiled with it (a new commit changes the target's
# flag file, so make recompiles the others too, but with their command lines unchanged
# ccache serves them).
set(OLFSEARCH_COMMIT "unknown")
find_package(Git QUIET)
if(Git_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE olfsearch_git_commit RESULT_VARIABLE olfsearch_git_status
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(olfsearch_git_status EQUAL 0 AND olfsearch_git_commit)
    set(OLFSEARCH_COMMIT ${olfsearch_git_commit})
  endif()
endif()
set_source_files_properties(provenance.cpp PROPERTIES COMPILE_DEFINITIONS "OLFSEARCH_COMMIT=\"${OLFSEARCH_COMMIT}\"")
