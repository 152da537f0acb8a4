# ethoarena_interfaces: the topic contracts (name, type, QoS: one TopicSpec per topic) of the SST and
# the Intelligent Space, the type registry entries tools print with, and the conversions between
# core/sst's (and core/homecare's) types and the IDL types. Every component and tool takes its topics from here.
add_library(ethoarena_interfaces STATIC src/sst_topics.cpp src/sst_convert.cpp src/sst_world_tick.cpp src/ispace_topics.cpp
  src/demo_topics.cpp src/homecare_convert.cpp src/homecare_topics.cpp src/known_types.cpp)
add_library(ethoarena::interfaces ALIAS ethoarena_interfaces)
target_include_directories(ethoarena_interfaces PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_interfaces PUBLIC ethoarena_runtime ethoarena_idl_sst ethoarena_idl_ispace ethoarena_idl_demo
  ethoarena_sst ethoarena_idl_homecare ethoarena_homecare)
