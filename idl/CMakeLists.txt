# Schemas only: every folder turns its schema files into generated code (idlc C for DDS IDL, protoc
# C++ for protobuf) as one library target. No hand-written code lives here (docs/architecture.md).
add_subdirectory(wire)  # protobuf wire formats of external devices: pure C++, also in the core-only build
add_subdirectory(recorder)  # protobuf recording file format: pure C++, also in the core-only build
if(NOT ETHOARENA_CORE_ONLY)
  add_subdirectory(runtime)
  add_subdirectory(demo)
  add_subdirectory(sst)
  add_subdirectory(ispace)
  add_subdirectory(homecare)
  add_subdirectory(ros2_dds)  # ROS 2 message types of components/ros2_bridge (idl/ros2 is the ROS 2 package)
endif()
