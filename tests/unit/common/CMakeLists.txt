ethoarena_gtest(common_tests
  SOURCES error_test.cpp svg_test.cpp staged_output_test.cpp printable_test.cpp sha256_test.cpp
    spawn_test.cpp text_lines_test.cpp
  LIBS ethoarena_common ethoarena_test_support)
