# Google Benchmark of the FIVE engine: reference vs optimised paths in the same run, and fuzzylite 6
# (Debian libfuzzylite-dev, a dependency in deploy/packages.txt) on an equivalent Takagi-Sugeno rule
# base.
ethoarena_benchmark(five_bench SOURCES five_bench.cpp LIBS ethoarena_five)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)
target_link_libraries(five_bench PRIVATE PkgConfig::FUZZYLITE)
target_compile_definitions(five_bench PRIVATE ETHOARENA_HAVE_FUZZYLITE=1)
