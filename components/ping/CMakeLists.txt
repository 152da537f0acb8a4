# ethoarena-ping: half of the component-to-component latency tool (docs/perf.md), also a fixture of
# the runtime's integration tests.
add_library(ethoarena_ping STATIC src/ping_component.cpp)
target_include_directories(ethoarena_ping PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_ping PUBLIC ethoarena_runtime PRIVATE ethoarena_interfaces fmt::fmt)
add_executable(ethoarena-ping main.cpp)
target_link_libraries(ethoarena-ping PRIVATE ethoarena_ping)
