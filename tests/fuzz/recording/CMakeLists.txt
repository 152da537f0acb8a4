# The recording file reader (components/framework/recording, format part: no DDS).
find_package(ZLIB REQUIRED)
ethoarena_fuzz(fuzz_recording_reader SOURCES recording_reader_fuzz.cpp
  LIBS ethoarena_recording_format ethoarena_common ZLIB::ZLIB
  CORPUS ${CMAKE_SOURCE_DIR}/tests/data/recording/fuzz)
