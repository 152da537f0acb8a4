# The recording file format (ethoarena_recording_format: pure C++, protobuf + zlib, also in the
# core-only build for its fuzz target), and `ethoarena record|replay`'s recorder and replayer on
# the runtime's type-erased entities (ethoarena_recording). docs/distributed.md, "Record and
# replay".
find_package(ZLIB REQUIRED)
add_library(ethoarena_recording_format STATIC src/format.cpp)
add_library(ethoarena::recording_format ALIAS ethoarena_recording_format)
target_include_directories(ethoarena_recording_format PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_recording_format PUBLIC ethoarena_common
  PRIVATE ethoarena_idl_recorder fmt::fmt ZLIB::ZLIB)
if(ETHOARENA_CORE_ONLY)
  return()
endif()
add_library(ethoarena_recording STATIC src/recordable.cpp src/recorder.cpp src/replayer.cpp)
add_library(ethoarena::recording ALIAS ethoarena_recording)
target_include_directories(ethoarena_recording PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_recording PUBLIC ethoarena_recording_format ethoarena_common
  ethoarena_runtime PRIVATE ethoarena_interfaces fmt::fmt)
