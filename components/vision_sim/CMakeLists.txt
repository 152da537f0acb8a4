# ethoarena-vision-sim: a simulated positioning system filming DDS poses, sending UDP datagrams.
# The class (VisionSim) is the library ethoarena_vision_sim, which tests/unit/ispace drives directly;
# main.cpp only runs it as a process.
add_library(ethoarena_vision_sim STATIC src/vision_sim.cpp)
target_include_directories(ethoarena_vision_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_vision_sim PUBLIC ethoarena_ispace_io ethoarena_interfaces ethoarena_runtime
  ethoarena_wire)
add_executable(ethoarena-vision-sim main.cpp)
target_link_libraries(ethoarena-vision-sim PRIVATE ethoarena_vision_sim)
