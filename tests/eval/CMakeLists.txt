# tests of eval/ (one binary per source file under test)
olfsearch_test(eval_fits_test SOURCES fits_test.cpp DEPENDS olfsearch::eval olfsearch_test_support)
olfsearch_test(eval_tuner_test SOURCES tuner_test.cpp DEPENDS olfsearch::eval)
olfsearch_test(eval_isotropic_scenario_test SOURCES isotropic_scenario_test.cpp DEPENDS olfsearch::eval)
olfsearch_test(eval_survival_estimator_test SOURCES survival_estimator_test.cpp
               DEPENDS olfsearch::eval olfsearch_test_support)
olfsearch_test(eval_checkpoint_test SOURCES checkpoint_test.cpp DEPENDS olfsearch::eval)
olfsearch_test(eval_results_store_test SOURCES results_store_test.cpp DEPENDS olfsearch::eval SQLite::SQLite3)
olfsearch_test(eval_distributed_test SOURCES distributed_test.cpp DEPENDS olfsearch::eval)
olfsearch_test(eval_reproduction_test SOURCES reproduction_test.cpp DEPENDS olfsearch::eval olfsearch_test_support)
# A tiny reproduction drawn by docs/plots/olfsearch_plots.py: the files match the script's formats.
olfsearch_test(eval_reproduction_plots_test SOURCES reproduction_plots_test.cpp DEPENDS olfsearch::eval LABELS slow)
target_compile_definitions(eval_reproduction_plots_test PRIVATE
  OLFSEARCH_PLOTS_SCRIPT="${PROJECT_SOURCE_DIR}/docs/plots/olfsearch_plots.py")
# The episode loop, the evaluator, statistics, records and reports.
foreach(unit statistics episode evaluator scenario records_csv report)
  olfsearch_test(eval_${unit}_test SOURCES ${unit}_test.cpp DEPENDS olfsearch::eval)
endforeach()
# The paper's comparison of passive and cone from (0, 50) and (10, 50), 1000 episodes each.
olfsearch_test(eval_policy_comparison_test SOURCES policy_comparison_test.cpp DEPENDS olfsearch::eval olfsearch_test_support)
olfsearch_test(eval_progress_test SOURCES progress_test.cpp DEPENDS olfsearch::eval)
