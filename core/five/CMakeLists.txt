# FIVE fuzzy rule interpolation engine (see README.md).
add_library(ethoarena_five
  src/colon.cpp
  src/universe.cpp
  src/scaling.cpp
  src/vague_environment.cpp
  src/rule_base.cpp
  src/reference.cpp
  src/conclusion.cpp
  src/kernels.cpp
  src/reasoner.cpp
  src/conclusion_table.cpp
  src/fll.cpp
  src/rule_table.cpp
  src/plot.cpp
  src/bench.cpp)
add_library(ethoarena::five ALIAS ethoarena_five)
target_include_directories(ethoarena_five PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ethoarena_five PUBLIC ethoarena_common)
# sqrt without errno lets the compiler vectorise the distance kernels; results are unchanged for the
# non-negative arguments the kernels pass. The hot kernels (include/ethoarena/five/kernels.hpp) are
# multi-versioned (AVX2/AVX-512/baseline) and picked at run time. Libraries that combine kernel
# results bit-exactly (core/friq's Q model) compile with ETHOARENA_FIVE_KERNEL_FLAGS too.
set(ETHOARENA_FIVE_KERNEL_FLAGS -fno-math-errno -ffp-contract=off CACHE INTERNAL
    "Compile flags of FIVE's kernels and of the code that combines their results")
target_compile_options(ethoarena_five PRIVATE ${ETHOARENA_FIVE_KERNEL_FLAGS})
