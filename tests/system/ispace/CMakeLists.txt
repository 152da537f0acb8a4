# The Strange Situation Test in the Intelligent Space, end to end: `ethoarena launch
# deploy/launch/ispace.yaml` with the robot and vision simulators, in real time (domain 133, UDP port
# 7600 of the launch file).
ethoarena_gtest(ispace_system_tests
  SOURCES ispace_sst_test.cpp
  LIBS ethoarena_interfaces ethoarena_runtime ethoarena_test_support
    nlohmann_json::nlohmann_json
  LABELS system
  PROPERTIES TIMEOUT 180)
add_dependencies(ispace_system_tests ethoarena ethoarena-arena ethoarena-dog-brain ethoarena-console ethoarena-cyberdevice
  ethoarena-observer ethoarena-robot-sim ethoarena-robot-bridge ethoarena-vision-sim ethoarena-vision-adapter)
