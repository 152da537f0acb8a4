ethoarena_gtest(runtime_system_tests
  SOURCES netns_test.cpp
  LIBS ethoarena_runtime ethoarena_test_support
  LABELS system
  PROPERTIES TIMEOUT 180)
add_dependencies(runtime_system_tests ethoarena-ping ethoarena-pong ethoarena)
