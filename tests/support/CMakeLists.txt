# Helpers shared by the integration and system tests (header-only): child processes with deadlines,
# scratch directories, the loopback DDS config.
add_library(ethoarena_test_support INTERFACE)
target_include_directories(ethoarena_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_test_support INTERFACE ethoarena::common)
add_subdirectory(wan_router)
