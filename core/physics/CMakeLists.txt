# Shared Bullet pieces of the scenes' physics worlds (the SST room, the home-care apartment): a world
# that owns its bodies, static boxes, the fixed-step count.
add_library(ethoarena_physics src/bullet_world.cpp)
add_library(ethoarena::physics ALIAS ethoarena_physics)
target_include_directories(ethoarena_physics PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ethoarena_physics PUBLIC PkgConfig::BULLET)
