ethoarena_gtest(runtime_integration_tests
  SOURCES runtime_integration_test.cpp
  LIBS ethoarena_runtime ethoarena_interfaces ethoarena_test_support
  LABELS integration
  PROPERTIES TIMEOUT 120)
# The tests spawn these binaries.
add_dependencies(runtime_integration_tests ethoarena-ping ethoarena-pong ethoarena)
