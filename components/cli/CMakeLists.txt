# The `ethoarena` CLI process: main.cpp and one <area>_commands.cpp per area registering its verbs.
# ethoarena_cli_sst is the distributed SST run (`sst run`): a launch of deploy/launch/sst.yaml with
# the SST's variables filled in, and `homecare run --distributed` (deploy/launch/homecare.yaml);
# tests drive them directly.
add_library(ethoarena_cli_sst STATIC src/sst_distributed.cpp src/sst_bench.cpp src/homecare_distributed.cpp)
target_include_directories(ethoarena_cli_sst PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_cli_sst PUBLIC ethoarena_common ethoarena_runtime ethoarena_launch ethoarena_sst
  ethoarena_homecare PRIVATE ethoarena_interfaces yaml-cpp fmt::fmt)
target_compile_definitions(ethoarena_cli_sst PRIVATE ETHOARENA_LAUNCH_DIR="${CMAKE_SOURCE_DIR}/deploy/launch")

file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_commands.cpp)
add_executable(ethoarena main.cpp ${command_sources} src/friq_export.cpp
  src/homecare_commands.cpp src/sst_population.cpp src/sst_fit.cpp)
target_include_directories(ethoarena PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ethoarena PRIVATE ethoarena_cli_sst ethoarena_recording ethoarena_interfaces
  ethoarena_launch ethoarena_runtime ethoarena_five ethoarena_friq ethoarena_behaviours ethoarena_automaton ethoarena_sst
  ethoarena_common ethoarena_homecare CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
  ethoarena_security)
# Build time (CI's budget, docs/perf.md "CI time"): CLI11, nlohmann/json and fmt are parsed once
# for all the CLI's sources, and the command tables (argument handling only; the work is done in
# the -O3 libraries) compile at -O1.
target_precompile_headers(ethoarena PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <fmt/format.h>)
set_source_files_properties(main.cpp ${command_sources} TARGET_DIRECTORY ethoarena PROPERTIES
  COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)
