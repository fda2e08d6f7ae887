# The experiment layer: one batch runner around the evaluator that resumes from a
# checkpoint, spreads episodes over the ranks of an MPI job and records in the results
# store. SQLite and MPI are private to it.
olfsearch_module(run
  SOURCES
    version.cpp
    atomic_file.cpp
    ompl_export.cpp
    distributed.cpp
    checkpoint.cpp
    results_store.cpp
    batch_runner.cpp
    announced_runs.cpp
  DEPENDS
    olfsearch::stats)

option(OLFSEARCH_USE_MPI "Spread evaluations over the ranks of an MPI job when MPI is found" ON)
olfsearch_require(SQLite3_FOUND "SQLite" "libsqlite3-dev")
target_link_libraries(olfsearch_run PRIVATE SQLite::SQLite3)
target_compile_definitions(olfsearch_run PRIVATE OLFSEARCH_VERSION="${PROJECT_VERSION}")
if(OLFSEARCH_USE_MPI AND MPI_CXX_FOUND)
  target_link_libraries(olfsearch_run PRIVATE MPI::MPI_CXX)
  target_compile_definitions(olfsearch_run PRIVATE OLFSEARCH_WITH_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
endif()
