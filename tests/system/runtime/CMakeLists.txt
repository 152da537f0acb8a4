if(ETHOARENA_CORE_ONLY)
  return()
endif()
ethoarena_gtest(runtime_system_tests
  SOURCES netns_test.cpp
  LIBS ethoarena_runtime
  LABELS system
  PROPERTIES TIMEOUT 180)
target_include_directories(runtime_system_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/runtime)
add_dependencies(runtime_system_tests ethoarena-ping ethoarena-pong ethoarena)
