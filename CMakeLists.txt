cmake_minimum_required(VERSION 3.25)
project(ethoarena VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "FRI-based ethological models (FIVE, FRIQ-learning, Strange Situation Test) on Cyclone DDS")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(ETHOARENA_CORE_ONLY "Build only core/ libraries and their tests (no DDS, no GL)" OFF)
option(ETHOARENA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ETHOARENA_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(ETHOARENA_BENCH "Build benchmarks" ON)
option(ETHOARENA_TESTS "Build tests" ON)
# The Python package (python/, docs/python.md); off in sanitizer builds (an ASan extension module
# would need the runtime preloaded into python3) and core-only builds.
if(ETHOARENA_SANITIZE OR ETHOARENA_CORE_ONLY)
  set(ETHOARENA_PYTHON_DEFAULT OFF)
else()
  set(ETHOARENA_PYTHON_DEFAULT ON)
endif()
option(ETHOARENA_PYTHON "Build the Python package (pybind11)" ${ETHOARENA_PYTHON_DEFAULT})
set(ETHOARENA_FUZZ_SECONDS 15 CACHE STRING "Seconds each fuzz target runs under ctest")

add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>
                    $<$<COMPILE_LANGUAGE:CXX>:-Wno-missing-field-initializers>)
if(ETHOARENA_FUZZ)
  # Coverage counters in the libraries too, so the fuzzers are guided through the parsers they call.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(ETHOARENA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(EthoarenaHelpers)
include(EthoarenaDependencies)
include(EthoarenaIdl)

if(ETHOARENA_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

add_subdirectory(idl)
add_subdirectory(core)
add_subdirectory(components)  # core-only: just its DDS-free libraries (components/CMakeLists.txt)
if(ETHOARENA_PYTHON)
  add_subdirectory(python)
endif()
if(ETHOARENA_TESTS)
  add_subdirectory(tests)
endif()
