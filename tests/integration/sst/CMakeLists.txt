# Real processes on real DDS (loopback config, domain ids 50–99): the distributed SST.
if(ETHOARENA_CORE_ONLY OR NOT TARGET ethoarena_arena)
  return()
endif()
ethoarena_gtest(sst_distributed_tests
  SOURCES distributed_test.cpp launch_file_test.cpp recorder_test.cpp
  LIBS ethoarena_system ethoarena_sst ethoarena_idl_sst ethoarena_render ethoarena_runtime
  LABELS integration
  PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
add_dependencies(sst_distributed_tests ethoarena-arena ethoarena-dog-brain ethoarena-cyberdevice ethoarena-observer)
