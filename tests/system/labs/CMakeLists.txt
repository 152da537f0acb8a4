# Labs across a WAN (docs/labs.md): lab network namespaces joined by the user-space impairment
# router (tests/support/wan_router). Each test builds its own namespaces (prefix ea-wan-* / ea-lab-*)
# and DDS domains 200–209; they hold /tmp/ethoarena-netns.lock through RUN_SERIAL and skip without
# root. Run by hand: flock /tmp/ethoarena-netns.lock unshare -n sh -c 'ip link set lo up && ctest …'
ethoarena_gtest(wan_router_tests
  SOURCES router_test.cpp
  LIBS ethoarena_wan_router ethoarena_test_support nlohmann_json::nlohmann_json
  LABELS system
  PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE)
add_dependencies(wan_router_tests ethoarena-wan-router)
