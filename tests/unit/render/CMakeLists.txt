ethoarena_gtest(render_tests
  SOURCES camera_test.cpp codec_test.cpp scene_renderer_test.cpp
  LIBS ethoarena_render)
