# ethoarena-ros2-bridge: the arena under ROS 2 names and standard message shapes (docs/interop.md).
add_library(ethoarena_ros2_bridge STATIC src/ros2_bridge_component.cpp)
target_include_directories(ethoarena_ros2_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_ros2_bridge PUBLIC ethoarena_interfaces ethoarena_idl_ros2 ethoarena_runtime
  PRIVATE ethoarena_render fmt::fmt)
add_executable(ethoarena-ros2-bridge main.cpp)
target_link_libraries(ethoarena-ros2-bridge PRIVATE ethoarena_ros2_bridge)
