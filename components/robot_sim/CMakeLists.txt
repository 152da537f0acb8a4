if(ETHOARENA_CORE_ONLY OR NOT TARGET ethoarena_idl_sst)
  return()
endif()
add_executable(ethoarena-robot-sim main.cpp robot_sim_component.cpp)
target_link_libraries(ethoarena-robot-sim PRIVATE ethoarena_ispace_io ethoarena_idl_ispace ethoarena_idl_sst
  ethoarena_runtime ethoarena_wire)
