# DDS types of the distributed Strange Situation Test (arena, dog brain, cyberdevices, observer).
# idlc generates C, compiled as C once into ethoarena_idl_sst together with the topic table
# (names, QoS, TopicType specialisations) every SST component shares.
if(ETHOARENA_CORE_ONLY)
  return()
endif()
idlc_generate(TARGET ethoarena_idl_sst_c FILES sst.idl WARNINGS no-implicit-extensibility)
add_library(ethoarena_idl_sst STATIC src/topics.cpp)
add_library(ethoarena::idl_sst ALIAS ethoarena_idl_sst)
target_include_directories(ethoarena_idl_sst PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  $<TARGET_PROPERTY:ethoarena_idl_sst_c,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(ethoarena_idl_sst PRIVATE ethoarena_idl_sst_c PUBLIC ethoarena_runtime)

# Conversions between core/sst's types and the IDL types (only once core/sst exists).
if(TARGET ethoarena_sst)
  add_library(ethoarena_sst_bridge STATIC src/convert.cpp)
  add_library(ethoarena::sst_bridge ALIAS ethoarena_sst_bridge)
  target_link_libraries(ethoarena_sst_bridge PUBLIC ethoarena_idl_sst ethoarena_sst)
endif()
