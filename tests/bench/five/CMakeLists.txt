# Google Benchmark of the FIVE engine: reference vs optimised paths in the same run, and fuzzylite 6
# (Debian libfuzzylite-dev) on an equivalent Takagi-Sugeno rule base when it is installed.
ethoarena_benchmark(five_bench SOURCES five_bench.cpp LIBS ethoarena_five)
if(TARGET five_bench)
  pkg_check_modules(FUZZYLITE QUIET IMPORTED_TARGET fuzzylite)
  if(FUZZYLITE_FOUND)
    target_link_libraries(five_bench PRIVATE PkgConfig::FUZZYLITE)
    target_compile_definitions(five_bench PRIVATE ETHOARENA_HAVE_FUZZYLITE=1)
  endif()
endif()
