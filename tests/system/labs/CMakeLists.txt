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

# The distributed SST over three secured labs through the router (40 ms RTT, 2 % loss), lock-step
# (in-process report), real time (within tolerances; a remote lab's recorder misses no world
# update) and a 6 s partition of the device lab (report marks the outage); brief.scenario (21 s).
ethoarena_gtest(sst_labs_tests
  SOURCES sst_labs_test.cpp
  LIBS ethoarena_cli_sst ethoarena_security ethoarena_launch_file ethoarena_wan_router
    ethoarena_recording ethoarena_sst ethoarena_interfaces ethoarena_test_support nlohmann_json::nlohmann_json
  LABELS system
  PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
target_include_directories(sst_labs_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/sst)
add_dependencies(sst_labs_tests ethoarena-arena ethoarena-dog-brain ethoarena-cyberdevice
  ethoarena-observer ethoarena-wan-router ethoarena-lab-agent)

# A test participant (writes poses/dog commands with an id, counts what it reads) for the labs
# security tests; not installed.
add_executable(ethoarena-lab-agent lab_agent.cpp)
target_link_libraries(ethoarena-lab-agent PRIVATE ethoarena_interfaces ethoarena_runtime
  ethoarena_common nlohmann_json::nlohmann_json)

# DDS Security between labs: certified labs talk, a device lab cannot drive the dog, participants
# without our CA see and inject nothing, an expired certificate is refused, no plaintext on the link.
ethoarena_gtest(lab_security_tests
  SOURCES lab_security_test.cpp
  LIBS ethoarena_cli_sst ethoarena_security ethoarena_launch_file ethoarena_wan_router
    ethoarena_sst ethoarena_test_support nlohmann_json::nlohmann_json
  LABELS system
  PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
target_include_directories(lab_security_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/sst)
add_dependencies(lab_security_tests ethoarena-lab-agent ethoarena-wan-router ethoarena
  ethoarena-ping ethoarena-pong)

# A remote lab opens the arena lab's operator console across the router (40 ms RTT): HTTPS and wss
# with its token, live state; no token / plain HTTP refused (DDS domain 210). Python: the console
# tests' WebSocket client (tests/browser/console_ws.py) over TLS. Exit 77 = skipped (not root).
find_program(ETHOARENA_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME labs.RemoteLabOpensTheConsoleOverTls
  COMMAND ${ETHOARENA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/console_remote_lab_test.py
          --bin ${CMAKE_BINARY_DIR}/bin --source ${CMAKE_SOURCE_DIR})
set_tests_properties(labs.RemoteLabOpensTheConsoleOverTls PROPERTIES
  LABELS system TIMEOUT 60 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

# deploy/docker-compose.labs.yml (one network per lab, the labs meeting on `wan`) is valid compose.
find_program(ETHOARENA_DOCKER_COMPOSE docker-compose)
if(ETHOARENA_DOCKER_COMPOSE)
  add_test(NAME labs.DockerComposeLabsConfig
    COMMAND ${ETHOARENA_DOCKER_COMPOSE} -f ${CMAKE_SOURCE_DIR}/deploy/docker-compose.labs.yml config -q)
  set_tests_properties(labs.DockerComposeLabsConfig PROPERTIES LABELS system TIMEOUT 60)
endif()

# The labs' benchmark (docs/perf.md, "Labs across a WAN"): not a test.
if(ETHOARENA_BENCH)
  add_executable(labs_wan_bench labs_wan_bench.cpp)
  target_link_libraries(labs_wan_bench PRIVATE ethoarena_cli_sst ethoarena_security
    ethoarena_launch_file ethoarena_wan_router ethoarena_sst ethoarena_test_support GTest::gtest)
  target_compile_definitions(labs_wan_bench PRIVATE ETHOARENA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ETHOARENA_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  target_include_directories(labs_wan_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/sst)
  add_dependencies(labs_wan_bench ethoarena-ping ethoarena-pong ethoarena-wan-router)
endif()
