# ethoarena-observer: core/sst's Observer as a DDS component.
add_library(ethoarena_observer STATIC src/observer_component.cpp)
target_include_directories(ethoarena_observer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_observer PUBLIC ethoarena_sst ethoarena_interfaces ethoarena_runtime)
add_executable(ethoarena-observer main.cpp)
target_link_libraries(ethoarena-observer PRIVATE ethoarena_observer)
