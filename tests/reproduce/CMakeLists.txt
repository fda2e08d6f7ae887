# tests of reproduce/
olfsearch_test(reproduce_reproduction_test SOURCES reproduction_test.cpp DEPENDS olfsearch::reproduce olfsearch_test_support)
olfsearch_test(reproduce_reproduction_deep_prior_test SOURCES reproduction_deep_prior_test.cpp DEPENDS olfsearch::reproduce)
# A tiny reproduction drawn by docs/plots/olfsearch_plots.py: the files match the script's formats.
olfsearch_test(reproduce_reproduction_plots_test SOURCES reproduction_plots_test.cpp DEPENDS olfsearch::reproduce LABELS slow)
target_compile_definitions(reproduce_reproduction_plots_test PRIVATE
  OLFSEARCH_PLOTS_SCRIPT="${PROJECT_SOURCE_DIR}/docs/plots/olfsearch_plots.py")
