# Intelligent Space over real loopback sockets and real pseudo-terminals (openpty).
ethoarena_gtest(ispace_io_tests
  SOURCES udp_test.cpp serial_link_test.cpp
  LIBS ethoarena_ispace_io ethoarena_wire
  LABELS integration)

# The components as processes on DDS (domains 100-149); needs the distributed SST's topics.
add_executable(ispace_fake_dog fake_dog.cpp)
target_link_libraries(ispace_fake_dog PRIVATE ethoarena_interfaces ethoarena_runtime)
ethoarena_gtest(ispace_component_tests
  SOURCES components_test.cpp
  LIBS ethoarena_ispace_io ethoarena_interfaces ethoarena_runtime ethoarena_wire
    ethoarena_test_support
  LABELS integration
  PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
add_dependencies(ispace_component_tests ispace_fake_dog ethoarena-vision-adapter ethoarena-robot-bridge
  ethoarena-robot-sim ethoarena-vision-sim)
# deploy/launch/ispace.yaml: launcher variables only, binaries exist, components wired consistently.
ethoarena_gtest(ispace_launch_tests
  SOURCES launch_file_test.cpp
  LIBS ethoarena_wire ethoarena_sst yaml-cpp
  LABELS integration)
add_dependencies(ispace_launch_tests ethoarena-vision-adapter ethoarena-robot-bridge ethoarena-robot-sim
  ethoarena-vision-sim)

# The arena's Intelligent Space mode as a process: the test publishes observed poses (domains 130-132).
ethoarena_gtest(ispace_arena_tests
  SOURCES arena_tracking_test.cpp
  LIBS ethoarena_interfaces ethoarena_runtime ethoarena_test_support
  LABELS integration
  PROPERTIES TIMEOUT 120)
add_dependencies(ispace_arena_tests ethoarena-arena)
