# ethoarena_system: the recorder (`ethoarena record|replay`) and the distributed SST run, which is a
# launch of deploy/launch/sst.yaml by components/launch with the SST's variables filled in.
if(ETHOARENA_CORE_ONLY)
  return()
endif()
find_package(ZLIB REQUIRED)
add_library(ethoarena_system STATIC src/sst_distributed.cpp src/recorder.cpp)
target_include_directories(ethoarena_system PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_system PUBLIC ethoarena_common ethoarena_runtime ethoarena_launch PRIVATE ethoarena_idl_sst ethoarena_idl_recorder yaml-cpp fmt::fmt ZLIB::ZLIB)
target_compile_definitions(ethoarena_system PRIVATE ETHOARENA_LAUNCH_DIR="${CMAKE_SOURCE_DIR}/deploy/launch")
