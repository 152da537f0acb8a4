if(ETHOARENA_CORE_ONLY)
  return()
endif()
ethoarena_gtest(launch_integration_tests
  SOURCES launch_integration_test.cpp
  LIBS ethoarena_launch
  LABELS integration
  PROPERTIES TIMEOUT 120)
target_include_directories(launch_integration_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/runtime)
add_dependencies(launch_integration_tests ethoarena-ping ethoarena-pong ethoarena)
