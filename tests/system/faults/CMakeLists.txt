# Faults in a running system (docs/safety.md): pauses (SIGSTOP/SIGCONT) and blocked main threads are
# survived, a hung component is killed after five heartbeat periods, and a distributed SST that lost
# a component says so in its report. Real processes on loopback DDS, domains 160–163; no namespaces.
add_executable(ethoarena-test-blocker blocker.cpp)
target_link_libraries(ethoarena-test-blocker PRIVATE ethoarena_runtime)

ethoarena_gtest(faults_system_tests
  SOURCES faults_test.cpp
  LIBS ethoarena_cli_sst ethoarena_launch ethoarena_sst ethoarena_interfaces ethoarena_runtime
    ethoarena_test_support fmt::fmt
  LABELS system
  PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
target_include_directories(faults_system_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/sst)
target_compile_definitions(faults_system_tests PRIVATE
  ETHOARENA_TEST_BLOCKER="$<TARGET_FILE:ethoarena-test-blocker>")
add_dependencies(faults_system_tests ethoarena-test-blocker ethoarena-arena ethoarena-dog-brain ethoarena-console
  ethoarena-cyberdevice ethoarena-observer)
