# core/behaviours: behaviour components of the SST dog learned by FRIQ-learning (docs/friq.md,
# "Learned behaviour components"): learning environments made of the SST world (registered in the
# friq registry), success evaluation, and the export of a learned rule base as an FLL behaviour
# component with readable rules and plots. Sits above core/friq and core/sst.
add_library(ethoarena_behaviours
  src/sst_task.cpp
  src/approach_owner.cpp
  src/fetch_toy.cpp
  src/wait_at_door.cpp
  src/registration.cpp
  src/success.cpp
  src/policy_export.cpp)
add_library(ethoarena::behaviours ALIAS ethoarena_behaviours)
target_include_directories(ethoarena_behaviours PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_behaviours PUBLIC ethoarena_friq ethoarena_sst ethoarena_automaton
  ethoarena_five ethoarena_common PRIVATE fmt::fmt)
