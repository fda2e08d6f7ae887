# tests of inference/ (one binary per source file under test)
foreach(unit likelihood lattice_likelihood posterior posterior_predictive far_field row_prior
             stranding_odds)
  olfsearch_test(inference_${unit}_test SOURCES ${unit}_test.cpp
                 DEPENDS olfsearch::inference olfsearch_test_support)
endforeach()
olfsearch_test(inference_isotropic_likelihood_test SOURCES isotropic_likelihood_test.cpp
               DEPENDS olfsearch::inference olfsearch_test_support)
# The expected-entropy kernel: every compiled variant sums alike.
olfsearch_test(inference_entropy_kernel_test SOURCES entropy_kernel_test.cpp DEPENDS olfsearch::policies)
olfsearch_test(inference_folded_kernel_test SOURCES folded_kernel_test.cpp DEPENDS olfsearch::inference)
# The folded look against the row walk, on isotropic searches.
olfsearch_test(inference_folded_look_test SOURCES folded_look_test.cpp
               DEPENDS olfsearch::inference olfsearch_test_support)
olfsearch_test(inference_windy_likelihood_test SOURCES windy_likelihood_test.cpp
               DEPENDS olfsearch::inference olfsearch_test_support)
olfsearch_test(inference_measured_likelihood_test SOURCES measured_likelihood_test.cpp
               DEPENDS olfsearch::inference olfsearch_test_support)
