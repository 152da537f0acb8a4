if(ETHOARENA_CORE_ONLY)
  # The core-only (sanitizer/fuzz) build: only the framework's libraries that need no DDS.
  add_subdirectory(framework/recording)  # builds just ethoarena_recording_format there
  return()
endif()
ethoarena_add_subdirectories()
