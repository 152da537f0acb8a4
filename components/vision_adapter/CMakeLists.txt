if(ETHOARENA_CORE_ONLY OR NOT TARGET ethoarena_idl_sst)
  return()
endif()
add_executable(ethoarena-vision-adapter main.cpp vision_adapter.cpp)
target_link_libraries(ethoarena-vision-adapter PRIVATE ethoarena_ispace_io ethoarena_idl_ispace ethoarena_idl_sst
  ethoarena_runtime ethoarena_wire)
