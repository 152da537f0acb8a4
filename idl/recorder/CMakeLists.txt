# The recorder's file format: length-delimited protobuf records (see recording.proto).
if(ETHOARENA_CORE_ONLY)
  return()
endif()
add_library(ethoarena_idl_recorder STATIC ${CMAKE_CURRENT_SOURCE_DIR}/recording.proto)
set(recorder_proto_dir ${CMAKE_CURRENT_BINARY_DIR}/proto)
file(MAKE_DIRECTORY ${recorder_proto_dir})
protobuf_generate(TARGET ethoarena_idl_recorder LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${recorder_proto_dir})
set_source_files_properties(${recorder_proto_dir}/recording.pb.cc PROPERTIES COMPILE_OPTIONS "-w" GENERATED TRUE)
target_include_directories(ethoarena_idl_recorder PUBLIC ${recorder_proto_dir})
set_target_properties(ethoarena_idl_recorder PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(ethoarena_idl_recorder PUBLIC protobuf::libprotobuf)
