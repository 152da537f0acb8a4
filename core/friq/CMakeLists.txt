# core/friq: FRIQ-learning (FIVE-based fuzzy Q-learning) with incremental rule-base construction,
# decremental reduction, Gymnasium-style environments and the discrete SARSA baseline.
add_library(ethoarena_friq
  src/universe.cpp
  src/environments.cpp
  src/problem.cpp
  src/rule_base.cpp
  src/q_function.cpp
  src/q_five_adapter.cpp
  src/learner.cpp
  src/reduction.cpp
  src/sarsa.cpp
  src/outputs.cpp)
add_library(ethoarena::friq ALIAS ethoarena_friq)
target_include_directories(ethoarena_friq PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_friq PUBLIC ethoarena_common PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
if(TARGET ethoarena_five)
  target_link_libraries(ethoarena_friq PUBLIC ethoarena_five)
  target_compile_definitions(ethoarena_friq PUBLIC ETHOARENA_FRIQ_HAS_FIVE=1)
endif()
