ethoarena_gtest(homecare_tests
  SOURCES scene_file_test.cpp positioning_test.cpp pioneer_test.cpp floor_plan_test.cpp
          incident_test.cpp brain_test.cpp run_test.cpp links_test.cpp
          home_world_test.cpp
  LIBS ethoarena_homecare nlohmann_json::nlohmann_json
  PROPERTIES TIMEOUT 300)
# The functional targets over 30 days x 10 seeds: one CTest entry per seed so that they spread over
# the cores (docs/homecare.md, "What the tests establish").
ethoarena_gtest(homecare_target_tests
  SOURCES targets_test.cpp
  LIBS ethoarena_homecare
  PROPERTIES TIMEOUT 600)
