# pytest suites of the Python module (python/), one ctest test per file, run by the
# interpreter the module was built for (Debian's python3) on the build tree's package.
# Without the module python/CMakeLists.txt adds a test that fails instead: these never skip.
if(NOT OLFSEARCH_PYTHON_BUILD_DIR)
  return()
endif()
# identity and examples run thousands of episodes and the CLI beside them: seconds.
set(slow_suites identity examples)
foreach(suite worlds policies posterior episode python_policy evaluation identity errors store examples)
  add_test(NAME python_${suite}_test
           COMMAND ${OLFSEARCH_PYTHON_INTERPRETER} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set(label unit)
  if(suite IN_LIST slow_suites)
    set(label slow)
  endif()
  set_tests_properties(python_${suite}_test PROPERTIES
    LABELS ${label}
    ENVIRONMENT "PYTHONPATH=${OLFSEARCH_PYTHON_BUILD_DIR};OLFSEARCH_PYTHON_BUILD_DIR=${OLFSEARCH_PYTHON_BUILD_DIR};OLFSEARCH_BINARY=$<TARGET_FILE:olfsearch>")
endforeach()
