# olfsearch_module(NAME SOURCES ... DEPENDS ...): one library per module, exported as
# olfsearch::NAME, headers included from the repository root ("plume/site.hpp").
function(olfsearch_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  # A module whose sources have not been written yet is a header-only INTERFACE library,
  # so that the tree configures and links at every moment (CMake refuses a library with
  # no sources).
  if(ARG_SOURCES)
    add_library(olfsearch_${name} ${ARG_SOURCES})
    set(scope PUBLIC)
    set_target_properties(olfsearch_${name} PROPERTIES OUTPUT_NAME olfsearch_${name}
                                                       POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(olfsearch_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  add_library(olfsearch::${name} ALIAS olfsearch_${name})
  set_target_properties(olfsearch_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(olfsearch_${name} ${scope}
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include>)
  target_compile_features(olfsearch_${name} ${scope} cxx_std_20)
  target_link_libraries(olfsearch_${name} ${scope} ${ARG_DEPENDS})
endfunction()

# olfsearch_test(NAME SOURCES ... DEPENDS ... [LABELS ...]): a GoogleTest binary whose
# tests CTest discovers one by one.
function(olfsearch_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gmock GTest::gtest_main)
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()
