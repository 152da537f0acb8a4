# ethoarena-cyberdevice: a scripted or operator-driven participant (owner, stranger, toy).
add_library(ethoarena_cyberdevice STATIC src/cyberdevice_component.cpp)
target_include_directories(ethoarena_cyberdevice PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_cyberdevice PUBLIC ethoarena_sst ethoarena_interfaces ethoarena_runtime)
add_executable(ethoarena-cyberdevice main.cpp)
target_link_libraries(ethoarena-cyberdevice PRIVATE ethoarena_cyberdevice)
