# Seeds: the shipped launch files and the hostile reproductions of tests/data/launch/fuzz.
ethoarena_fuzz(fuzz_launch_file
  SOURCES launch_file_fuzz.cpp
  LIBS ethoarena_launch_file
  CORPUS "${CMAKE_SOURCE_DIR}/tests/data/launch/fuzz;${CMAKE_SOURCE_DIR}/deploy/launch")
