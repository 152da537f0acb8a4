add_executable(ethoarena-vision-sim main.cpp vision_sim.cpp)
target_link_libraries(ethoarena-vision-sim PRIVATE ethoarena_ispace_io ethoarena_interfaces
  ethoarena_runtime ethoarena_wire)
