# The Intelligent Space component classes driven directly by the tests (no process): each test makes
# its own loopback DDS domain (ids 116-118, 121-124; 152 the home-care ultrasonic adapter) and
# real loopback UDP sockets.
ethoarena_gtest(ispace_unit_tests
  SOURCES robot_bridge_test.cpp vision_adapter_test.cpp allow_list_test.cpp ultrasonic_adapter_test.cpp
    incident_command_test.cpp
  LIBS ethoarena_robot_bridge ethoarena_vision_adapter ethoarena_ispace_io ethoarena_homecare_parts)
