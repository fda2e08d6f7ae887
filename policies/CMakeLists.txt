olfsearch_module(policies
  SOURCES
    parameters.cpp
    registry.cpp
    lattice_requirement.cpp
    passive.cpp
    max_likelihood.cpp
    cone.cpp
    pruned.cpp
    entropy_kernel.cpp
    move_evaluation.cpp
    infotaxis.cpp
    posterior_moves.cpp
    greedy.cpp
    mean_distance.cpp
    voting.cpp
    most_likely.cpp
    thompson.cpp
    random_walk.cpp
    distance_look.cpp
    space_aware_infotaxis.cpp
    wind_frame.cpp
    counterturning.cpp
    cast_and_surge.cpp
  DEPENDS
    olfsearch::inference)

# Every variant of the entropy kernel must round alike: no multiply-add fusion there.
set_source_files_properties(entropy_kernel.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
