olfsearch_module(inference
  SOURCES
    likelihood.cpp
    lattice_likelihood.cpp
    posterior.cpp
    isotropic_likelihood.cpp
  DEPENDS
    olfsearch::plume)
