ethoarena_gtest(wire_tests
  SOURCES packet_test.cpp serial_framer_test.cpp vision_intake_test.cpp robot_control_test.cpp
          calibration_test.cpp
          robot_sim_test.cpp
  LIBS ethoarena_wire)
