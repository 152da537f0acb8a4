# ethoarena-vision-adapter: positioning-system UDP datagrams -> device poses on DDS.
# The class (VisionAdapter) is the library ethoarena_vision_adapter, which tests/unit/ispace drives directly;
# main.cpp only runs it as a process.
add_library(ethoarena_vision_adapter STATIC src/vision_adapter.cpp)
target_include_directories(ethoarena_vision_adapter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_vision_adapter PUBLIC ethoarena_ispace_io ethoarena_interfaces ethoarena_runtime
  ethoarena_wire)
add_executable(ethoarena-vision-adapter main.cpp)
target_link_libraries(ethoarena-vision-adapter PRIVATE ethoarena_vision_adapter)
