# `cmake --install build [--prefix P]` installs the core libraries (common, five, friq, automaton,
# sst) with their headers as the CMake package `ethoarena`:
#   find_package(ethoarena 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE ethoarena::five ethoarena::friq)
# plus the SST scenes (share/ethoarena/scenes, where find_scenes_dir looks) and, when built, the
# Python package (python/CMakeLists.txt). Component "devel" is the C++ part alone.
# examples/consumer is a project outside the tree that uses the package; tests/install builds and
# runs it against a staged install (CTest install.consumer).
include(CMakePackageConfigHelpers)

set(ETHOARENA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/ethoarena)
set(ETHOARENA_EXPORTED_LIBS common five friq automaton physics sst)
foreach(lib IN LISTS ETHOARENA_EXPORTED_LIBS)
  # The installed targets are ethoarena::<lib>, the names of the build tree's ALIAS targets.
  set_target_properties(ethoarena_${lib} PROPERTIES EXPORT_NAME ${lib})
  install(TARGETS ethoarena_${lib} EXPORT ethoarenaTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/core/${lib}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          COMPONENT devel FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(EXPORT ethoarenaTargets NAMESPACE ethoarena:: DESTINATION ${ETHOARENA_CMAKE_DIR}
        COMPONENT devel)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/install/ethoarenaConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/ethoarenaConfig.cmake INSTALL_DESTINATION ${ETHOARENA_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/ethoarenaConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/ethoarenaConfig.cmake
              ${CMAKE_BINARY_DIR}/cmake/ethoarenaConfigVersion.cmake
        DESTINATION ${ETHOARENA_CMAKE_DIR} COMPONENT devel)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/ethoarena/scenes
        COMPONENT devel)

if(ETHOARENA_TESTS AND NOT ETHOARENA_SANITIZE AND NOT ETHOARENA_FUZZ)
  # Install the devel component into a fresh stage, then configure, build and run
  # examples/consumer against it (tests/install/consumer_test.cmake). Not in sanitizer or fuzz
  # builds: their libraries need the sanitizer runtime a plain consumer does not link.
  add_test(NAME install.consumer
           COMMAND ${CMAKE_COMMAND}
             -DBUILD_DIR=${CMAKE_BINARY_DIR}
             -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
             -DWORK_DIR=${CMAKE_BINARY_DIR}/install-test
             -DGENERATOR=${CMAKE_GENERATOR}
             -DCXX=${CMAKE_CXX_COMPILER}
             -P ${CMAKE_SOURCE_DIR}/tests/install/consumer_test.cmake)
  set_tests_properties(install.consumer PROPERTIES LABELS integration TIMEOUT 600)
endif()
