# End-to-end tests of the `ethoarena` CLI verbs: real processes, real files, exit codes.
ethoarena_gtest(cli_tests
  SOURCES cli_test.cpp
  LIBS ethoarena_common ethoarena_test_support nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(cli_tests ethoarena)
