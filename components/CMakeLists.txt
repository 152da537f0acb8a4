if(ETHOARENA_CORE_ONLY)
  # The core-only (sanitizer/fuzz) build has no DDS and no GL, so no process and no framework
  # library can be built. The one exception is the launch-file parser (ethoarena_launch_file: YAML
  # in, a LaunchSpec out, no DDS), which framework/launch builds alone in this mode so that its
  # libFuzzer target (tests/fuzz/launch) runs under the sanitizers.
  add_subdirectory(framework/launch)
  return()
endif()
ethoarena_add_subdirectories()
