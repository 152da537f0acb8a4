# ethoarena-pong: half of the component-to-component latency tool (docs/perf.md), also a fixture of
# the runtime's integration tests.
add_library(ethoarena_pong STATIC src/pong_component.cpp)
target_include_directories(ethoarena_pong PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_pong PUBLIC ethoarena_runtime PRIVATE ethoarena_interfaces fmt::fmt)
add_executable(ethoarena-pong main.cpp)
target_link_libraries(ethoarena-pong PRIVATE ethoarena_pong)
