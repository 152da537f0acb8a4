# ethoarena_launch_file: the launch-file parser (docs/launch.md): YAML text → LaunchSpec, bounded
# and checked. It depends on core/common, yaml-cpp and fmt only (no DDS), so the core-only
# sanitizer build compiles it too (components/CMakeLists.txt) and fuzzes it (tests/fuzz/launch).
add_library(ethoarena_launch_file STATIC src/launch_file.cpp src/labs.cpp)
add_library(ethoarena::launch_file ALIAS ethoarena_launch_file)
target_include_directories(ethoarena_launch_file PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_launch_file PUBLIC ethoarena_common
  PRIVATE yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
if(ETHOARENA_CORE_ONLY)
  return()
endif()

# ethoarena_launch: the process supervisor behind `ethoarena launch` (heartbeats over DDS), on the
# parser above.
add_library(ethoarena_launch STATIC src/launcher.cpp)
add_library(ethoarena::launch ALIAS ethoarena_launch)
target_include_directories(ethoarena_launch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_launch PUBLIC ethoarena_launch_file ethoarena_runtime
  PRIVATE yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
