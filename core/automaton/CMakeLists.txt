# The FRI fuzzy automaton (dissertation 5.3): states, FIVE-based transitions (FLL rule bases), fusion.
add_library(ethoarena_automaton src/automaton.cpp src/fusion.cpp src/five_transition.cpp
  src/model_file.cpp)
add_library(ethoarena::automaton ALIAS ethoarena_automaton)
target_include_directories(ethoarena_automaton PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ethoarena_automaton PUBLIC ethoarena_common ethoarena_five Eigen3::Eigen fmt::fmt)
