# core/friq: FRIQ-learning (FIVE-based fuzzy Q-learning) with incremental rule-base construction,
# decremental reduction, Gymnasium-style environments and the discrete SARSA baseline.
add_library(ethoarena_friq
  src/q_model.cpp
  src/presets.cpp
  src/bench.cpp
  src/spaces.cpp
  src/environments.cpp
  src/registry.cpp
  src/problem.cpp
  src/rule_base.cpp
  src/q_function.cpp
  src/learner.cpp
  src/hyperparameters.cpp
  src/reduction.cpp
  src/sarsa.cpp
  src/outputs.cpp)
add_library(ethoarena::friq ALIAS ethoarena_friq)
target_include_directories(ethoarena_friq PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# friq::QModel (src/q_model.cpp) is built on FIVE's public kernels and compiled with their flags so
# its sums stay bit-identical to FIVE's reference path.
set_source_files_properties(src/q_model.cpp PROPERTIES COMPILE_OPTIONS "${ETHOARENA_FIVE_KERNEL_FLAGS}")
target_link_libraries(ethoarena_friq PUBLIC ethoarena_common ethoarena_five PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
