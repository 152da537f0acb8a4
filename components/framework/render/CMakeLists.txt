# ethoarena_render: headless 3D frames of the arena (OSMesa behind GlContext), JPEG and PNG codecs.
# Independent of core/sst: it draws a plain Scene description that the arena fills in.
add_library(ethoarena_render
  src/camera.cpp
  src/image.cpp
  src/jpeg.cpp
  src/osmesa_context.cpp
  src/png.cpp
  src/scene.cpp
  src/scene_renderer.cpp)
add_library(ethoarena::render ALIAS ethoarena_render)
target_include_directories(ethoarena_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# libOSMesa exports the whole GL API itself; linking glvnd's libGL as well would route gl* calls to a
# dispatch table with no current context, so only OSMesa is linked.
target_link_libraries(ethoarena_render
  PUBLIC ethoarena_common Eigen3::Eigen
  PRIVATE PkgConfig::OSMESA PkgConfig::TURBOJPEG PNG::PNG)
