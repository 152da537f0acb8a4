# core/behaviours: the SST learning environments, the committed learned components (success, reduction
# targets), the determinism of learning and the FLL export.
ethoarena_gtest(behaviours_tests
  SOURCES environment_test.cpp learned_components_test.cpp policy_export_test.cpp
  LIBS ethoarena_behaviours ethoarena_sst ethoarena_friq ethoarena_automaton ethoarena_common
  PROPERTIES TIMEOUT 300)
