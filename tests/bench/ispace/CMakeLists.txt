# Intelligent Space benchmarks: adapter throughput (Google Benchmark) and the vision packet -> robot
# command latency through the real processes (a bench CLI). Numbers in docs/perf.md.
ethoarena_benchmark(ispace_bench SOURCES intake_bench.cpp LIBS ethoarena_wire)
if(NOT ETHOARENA_CORE_ONLY)
  target_link_libraries(ispace_bench PRIVATE ethoarena_ispace_io)
  target_compile_definitions(ispace_bench PRIVATE ETHOARENA_HAVE_ISPACE_IO=1)
  foreach(bench latency flood)
    add_executable(ispace_${bench}_bench ${bench}_bench.cpp)
    target_include_directories(ispace_${bench}_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/ispace)
    target_link_libraries(ispace_${bench}_bench PRIVATE ethoarena_ispace_io ethoarena_interfaces
      ethoarena_runtime ethoarena_wire ethoarena_test_support fmt::fmt)
    target_compile_definitions(ispace_${bench}_bench PRIVATE ETHOARENA_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
      ETHOARENA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endforeach()
endif()
