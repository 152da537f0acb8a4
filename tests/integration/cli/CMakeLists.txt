# End-to-end tests of the `ethoarena` CLI verbs: real processes, real files, exit codes.
set(cli_test_sources cli_test.cpp output_safety_test.cpp)
# `ethoarena record|replay` (needs the DDS build; records the heartbeat of ethoarena-pong).
if(TARGET ethoarena_system AND TARGET ethoarena-pong)
  list(APPEND cli_test_sources record_replay_cli_test.cpp)
endif()
ethoarena_gtest(cli_tests
  SOURCES ${cli_test_sources}
  LIBS ethoarena_common ethoarena_test_support nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(cli_tests ethoarena)
if(TARGET ethoarena-robot-bridge)
  # topic echo of the Intelligent Space topics, published by its simulators and adapters
  add_dependencies(cli_tests ethoarena-robot-sim ethoarena-vision-sim ethoarena-vision-adapter
    ethoarena-robot-bridge)
endif()
if(TARGET ethoarena-pong)
  add_dependencies(cli_tests ethoarena-pong)
endif()
