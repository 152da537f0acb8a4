# ethoarena-arena: the World of the distributed SST, its lock-step clock and the offscreen camera,
# and the Intelligent Space mode (bodies that follow observed poses).
add_library(ethoarena_arena STATIC src/arena_sim.cpp src/scene_view.cpp src/body_tracker.cpp
  src/tracked_bodies.cpp src/arena_component.cpp)
target_include_directories(ethoarena_arena PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_arena PUBLIC ethoarena_sst ethoarena_interfaces ethoarena_render
  ethoarena_runtime)
add_executable(ethoarena-arena main.cpp)
target_link_libraries(ethoarena-arena PRIVATE ethoarena_arena)
