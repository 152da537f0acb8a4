# Intelligent Space benchmarks: adapter throughput (Google Benchmark) and the vision packet -> robot
# command latency through the real processes (a bench CLI). Numbers in docs/perf.md.
if(NOT ETHOARENA_BENCH)
  return()
endif()
ethoarena_benchmark(ispace_bench SOURCES intake_bench.cpp LIBS ethoarena_wire $<TARGET_NAME_IF_EXISTS:ethoarena_ispace_io>)
if(TARGET ethoarena_ispace_io)
  target_compile_definitions(ispace_bench PRIVATE ETHOARENA_HAVE_ISPACE_IO=1)
endif()
if(NOT ETHOARENA_CORE_ONLY AND TARGET ethoarena_idl_sst)
  add_executable(ispace_latency_bench latency_bench.cpp)
  target_include_directories(ispace_latency_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/ispace)
  target_link_libraries(ispace_latency_bench PRIVATE ethoarena_ispace_io ethoarena_idl_sst ethoarena_runtime
    ethoarena_wire ethoarena_test_support fmt::fmt)
  target_compile_definitions(ispace_latency_bench PRIVATE ETHOARENA_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
    ETHOARENA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_executable(ispace_flood_bench flood_bench.cpp)
  target_include_directories(ispace_flood_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/ispace)
  target_link_libraries(ispace_flood_bench PRIVATE ethoarena_ispace_io ethoarena_idl_ispace ethoarena_runtime
    ethoarena_wire ethoarena_test_support fmt::fmt)
  target_compile_definitions(ispace_flood_bench PRIVATE ETHOARENA_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
    ETHOARENA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
