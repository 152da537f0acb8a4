# The recording file reader (components/framework/recording, format part: no DDS).
ethoarena_fuzz(fuzz_recording_reader SOURCES recording_reader_fuzz.cpp
  LIBS ethoarena_recording_format ethoarena_common
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/recording/fuzz)
