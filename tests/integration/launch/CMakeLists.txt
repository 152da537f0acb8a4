ethoarena_gtest(launch_integration_tests
  SOURCES launch_integration_test.cpp
  LIBS ethoarena_launch ethoarena_test_support
  LABELS integration
  PROPERTIES TIMEOUT 120)
add_dependencies(launch_integration_tests ethoarena-ping ethoarena-pong ethoarena)

# deploy/: docker-compose.yml against deploy/launch/sst.yaml, both launch files through the launcher.
ethoarena_gtest(deploy_files_tests
    SOURCES deploy_files_test.cpp
    LIBS ethoarena_cli_sst ethoarena_recording ethoarena_launch ethoarena_test_support yaml-cpp
    LABELS integration
    PROPERTIES TIMEOUT 120)
  add_dependencies(deploy_files_tests ethoarena ethoarena-arena ethoarena-dog-brain ethoarena-console
    ethoarena-cyberdevice ethoarena-observer)
  add_dependencies(deploy_files_tests ethoarena-robot-sim ethoarena-vision-sim ethoarena-vision-adapter
    ethoarena-robot-bridge)

# The launch-file parser under hostile input (no DDS): limits, numeric ranges, CLI exit 65.
ethoarena_gtest(launch_file_limits_tests
  SOURCES launch_file_limits_test.cpp
  LIBS ethoarena_launch_file ethoarena_test_support
  LABELS integration
  PROPERTIES TIMEOUT 60)
add_dependencies(launch_file_limits_tests ethoarena)

# The default DDS configuration and `sst run`'s domain, each test in its own network namespace.
ethoarena_gtest(dds_defaults_tests
  SOURCES dds_defaults_test.cpp
  LIBS ethoarena_test_support
  LABELS integration
  PROPERTIES TIMEOUT 120)
add_dependencies(dds_defaults_tests ethoarena ethoarena-pong)

# Launch-file arguments (`args:`): the parser, and `ethoarena launch --show-args/--check` (no DDS).
ethoarena_gtest(launch_args_tests
  SOURCES launch_args_test.cpp
  LIBS ethoarena_launch_file ethoarena_test_support
  LABELS integration
  PROPERTIES TIMEOUT 60)
add_dependencies(launch_args_tests ethoarena ethoarena-ping ethoarena-pong ethoarena-arena
  ethoarena-dog-brain ethoarena-cyberdevice ethoarena-observer)
# Labs in a launch file and the DDS Security tooling (docs/labs.md): parser, unicast configs,
# ports, --lab/--check, certificates that check and ones that do not. No DDS traffic.
ethoarena_gtest(launch_labs_tests
  SOURCES labs_test.cpp
  LIBS ethoarena_launch_file ethoarena_security ethoarena_test_support
  LABELS integration
  PROPERTIES TIMEOUT 60)
add_dependencies(launch_labs_tests ethoarena ethoarena-ping ethoarena-pong)
