# ethoarena_runtime: RAII over the Cyclone DDS C API, QoS presets, lifecycle, parameters, heartbeat,
# clock. Every component process links it.
add_library(ethoarena_runtime STATIC
  src/clock.cpp
  src/component.cpp
  src/dds_error.cpp
  src/heartbeat.cpp
  src/introspection.cpp
  src/json_fields.cpp
  src/lifecycle.cpp
  src/liveness.cpp
  src/parameters.cpp
  src/participant.cpp
  src/qos.cpp
  src/reader.cpp
  src/serialized_reader.cpp
  src/serialized_sample.cpp
  src/serialized_writer.cpp
  src/signals.cpp
  src/type_registry.cpp
  src/waitset.cpp)
add_library(ethoarena::runtime ALIAS ethoarena_runtime)
target_include_directories(ethoarena_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_runtime PRIVATE yaml-cpp CLI11::CLI11
  PUBLIC ethoarena_idl_runtime ethoarena_common CycloneDDS::ddsc fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
# The default DDS configuration when $CYCLONEDDS_URI is not set and none is found next to the
# running executable (runtime::default_dds_config).
set_source_files_properties(src/participant.cpp PROPERTIES COMPILE_DEFINITIONS
  ETHOARENA_DEFAULT_DDS_CONFIG="${CMAKE_SOURCE_DIR}/deploy/cyclonedds/loopback.xml")
