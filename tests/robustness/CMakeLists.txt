# The robustness suite: the built binary under mistakes and faults (tests/cli/process.hpp
# runs it as a user would). Label `robustness`; `ctest -L robustness` runs it alone.
olfsearch_test(robustness_test SOURCES robustness_test.cpp
               DEPENDS olfsearch_test_support nlohmann_json::nlohmann_json SQLite::SQLite3 LABELS robustness)
target_compile_definitions(robustness_test PRIVATE OLFSEARCH_BINARY="$<TARGET_FILE:olfsearch>")
add_dependencies(robustness_test olfsearch)
