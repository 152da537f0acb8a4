if(ETHOARENA_CORE_ONLY)
  return()
endif()
ethoarena_benchmark(render_bench SOURCES render_bench.cpp LIBS ethoarena_render)
