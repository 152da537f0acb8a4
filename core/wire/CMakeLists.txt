# Wire formats and serial framing of the Intelligent Space devices (vision system, robot). Pure C++:
# built in the core-only sanitizer/fuzz build too, so the .proto files under idl/wire/ are compiled here.
add_library(ethoarena_wire
  src/packet.cpp
  src/serial_framer.cpp
  src/vision_intake.cpp
  src/robot_control.cpp
  src/robot_sim.cpp)
add_library(ethoarena::wire ALIAS ethoarena_wire)
set(ethoarena_wire_protos ${CMAKE_SOURCE_DIR}/idl/wire/vision.proto ${CMAKE_SOURCE_DIR}/idl/wire/robot.proto)
target_sources(ethoarena_wire PRIVATE ${ethoarena_wire_protos})
set(ethoarena_wire_proto_dir ${CMAKE_CURRENT_BINARY_DIR}/proto)
file(MAKE_DIRECTORY ${ethoarena_wire_proto_dir})
protobuf_generate(TARGET ethoarena_wire LANGUAGE cpp APPEND_PATH
  PROTOS ${ethoarena_wire_protos}
  IMPORT_DIRS ${CMAKE_SOURCE_DIR}/idl/wire
  PROTOC_OUT_DIR ${ethoarena_wire_proto_dir})
# Generated code is not ours to warn about.
set_source_files_properties(${ethoarena_wire_proto_dir}/vision.pb.cc ${ethoarena_wire_proto_dir}/robot.pb.cc
  PROPERTIES COMPILE_OPTIONS "-w" GENERATED TRUE)
target_include_directories(ethoarena_wire PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${ethoarena_wire_proto_dir})
target_link_libraries(ethoarena_wire PUBLIC ethoarena_common PRIVATE protobuf::libprotobuf-lite yaml-cpp)
set_target_properties(ethoarena_wire PROPERTIES POSITION_INDEPENDENT_CODE ON)
