# The operator console with real browsers and real processes (docs/console.md, "Tests"): headless
# Chromium driven by Selenium against a real real-time run (DDS domains 192, 193), and the access
# rules on a non-loopback address inside a private network namespace (domain 194); the home-care
# scene against a real real-time home-care run (domain 86).
find_program(ETHOARENA_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
find_program(ETHOARENA_CHROMEDRIVER chromedriver REQUIRED)
find_program(ETHOARENA_CHROMIUM chromium REQUIRED)
add_test(NAME console.BrowserDrivesARealRealTimeRun
  COMMAND ${ETHOARENA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/console_browser_test.py
          --bin ${CMAKE_BINARY_DIR}/bin --artefacts ${CMAKE_BINARY_DIR}/test-artefacts/console)
# unshare -n: a private network namespace with a veth interface for the non-loopback address.
add_test(NAME console.NonLoopbackNeedsTokensAndBadInputIsCounted
  COMMAND unshare -n sh -c "ip link set lo up && ip link add ea-console type veth peer name ea-peer && ip addr add 10.199.0.1/24 dev ea-console && ip link set ea-peer up && ip link set ea-console up && exec ${ETHOARENA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/console_access_test.py --bin ${CMAKE_BINARY_DIR}/bin")
set_tests_properties(console.BrowserDrivesARealRealTimeRun PROPERTIES
  LABELS integration TIMEOUT 240 RUN_SERIAL TRUE)
set_tests_properties(console.NonLoopbackNeedsTokensAndBadInputIsCounted PROPERTIES
  LABELS integration TIMEOUT 120)
add_test(NAME console.HomecarePageShowsTheApartmentAndTriggersIncidents
  COMMAND ${ETHOARENA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/homecare_console_test.py
          --bin ${CMAKE_BINARY_DIR}/bin --artefacts ${CMAKE_BINARY_DIR}/test-artefacts/console)
set_tests_properties(console.HomecarePageShowsTheApartmentAndTriggersIncidents PROPERTIES
  LABELS integration TIMEOUT 120 RUN_SERIAL TRUE)
