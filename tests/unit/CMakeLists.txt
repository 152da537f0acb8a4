# Unit tests of core/ (also in the core-only sanitizer build) and of the framework libraries.
foreach(area common five friq automaton sst homecare wire recording console behaviours wan)
  add_subdirectory(${area})
endforeach()
if(NOT ETHOARENA_CORE_ONLY)
  foreach(area runtime render arena ispace)
    add_subdirectory(${area})
  endforeach()
endif()
