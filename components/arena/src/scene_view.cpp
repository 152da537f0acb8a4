#include "ethoarena/arena/scene_view.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ethoarena::arena {

render::Scene to_scene(const sst::Room& room, const sst::Snapshot& view, double anxiety) {
  render::Scene s;
  s.width = room.width;
  s.depth = room.depth;
  s.door.wall = render::Wall::kNorth;
  s.door.offset = room.door_x;
  s.door.width = room.door_width;
  // The door opens while somebody is near it (the model has no door state; this is for people).
  double nearest = 1e9;
  const sst::Vec2 door{room.door_x, room.depth};
  for (const auto& h : view.humans)
    nearest = std::min(nearest, (h.position - door).norm());
  s.door.open = std::clamp(1.6 - nearest, 0.0, 1.0);
  for (const sst::Vec2& chair : {room.owner_chair, room.stranger_chair}) {
    const sst::Vec2 to_centre = room.centre() - chair;
    s.chairs.push_back({chair.x(), chair.y(), std::atan2(to_centre.y(), to_centre.x())});
  }
  const auto& dog = view.dog;
  s.dog = render::Dog{.pose = {dog.position.x(), dog.position.y(), dog.heading},
                      .head_yaw = std::remainder(dog.gaze - dog.heading, 2.0 * std::numbers::pi),
                      .tail_angle = 0.6 * std::clamp(dog.tail_length, 0.0, 1.0) *
                                    std::sin(2.0 * std::numbers::pi * dog.tail_rate * view.time),
                      .anxiety = anxiety};
  for (const auto& h : view.humans) {
    if (!h.in_room) continue;
    s.humans.push_back(
        {.pose = {h.position.x(), h.position.y(), h.heading},
         .colour = h.role == sst::Role::kOwner ? render::kOwnerColour : render::kStrangerColour,
         .sitting = h.sitting});
  }
  render::Toy toy{view.toy.position.x(), view.toy.position.y(), 0.0};
  if (view.toy.holder == sst::ToyHolder::kDog) {
    const sst::Vec2 mouth = dog.position + (render::kDogBodyLength / 2.0 + 0.28) *
                                               sst::Vec2{std::cos(dog.gaze), std::sin(dog.gaze)};
    toy = {mouth.x(), mouth.y(), 0.55};
  } else if (view.toy.holder != sst::ToyHolder::kNone) {
    toy.z = 0.9;
  }
  s.toy = toy;
  return s;
}

}  // namespace ethoarena::arena
