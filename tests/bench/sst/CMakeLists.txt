ethoarena_benchmark(sst_bench SOURCES sst_bench.cpp LIBS ethoarena_sst)
