# ethoarena-wan-router: the user-space WAN impairment router of the labs test bed (docs/labs.md):
# TUN devices in lab network namespaces, delay/jitter/loss/reordering/duplication/cut per ordered
# pair of labs. ethoarena_wan_impairment is its pure, seeded model (unit-tested in tests/unit/wan).
add_library(ethoarena_wan_impairment STATIC src/impairment.cpp)
target_include_directories(ethoarena_wan_impairment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
if(ETHOARENA_CORE_ONLY)
  return()
endif()
add_library(ethoarena_wan_router STATIC src/router.cpp)
target_link_libraries(ethoarena_wan_router PUBLIC ethoarena_wan_impairment)
add_executable(ethoarena-wan-router main.cpp)
target_link_libraries(ethoarena-wan-router PRIVATE ethoarena_wan_router)
