# The recording file format (pure C++, also in the core-only sanitizer build).
ethoarena_gtest(recording_format_tests
  SOURCES format_test.cpp
  LIBS ethoarena_recording_format ethoarena_common fmt::fmt)
