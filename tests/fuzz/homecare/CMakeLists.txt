ethoarena_fuzz(homecare_scene_fuzz
  SOURCES scene_fuzz.cpp
  LIBS ethoarena_homecare
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/homecare/fuzz_scene)
ethoarena_fuzz(homecare_link_fuzz
  SOURCES link_fuzz.cpp
  LIBS ethoarena_homecare
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/homecare/fuzz_link)
