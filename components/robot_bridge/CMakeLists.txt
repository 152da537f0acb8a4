add_executable(ethoarena-robot-bridge main.cpp robot_bridge.cpp)
target_link_libraries(ethoarena-robot-bridge PRIVATE ethoarena_ispace_io ethoarena_interfaces
  ethoarena_runtime ethoarena_wire)
