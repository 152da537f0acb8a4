# The arena's logic without DDS: the Intelligent Space mode's trackers and tracked bodies.
ethoarena_gtest(arena_tests
  SOURCES body_tracker_test.cpp tracked_bodies_test.cpp
  LIBS ethoarena_arena)
