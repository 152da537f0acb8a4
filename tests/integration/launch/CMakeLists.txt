if(ETHOARENA_CORE_ONLY)
  return()
endif()
ethoarena_gtest(launch_integration_tests
  SOURCES launch_integration_test.cpp
  LIBS ethoarena_launch ethoarena_test_support
  LABELS integration
  PROPERTIES TIMEOUT 120)
add_dependencies(launch_integration_tests ethoarena-ping ethoarena-pong ethoarena)
