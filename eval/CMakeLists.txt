# The simulator core: the episode loop, the evaluator, scenarios, records. It links no
# store, no MPI and no optimiser, so a policy author needs only what the policies need.
olfsearch_module(eval
  SOURCES
    episode_record.cpp
    scenario.cpp
    prior_source_world.cpp
    isotropic_scenario.cpp
    windy_scenario.cpp
    arena_belief.cpp
    windy_formula.cpp
    filament_scenario.cpp
    movie_scenario.cpp
    stored_scenario.cpp
    episode.cpp
    worker_pool.cpp
    evaluator.cpp
    run_config.cpp
    progress.cpp
    exact_path.cpp
    exact_strategy.cpp
    exact_law.cpp
    exact_contact_rows.cpp
    exact_evaluator.cpp
    exact_row_sweep.cpp
    exact_scaling.cpp
    local_exponent.cpp
  DEPENDS
    olfsearch::policies nlohmann_json::nlohmann_json Threads::Threads)
