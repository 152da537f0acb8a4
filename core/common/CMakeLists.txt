add_library(ethoarena_common
  src/error.cpp
  src/svg.cpp
  src/staged_output.cpp
  src/printable.cpp
  src/scenes_dir.cpp)
add_library(ethoarena::common ALIAS ethoarena_common)
target_include_directories(ethoarena_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_common PUBLIC fmt::fmt)
target_compile_definitions(ethoarena_common PUBLIC ETHOARENA_VERSION="${PROJECT_VERSION}")
