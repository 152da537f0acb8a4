# Intelligent Space over real loopback sockets and real pseudo-terminals (openpty).
ethoarena_gtest(ispace_io_tests
  SOURCES udp_test.cpp serial_link_test.cpp
  LIBS ethoarena_ispace_io ethoarena_wire
  LABELS integration)
