# ethoarena-robot-bridge: dog commands (DDS) -> the robot over UDP or a serial line; robot status back on DDS.
# The class (RobotBridge) is the library ethoarena_robot_bridge, which tests/unit/ispace drives directly;
# main.cpp only runs it as a process.
add_library(ethoarena_robot_bridge STATIC src/robot_bridge.cpp)
target_include_directories(ethoarena_robot_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_robot_bridge PUBLIC ethoarena_ispace_io ethoarena_interfaces ethoarena_runtime
  ethoarena_wire)
add_executable(ethoarena-robot-bridge main.cpp)
target_link_libraries(ethoarena-robot-bridge PRIVATE ethoarena_robot_bridge)
