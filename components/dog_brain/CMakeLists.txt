# ethoarena-dog-brain: core/sst's DogModel as a DDS component.
add_library(ethoarena_dog_brain STATIC src/dog_brain_component.cpp)
target_include_directories(ethoarena_dog_brain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_dog_brain PUBLIC ethoarena_sst ethoarena_interfaces ethoarena_runtime)
add_executable(ethoarena-dog-brain main.cpp)
target_link_libraries(ethoarena-dog-brain PRIVATE ethoarena_dog_brain)
