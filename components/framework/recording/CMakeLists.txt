# ethoarena_recording: `ethoarena record|replay` — the recording file format, the recorder and the
# replayer (docs/distributed.md, "Record and replay").
find_package(ZLIB REQUIRED)
add_library(ethoarena_recording STATIC src/recorder.cpp)
add_library(ethoarena::recording ALIAS ethoarena_recording)
target_include_directories(ethoarena_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_recording PUBLIC ethoarena_common ethoarena_runtime
  PRIVATE ethoarena_interfaces ethoarena_idl_recorder yaml-cpp fmt::fmt ZLIB::ZLIB)
