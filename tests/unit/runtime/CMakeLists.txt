ethoarena_gtest(runtime_tests
  SOURCES parameters_test.cpp qos_test.cpp lifecycle_test.cpp liveness_test.cpp dds_test.cpp
    json_sample_test.cpp
  LIBS ethoarena_runtime ethoarena_interfaces)
