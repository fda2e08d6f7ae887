# The NLopt tuner of a policy's declared parameters and its report.
olfsearch_module(tune
  SOURCES
    objective.cpp
    tuner.cpp
    tune_report.cpp
  DEPENDS
    olfsearch::run NLopt::nlopt)
