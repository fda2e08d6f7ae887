# Small shared test utilities (statistical tolerances, ...), header-only.
add_library(olfsearch_test_support INTERFACE)
target_include_directories(olfsearch_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(olfsearch_test_support INTERFACE Boost::headers)
