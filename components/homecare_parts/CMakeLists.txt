# The home-care monitoring system as processes (docs/homecare.md, "Distributed"): the classes are the
# library ethoarena_homecare_parts, which the tests drive directly (tests/unit/ispace,
# tests/integration/homecare); each apps/*.cpp
# only runs one of them as a process.
add_library(ethoarena_homecare_parts STATIC
  src/run_parameters.cpp
  src/step_part.cpp
  src/resident_part.cpp
  src/caregiver_part.cpp
  src/brain_part.cpp
  src/ultrasonic_sim_part.cpp
  src/ultrasonic_adapter_part.cpp
  src/pioneer_bridge_part.cpp
  src/pioneer_sim_part.cpp
  src/monitor_part.cpp)
target_include_directories(ethoarena_homecare_parts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_homecare_parts PUBLIC ethoarena_homecare ethoarena_interfaces
  ethoarena_runtime ethoarena_ispace_io ethoarena_wire PRIVATE fmt::fmt)
foreach(app monitor:ethoarena-homecare-monitor resident:ethoarena-homecare-resident
    caregiver:ethoarena-homecare-caregiver brain:ethoarena-homecare-brain
    ultrasonic_sim:ethoarena-ultrasonic-sim ultrasonic_adapter:ethoarena-ultrasonic-adapter
    pioneer_bridge:ethoarena-pioneer-bridge pioneer_sim:ethoarena-pioneer-sim)
  string(REPLACE ":" ";" parts ${app})
  list(GET parts 0 source)
  list(GET parts 1 exe)
  add_executable(${exe} apps/${source}.cpp)
  target_link_libraries(${exe} PRIVATE ethoarena_homecare_parts)
endforeach()
