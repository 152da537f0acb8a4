# Small helpers so that each module's CMakeLists stays a few lines long.

# Adds every immediate sub-directory of the current source dir that has a CMakeLists.txt.
# Modules find each other by target name, so the order does not matter.
function(ethoarena_add_subdirectories)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child IN LISTS children)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()

# ethoarena_gtest(<name> SOURCES ... LIBS ... [LABELS ...] [PROPERTIES ...])
# A GoogleTest executable whose tests are discovered into CTest. Binaries go to <build>/bin.
function(ethoarena_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} ethoarena_test_support GTest::gtest
    GTest::gtest_main GTest::gmock)
  if(ETHOARENA_SANITIZE)
    set(sanitized 1)
  else()
    set(sanitized 0)
  endif()
  # A test's own code is glue around the libraries it checks (those keep the build's -O3 / -O2):
  # -O1 compiles the GoogleTest-heavy sources about a third faster, and GoogleTest/GoogleMock are
  # parsed once per test executable (a precompiled header), which CI's time budget needs.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O1>)
  list(LENGTH ARG_SOURCES source_count)
  if(source_count GREATER 1)
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <gmock/gmock.h>)
  endif()
  target_compile_definitions(${name} PRIVATE
    ETHOARENA_SANITIZED_BUILD=${sanitized}
    ETHOARENA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ETHOARENA_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
    ETHOARENA_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${ARG_LABELS}" ${ARG_PROPERTIES})
endfunction()

# ethoarena_fuzz(<name> SOURCES ... LIBS ... [CORPUS dir])
# A libFuzzer target, run for ETHOARENA_FUZZ_SECONDS under CTest (label "fuzz").
function(ethoarena_fuzz name)
  cmake_parse_arguments(ARG "" "CORPUS" "SOURCES;LIBS" ${ARGN})
  if(NOT ETHOARENA_FUZZ)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(corpus_args)
  if(ARG_CORPUS)
    # libFuzzer writes new inputs into the first corpus dir: give it a scratch copy, keep the seeds read-only.
    set(work ${CMAKE_BINARY_DIR}/fuzz-corpus/${name})
    set(corpus_args ${work} ${ARG_CORPUS})
    file(MAKE_DIRECTORY ${work})
  endif()
  add_test(NAME fuzz.${name}
    COMMAND ${name} -max_total_time=${ETHOARENA_FUZZ_SECONDS} -timeout=5 -rss_limit_mb=2048 ${corpus_args})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
endfunction()

# ethoarena_benchmark(<name> SOURCES ... LIBS ...): a Google Benchmark binary (not a test).
function(ethoarena_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  if(NOT ETHOARENA_BENCH)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE ETHOARENA_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data"
    ETHOARENA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endfunction()
