ethoarena_gtest(friq_tests
  SOURCES environment_test.cpp construction_test.cpp golden_test.cpp reduction_test.cpp
          sarsa_test.cpp io_test.cpp q_model_test.cpp q_model_equivalence_test.cpp
          cartpole_model_test.cpp registry_test.cpp hyperparameters_test.cpp
          cartpole_v1_test.cpp
  LIBS ethoarena_friq ethoarena_common)
