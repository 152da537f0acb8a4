if(ETHOARENA_CORE_ONLY OR NOT TARGET ethoarena_idl_sst)
  return()
endif()
add_executable(ethoarena-robot-bridge main.cpp robot_bridge.cpp)
target_link_libraries(ethoarena-robot-bridge PRIVATE ethoarena_ispace_io ethoarena_idl_ispace ethoarena_idl_sst
  ethoarena_runtime ethoarena_wire)
