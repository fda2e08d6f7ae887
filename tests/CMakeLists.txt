# GoogleTest suites mirroring the modules. Labels: `unit` (default) and `slow` for the
# statistical tests that take seconds; `ctest -L unit` or `ctest -LE slow` picks.
add_subdirectory(support)
add_subdirectory(plume)
add_subdirectory(inference)
add_subdirectory(policies)
add_subdirectory(eval)
add_subdirectory(cli)
add_subdirectory(examples)
add_subdirectory(python)
