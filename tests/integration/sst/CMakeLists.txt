# Real processes on real DDS (loopback config, domain ids 50–99): the distributed SST, its launch
# file, the recorder and the lock-step replay.
ethoarena_gtest(sst_distributed_tests
  SOURCES distributed_test.cpp launch_file_test.cpp recorder_test.cpp replay_test.cpp bench_test.cpp
  LIBS ethoarena_cli_sst ethoarena_recording ethoarena_launch ethoarena_sst ethoarena_interfaces
    ethoarena_render ethoarena_runtime ethoarena_test_support fmt::fmt yaml-cpp
  LABELS integration
  PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
add_dependencies(sst_distributed_tests ethoarena ethoarena-arena ethoarena-dog-brain ethoarena-console ethoarena-cyberdevice ethoarena-observer)
