ethoarena_gtest(five_tests
  SOURCES universe_test.cpp scaling_test.cpp vague_environment_test.cpp golden_test.cpp
          equivalence_test.cpp linguistic_test.cpp rule_table_test.cpp
          bad_input_test.cpp
  LIBS ethoarena_five)
