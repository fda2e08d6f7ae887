olfsearch_module(solve
  SOURCES
    offset_pomdp.cpp
    belief_step.cpp
    alpha_set.cpp
    mdp_bounds.cpp
    sweep_graph.cpp
    belief_collection.cpp
    perseus.cpp
    sawtooth.cpp
    lookahead_bound.cpp
    sweep_relaxation.cpp
    solve_checkpoint.cpp
    solver.cpp
    cassandra_export.cpp
  DEPENDS
    olfsearch::eval nlohmann_json::nlohmann_json Threads::Threads)
