#pragma once
// The scene the render tests and the golden image share: every kind of object, nothing hiding the
// dog.
#include <numbers>

#include "ethoarena/render/scene.hpp"

namespace ethoarena::render::testing {

inline Scene standard_scene() {
  Scene s;
  s.width = 6.0;
  s.depth = 5.0;
  s.door = {.wall = Wall::kNorth, .offset = 4.8, .width = 0.9, .open = 0.3};
  s.chairs = {{1.2, 3.9, -std::numbers::pi / 2}, {4.6, 1.0, std::numbers::pi / 2}};
  s.toy = Toy{2.2, 1.6, 0.0};
  s.dog = Dog{.pose = {3.0, 2.4, 0.6}, .head_yaw = 0.3, .tail_angle = 0.4, .anxiety = 0.2};
  s.humans = {{.pose = {1.2, 3.9, -std::numbers::pi / 2}, .colour = kOwnerColour, .sitting = true},
              {.pose = {4.5, 3.3, std::numbers::pi}, .colour = kStrangerColour, .sitting = false}};
  return s;
}

}  // namespace ethoarena::render::testing
