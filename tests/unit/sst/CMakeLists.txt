ethoarena_gtest(sst_tests
  SOURCES world_test.cpp scenario_test.cpp profile_test.cpp observer_test.cpp run_test.cpp
          published_example_test.cpp findings_test.cpp sweep_test.cpp bad_input_test.cpp
          world_tracking_test.cpp degraded_report_test.cpp provenance_test.cpp report_figures_test.cpp room_test.cpp
          monotone_factors_test.cpp population_test.cpp fit_test.cpp
  LIBS ethoarena_sst nlohmann_json::nlohmann_json
  PROPERTIES TIMEOUT 300)
