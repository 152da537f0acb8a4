add_executable(ethoarena-ping main.cpp)
target_link_libraries(ethoarena-ping PRIVATE ethoarena_runtime)
