# DDS types of the Intelligent Space (vision adapter statistics, robot status).
if(ETHOARENA_CORE_ONLY)
  return()
endif()
idlc_generate(TARGET ethoarena_idl_ispace_c FILES ispace.idl WARNINGS no-implicit-extensibility)
add_library(ethoarena_idl_ispace STATIC src/topics.cpp)
add_library(ethoarena::idl_ispace ALIAS ethoarena_idl_ispace)
target_include_directories(ethoarena_idl_ispace PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  $<TARGET_PROPERTY:ethoarena_idl_ispace_c,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(ethoarena_idl_ispace PRIVATE ethoarena_idl_ispace_c PUBLIC ethoarena_runtime)
