ethoarena_benchmark(sst_bench SOURCES sst_bench.cpp LIBS ethoarena_sst)
if(NOT ETHOARENA_CORE_ONLY)
  # Real-time sense -> decide -> act latency through the real component processes, next to ddsperf.
  add_executable(sst_realtime_latency_bench realtime_latency_bench.cpp)
  target_link_libraries(sst_realtime_latency_bench PRIVATE ethoarena_interfaces ethoarena_runtime
    ethoarena_test_support fmt::fmt)
  target_compile_definitions(sst_realtime_latency_bench PRIVATE
    ETHOARENA_BIN_DIR="${CMAKE_BINARY_DIR}/bin" ETHOARENA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
