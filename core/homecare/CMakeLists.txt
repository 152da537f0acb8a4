# The home-care monitoring system (dissertation 5.6.2): apartment and routine (scene file),
# resident, ultrasonic positioning and trilateration, Pioneer3-DX base, alert device, the robot's
# brain (core/automaton with scenes/homecare/rulebases), caregiver, the in-process run and report.
add_library(ethoarena_homecare
  src/apartment.cpp
  src/scene_file.cpp
  src/walls.cpp
  src/floor_plan.cpp
  src/home_world.cpp
  src/incident.cpp
  src/resident.cpp
  src/ultrasonic.cpp
  src/trilateration.cpp
  src/pioneer.cpp
  src/alert.cpp
  src/caregiver.cpp
  src/brain.cpp
  src/monitoring_run.cpp
  src/report.cpp
  src/ultrasonic_intake.cpp
  src/pioneer_sim.cpp
)
add_library(ethoarena::homecare ALIAS ethoarena_homecare)
target_include_directories(ethoarena_homecare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_homecare PUBLIC ethoarena_automaton ethoarena_common ethoarena_wire Eigen3::Eigen
  PRIVATE ethoarena_physics nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(ethoarena_homecare PRIVATE
  ETHOARENA_HOMECARE_SOURCE_SCENES="${CMAKE_SOURCE_DIR}/scenes")
