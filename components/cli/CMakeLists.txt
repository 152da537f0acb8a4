# The `ethoarena` CLI. Each area owns its <area>_commands.cpp and the library it links below;
# libraries that do not exist yet are skipped, so areas can land one at a time.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_commands.cpp)
add_executable(ethoarena main.cpp ${command_sources})
target_include_directories(ethoarena PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ethoarena PRIVATE
  ethoarena_common CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
  $<TARGET_NAME_IF_EXISTS:ethoarena_runtime>
  $<TARGET_NAME_IF_EXISTS:ethoarena_idl_sst>
  $<TARGET_NAME_IF_EXISTS:ethoarena_idl_ispace>
  $<TARGET_NAME_IF_EXISTS:ethoarena_launch>
  $<TARGET_NAME_IF_EXISTS:ethoarena_five>
  $<TARGET_NAME_IF_EXISTS:ethoarena_friq>
  $<TARGET_NAME_IF_EXISTS:ethoarena_automaton>
  $<TARGET_NAME_IF_EXISTS:ethoarena_sst>
  $<TARGET_NAME_IF_EXISTS:ethoarena_system>)
