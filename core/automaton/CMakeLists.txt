# The FRI fuzzy automaton (dissertation 5.3). The FLL adapter needs core/five; the genexes keep the
# tree configurable while five lands (directories are added in alphabetical order).
add_library(ethoarena_automaton
  src/automaton.cpp
  src/fusion.cpp
  $<$<TARGET_EXISTS:ethoarena_five>:${CMAKE_CURRENT_SOURCE_DIR}/src/five_transition.cpp>)
add_library(ethoarena::automaton ALIAS ethoarena_automaton)
target_include_directories(ethoarena_automaton PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_automaton PUBLIC ethoarena_common Eigen3::Eigen fmt::fmt
  $<TARGET_NAME_IF_EXISTS:ethoarena_five>)
