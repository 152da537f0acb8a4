ethoarena_fuzz(fuzz_wire_vision_decode SOURCES vision_decode_fuzz.cpp LIBS ethoarena_wire
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/wire/fuzz/vision_decode)
ethoarena_fuzz(fuzz_wire_robot_link SOURCES robot_link_fuzz.cpp LIBS ethoarena_wire
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/wire/fuzz/robot_link)
ethoarena_fuzz(fuzz_wire_config SOURCES config_fuzz.cpp LIBS ethoarena_wire
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/wire/fuzz/config)
