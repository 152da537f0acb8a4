# ethoarena-robot-sim: a simulated holonomic robot on a pty or UDP; ground truth on DDS.
# The class (RobotSim) is the library ethoarena_robot_sim, which tests/unit/ispace drives directly;
# main.cpp only runs it as a process.
add_library(ethoarena_robot_sim STATIC src/robot_sim.cpp)
target_include_directories(ethoarena_robot_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_robot_sim PUBLIC ethoarena_ispace_io ethoarena_interfaces ethoarena_runtime
  ethoarena_wire)
add_executable(ethoarena-robot-sim main.cpp)
target_link_libraries(ethoarena-robot-sim PRIVATE ethoarena_robot_sim)
