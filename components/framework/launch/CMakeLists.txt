# ethoarena_launch: declarative YAML launch files (docs/launch.md) and the process supervisor behind
# `ethoarena launch`.
add_library(ethoarena_launch STATIC src/launch_file.cpp src/launcher.cpp)
add_library(ethoarena::launch ALIAS ethoarena_launch)
target_include_directories(ethoarena_launch PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_launch PUBLIC ethoarena_runtime PRIVATE yaml-cpp fmt::fmt nlohmann_json::nlohmann_json)
