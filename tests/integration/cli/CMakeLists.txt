# End-to-end tests of the `ethoarena` CLI verbs: real processes, real files, exit codes.
ethoarena_gtest(cli_tests
  SOURCES cli_test.cpp output_safety_test.cpp record_replay_cli_test.cpp ros_tools_cli_test.cpp
  LIBS ethoarena_common ethoarena_recording_format ethoarena_test_support nlohmann_json::nlohmann_json
    fmt::fmt
  LABELS integration)
# topic echo of the Intelligent Space topics (published by its simulators and adapters); record and
# replay of ethoarena-pong's heartbeat.
add_dependencies(cli_tests ethoarena ethoarena-arena ethoarena-pong ethoarena-robot-sim ethoarena-vision-sim
  ethoarena-vision-adapter ethoarena-robot-bridge)
# `ethoarena five eval` (several observations, CSV, settings warning) and `ethoarena friq`
# (hyperparameters, environment metadata): needs only the ethoarena binary.
ethoarena_gtest(five_friq_cli_tests
  SOURCES five_friq_cli_test.cpp
  LIBS ethoarena_test_support nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(five_friq_cli_tests ethoarena)
