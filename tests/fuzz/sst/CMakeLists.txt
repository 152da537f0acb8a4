ethoarena_fuzz(sst_scenario_fuzz
  SOURCES scenario_fuzz.cpp
  LIBS ethoarena_sst
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/sst/fuzz_scenario)
ethoarena_fuzz(sst_profile_fuzz
  SOURCES profile_fuzz.cpp
  LIBS ethoarena_sst
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/sst/fuzz_profile)
ethoarena_fuzz(sst_room_fuzz
  SOURCES room_fuzz.cpp
  LIBS ethoarena_sst
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/sst/fuzz_room)
ethoarena_fuzz(sst_population_fuzz
  SOURCES population_profiles_fuzz.cpp
  LIBS ethoarena_sst
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/sst/fuzz_population)
