# The console's client messages and token files on arbitrary bytes (seeds: tests/data/console/fuzz).
ethoarena_fuzz(fuzz_console_input
  SOURCES console_input_fuzz.cpp
  LIBS ethoarena_console_protocol
  CORPUS "${CMAKE_SOURCE_DIR}/tests/data/console/fuzz")
