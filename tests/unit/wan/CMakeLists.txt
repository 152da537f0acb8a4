# The WAN router's impairment model (pure C++, seeded: deterministic; also in the core-only build).
ethoarena_gtest(wan_impairment_tests
  SOURCES impairment_test.cpp
  LIBS ethoarena_wan_impairment)
