if(ETHOARENA_CORE_ONLY)
  # The core-only (sanitizer/fuzz) build has no DDS and no GL: only the framework's DDS-free
  # libraries are built, so that their libFuzzer targets run under the sanitizers — the launch-file
  # parser (ethoarena_launch_file) and the recording file format (ethoarena_recording_format).
  add_subdirectory(framework/launch)
  add_subdirectory(framework/recording)
  add_subdirectory(console)  # only its DDS-free message protocol and token file (fuzzed)
  return()
endif()
ethoarena_add_subdirectories()
