# tests of solve/ and of the alpha-vector solution file it writes for policies/
olfsearch_test(solve_solver_test SOURCES solver_test.cpp DEPENDS olfsearch::solve)
olfsearch_test(solve_solution_file_test SOURCES solution_file_test.cpp DEPENDS olfsearch::policies)
olfsearch_test(solve_offset_pomdp_test SOURCES offset_pomdp_test.cpp DEPENDS olfsearch::solve)
olfsearch_test(solve_sweep_graph_test SOURCES sweep_graph_test.cpp DEPENDS olfsearch::solve)
olfsearch_test(solve_lookahead_bound_test SOURCES lookahead_bound_test.cpp DEPENDS olfsearch::solve)
olfsearch_test(solve_sweep_relaxation_test SOURCES sweep_relaxation_test.cpp DEPENDS olfsearch::solve)
