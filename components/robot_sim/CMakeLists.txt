add_executable(ethoarena-robot-sim main.cpp robot_sim_component.cpp)
target_link_libraries(ethoarena-robot-sim PRIVATE ethoarena_ispace_io ethoarena_interfaces
  ethoarena_runtime ethoarena_wire)
