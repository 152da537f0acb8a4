ethoarena_benchmark(friq_bench SOURCES friq_bench.cpp LIBS ethoarena_friq)
