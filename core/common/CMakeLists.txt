add_library(ethoarena_common
  src/error.cpp
  src/svg.cpp
  src/staged_output.cpp
  src/printable.cpp
  src/sha256.cpp
  src/build_info.cpp
  src/key_value_text.cpp
  src/scenes_dir.cpp
  src/spawn.cpp
  src/text_lines.cpp)
add_library(ethoarena::common ALIAS ethoarena_common)
target_include_directories(ethoarena_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ethoarena_common PUBLIC fmt::fmt)
target_compile_definitions(ethoarena_common PUBLIC ETHOARENA_VERSION="${PROJECT_VERSION}")

# The commit reports record (build_info.hpp), captured at configure time; only build_info.cpp sees
# it, so a new commit recompiles that one file.
set(ethoarena_git_commit "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    OUTPUT_VARIABLE ethoarena_head OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE ethoarena_git_rc
    ERROR_QUIET)
  if(ethoarena_git_rc EQUAL 0 AND ethoarena_head)
    set(ethoarena_git_commit "${ethoarena_head}")
    execute_process(COMMAND ${GIT_EXECUTABLE} status --porcelain --untracked-files=no
      WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE ethoarena_git_status ERROR_QUIET)
    if(ethoarena_git_status)
      string(APPEND ethoarena_git_commit "-dirty")
    endif()
  endif()
endif()
set_source_files_properties(src/build_info.cpp PROPERTIES
  COMPILE_DEFINITIONS ETHOARENA_GIT_COMMIT="${ethoarena_git_commit}")
