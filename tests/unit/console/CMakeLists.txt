# The console's message protocol, token file and claims (pure C++, also in the core-only
# sanitizer build; the protocol parser is fuzzed by tests/fuzz/console).
ethoarena_gtest(console_protocol_tests
  SOURCES protocol_test.cpp access_test.cpp claims_test.cpp
  LIBS ethoarena_console_protocol ethoarena_common)
if(NOT ETHOARENA_CORE_ONLY)
  # The state the console serves, built from IDL samples (no DDS participant).
  ethoarena_gtest(console_state_tests
    SOURCES world_state_test.cpp homecare_scene_test.cpp
    LIBS ethoarena_console)
endif()
