# Transports of the Intelligent Space devices: UDP sockets, serial lines and pseudo-terminals (RAII over
# POSIX), and the robot links the bridge and the robot simulator speak over them. No DDS here.
add_library(ethoarena_ispace_io
  src/fd.cpp
  src/udp.cpp
  src/serial.cpp
  src/robot_link.cpp
  src/allow_list.cpp)
add_library(ethoarena::ispace_io ALIAS ethoarena_ispace_io)
target_include_directories(ethoarena_ispace_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ethoarena_ispace_io PUBLIC ethoarena_wire ethoarena_common PRIVATE util)
