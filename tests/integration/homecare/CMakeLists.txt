# Real processes on real DDS (loopback config, domain ids 150–159 and 85) and real UDP: the distributed
# home-care run (deploy/launch/homecare.yaml) against the in-process one.
ethoarena_gtest(homecare_distributed_tests
  SOURCES distributed_test.cpp
  LIBS ethoarena_cli_sst ethoarena_homecare ethoarena_test_support
  LABELS integration
  PROPERTIES TIMEOUT 120)
add_dependencies(homecare_distributed_tests ethoarena ethoarena-homecare-monitor
  ethoarena-homecare-resident ethoarena-homecare-caregiver ethoarena-homecare-brain
  ethoarena-ultrasonic-sim ethoarena-ultrasonic-adapter ethoarena-pioneer-bridge ethoarena-pioneer-sim
  ethoarena-console)  # homecare.yaml names the (optional) console
