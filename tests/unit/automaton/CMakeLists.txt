ethoarena_gtest(automaton_tests
  SOURCES automaton_test.cpp fusion_test.cpp five_transition_test.cpp
  LIBS ethoarena_automaton)
