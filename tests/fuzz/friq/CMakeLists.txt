ethoarena_fuzz(friq_hyperparameters_fuzz
  SOURCES hyperparameters_fuzz.cpp
  LIBS ethoarena_friq
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/friq/fuzz_hyperparameters)
