olfsearch_module(eval
  SOURCES
    episode_record.cpp
    scenario.cpp
    isotropic_scenario.cpp
    arena_belief.cpp
    filament_scenario.cpp
    movie_scenario.cpp
    survival_estimator.cpp
    episode.cpp
    evaluator.cpp
    run_config.cpp
    progress.cpp
    statistics.cpp
    records_csv.cpp
    report.cpp
    fit_pdf.cpp
    fit_power_law.cpp
    fit_search_time_law.cpp
    version.cpp
    distributed.cpp
    checkpoint.cpp
    results_store.cpp
    objective.cpp
    tuner.cpp
    tune_report.cpp
    reproduction_support.cpp
    reproduction_scaling.cpp
    reproduction_plume.cpp
    reproduction_trajectories.cpp
    reproduction_histograms.cpp
    reproduction_x0.cpp
    reproduction_tradeoff.cpp
    reproduction_report.cpp
    reproduction.cpp
  DEPENDS
    olfsearch::policies NLopt::nlopt nlohmann_json::nlohmann_json Threads::Threads)

# The results store (SQLite) and, when MPI is found, runs across the ranks of an MPI job
# (eval/distributed.hpp); without MPI the same calls run in one process.
option(OLFSEARCH_USE_MPI "Spread evaluations over the ranks of an MPI job when MPI is found" ON)
olfsearch_require(SQLite3_FOUND "SQLite" "libsqlite3-dev")
target_link_libraries(olfsearch_eval PRIVATE SQLite::SQLite3)
target_compile_definitions(olfsearch_eval PRIVATE OLFSEARCH_VERSION="${PROJECT_VERSION}")
if(OLFSEARCH_USE_MPI AND MPI_CXX_FOUND)
  target_link_libraries(olfsearch_eval PRIVATE MPI::MPI_CXX)
  target_compile_definitions(olfsearch_eval PRIVATE OLFSEARCH_WITH_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()
