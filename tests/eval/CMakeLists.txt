# tests of eval/ (one binary per source file under test)
olfsearch_test(eval_isotropic_scenario_test SOURCES isotropic_scenario_test.cpp DEPENDS olfsearch::eval)
# The episode loop, the evaluator and scenarios.
foreach(unit episode evaluator scenario worker_pool)
  olfsearch_test(eval_${unit}_test SOURCES ${unit}_test.cpp DEPENDS olfsearch::stats)
endforeach()
# The paper's comparison of passive and cone from (0, 50) and (10, 50), 1000 episodes each.
olfsearch_test(eval_policy_comparison_test SOURCES policy_comparison_test.cpp DEPENDS olfsearch::stats olfsearch_test_support)
# The exact evaluator: its paths against the policies, its law against brute-force
# enumeration of every contact pattern and against Monte Carlo of the evaluator.
olfsearch_test(eval_exact_path_test SOURCES exact_path_test.cpp DEPENDS olfsearch::eval)
olfsearch_test(eval_exact_evaluator_test SOURCES exact_evaluator_test.cpp DEPENDS olfsearch::stats olfsearch_test_support)
olfsearch_test(eval_exact_row_sweep_test SOURCES exact_row_sweep_test.cpp DEPENDS olfsearch::eval)
olfsearch_test(eval_local_exponent_test SOURCES local_exponent_test.cpp DEPENDS olfsearch::eval)
olfsearch_test(eval_windy_scenario_test SOURCES windy_scenario_test.cpp DEPENDS olfsearch::eval)
# The worlds whose plume has a state (filaments, movies) as scenarios.
olfsearch_test(eval_filament_scenario_test SOURCES filament_scenario_test.cpp DEPENDS olfsearch::eval)
# The windy formula as their knowingly wrong likelihood.
olfsearch_test(eval_windy_formula_test SOURCES windy_formula_test.cpp DEPENDS olfsearch::eval)
olfsearch_test(eval_progress_test SOURCES progress_test.cpp DEPENDS olfsearch::eval)
# The Bayes-consistent lattice protocol: the source drawn from the policy's own prior.
olfsearch_test(eval_prior_source_world_test SOURCES prior_source_world_test.cpp DEPENDS olfsearch::stats)
# Any world's scenario rebuilt from its stored values.
olfsearch_test(eval_stored_scenario_test SOURCES stored_scenario_test.cpp DEPENDS olfsearch::eval)
