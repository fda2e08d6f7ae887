# tests of tune/
olfsearch_test(tune_tuner_test SOURCES tuner_test.cpp DEPENDS olfsearch::tune)
