add_executable(ethoarena-vision-adapter main.cpp vision_adapter.cpp)
target_link_libraries(ethoarena-vision-adapter PRIVATE ethoarena_ispace_io ethoarena_interfaces
  ethoarena_runtime ethoarena_wire)
