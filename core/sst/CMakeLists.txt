# The Strange Situation Test dog (dissertation 5.4): world, scenario, dog model, observer, report.
add_library(ethoarena_sst
  src/world.cpp
  src/scenario.cpp
  src/humans.cpp
  src/profile.cpp
  src/dog_model.cpp
  src/observer.cpp
  src/report.cpp
  src/in_process_run.cpp
  src/individual.cpp
  src/statistics.cpp
  src/population.cpp
  src/nelder_mead.cpp
  src/fit.cpp
  src/profile_grid.cpp
  src/population_fit.cpp
  src/scene_inputs.cpp
  src/room.cpp
)
add_library(ethoarena::sst ALIAS ethoarena_sst)
target_include_directories(ethoarena_sst PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ethoarena_sst PUBLIC ethoarena_automaton ethoarena_common Eigen3::Eigen
  PRIVATE ethoarena_physics nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
target_compile_definitions(ethoarena_sst PRIVATE ETHOARENA_SST_SOURCE_SCENES="${CMAKE_SOURCE_DIR}/scenes")
