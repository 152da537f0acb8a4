# A project outside the ethoarena tree that uses the installed CMake package:
#   cmake -S examples/consumer -B /tmp/consumer -DCMAKE_PREFIX_PATH=<ethoarena prefix>
#   cmake --build /tmp/consumer && /tmp/consumer/ethoarena_consumer RULES.fll X [FRIQ_RULEBASE]
cmake_minimum_required(VERSION 3.25)
project(ethoarena_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(ethoarena 0.1 REQUIRED)

add_executable(ethoarena_consumer main.cpp)
target_link_libraries(ethoarena_consumer PRIVATE ethoarena::five ethoarena::friq)
