# examples/ built as an outside project would build it: install this build tree into a
# prefix, configure examples/ against it with find_package(olfsearch), build it, and run
# the example policy's conformance checks and evaluation.
add_test(NAME examples_casting_policy_against_the_installed_package
         COMMAND ${CMAKE_COMMAND}
                 -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed-example
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DEPISODES=100
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/build_example.cmake)
# Installing and compiling take tens of seconds on a loaded machine.
set_tests_properties(examples_casting_policy_against_the_installed_package PROPERTIES LABELS slow TIMEOUT 900)
