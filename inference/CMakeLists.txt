olfsearch_module(inference
  SOURCES
    likelihood.cpp
    lattice_likelihood.cpp
    posterior.cpp
    isotropic_likelihood.cpp
    move_evaluation.cpp
    far_field.cpp
    stranding_odds.cpp
    entropy_kernel.cpp
    folded_kernel.cpp
    folded_look.cpp
    distance_look.cpp
    windy_likelihood.cpp
    measured_likelihood.cpp
  DEPENDS
    olfsearch::plume)

# Every variant of the entropy kernel must round alike: no multiply-add fusion there.
set_source_files_properties(entropy_kernel.cpp folded_kernel.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
