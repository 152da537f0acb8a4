# tests/unit/<area>   GoogleTest, fast, in-process (label "unit")
# tests/integration   real processes on real DDS, loopback config, one domain id per test (label "integration")
# tests/system        network namespaces as hosts, docker-compose validation (label "system")
# tests/fuzz          libFuzzer targets for every parser and decoder (label "fuzz", only with ETHOARENA_FUZZ)
# tests/interop       other DDS implementations (Fast DDS) and ROS 2 names against a real run (label "interop")
# tests/browser       the operator console in headless Chromium (Selenium) against real runs (label "integration")
# tests/support       header-only helpers for process-level tests (ethoarena_test_support)
# tests/bench         Google Benchmark binaries and bench CLIs (not tests)
add_subdirectory(support)
foreach(group unit fuzz bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${group})
    add_subdirectory(${group})
  endif()
endforeach()
if(NOT ETHOARENA_CORE_ONLY)
  foreach(group integration system interop browser)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${group})
      add_subdirectory(${group})
    endif()
  endforeach()
endif()

# The layer rule of docs/architecture.md: the tree passes, and a tree with an upward include, code
# under idl/ and a cross-process include fails (so the check itself is known to work).
add_test(NAME layers.IncludesPointDownwards
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/CheckLayers.cmake)
add_test(NAME layers.UpwardIncludesAreFound
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/tests/data/layers/upward
          -P ${CMAKE_SOURCE_DIR}/cmake/CheckLayers.cmake)
set_tests_properties(layers.UpwardIncludesAreFound PROPERTIES
  PASS_REGULAR_EXPRESSION "4 layer violation")
set_tests_properties(layers.IncludesPointDownwards layers.UpwardIncludesAreFound PROPERTIES LABELS unit)
