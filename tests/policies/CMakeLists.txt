# tests of policies/ (one binary per source file under test)
olfsearch_test(policies_infotaxis_test SOURCES infotaxis_test.cpp DEPENDS olfsearch::policies)
olfsearch_test(policies_infotaxis_bounded_test SOURCES infotaxis_bounded_test.cpp DEPENDS olfsearch::policies)
olfsearch_test(policies_robust_infotaxis_test SOURCES robust_infotaxis_test.cpp DEPENDS olfsearch::eval)
foreach(unit parameters registry passive cone pruned max_likelihood)
  olfsearch_test(policies_${unit}_test SOURCES ${unit}_test.cpp DEPENDS olfsearch::policies)
endforeach()
# The heuristics of the isotropic benchmark (Loisy & Eloy 2022) and what they share.
foreach(unit posterior_moves greedy mean_distance voting most_likely thompson random_walk
             space_aware_infotaxis)
  olfsearch_test(policies_${unit}_test SOURCES ${unit}_test.cpp DEPENDS olfsearch::policies olfsearch_test_support)
endforeach()
# The contract of every registered policy, run through the episode loop of eval/.
olfsearch_test(policies_conformance_test SOURCES conformance_test.cpp DEPENDS olfsearch::testing)
# The wind-steered policies, on fixed hit sequences.
foreach(unit counterturning cast_and_surge)
  olfsearch_test(policies_${unit}_test SOURCES ${unit}_test.cpp DEPENDS olfsearch::policies)
endforeach()
olfsearch_test(policies_open_sweep_test SOURCES open_sweep_test.cpp DEPENDS olfsearch::eval)
