# The distributed SST with dog brain, arena (+ observer) and devices in three network namespaces
# joined by a bridge: the same report as on loopback. Skips when namespaces cannot be created.
ethoarena_gtest(sst_netns_tests
  SOURCES netns_test.cpp
  LIBS ethoarena_cli_sst ethoarena_recording ethoarena_sst
  LABELS system
  PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE)
target_include_directories(sst_netns_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/sst)
add_dependencies(sst_netns_tests ethoarena-arena ethoarena-dog-brain ethoarena-console ethoarena-cyberdevice ethoarena-observer)
