add_executable(ethoarena-pong main.cpp)
target_link_libraries(ethoarena-pong PRIVATE ethoarena_runtime)
