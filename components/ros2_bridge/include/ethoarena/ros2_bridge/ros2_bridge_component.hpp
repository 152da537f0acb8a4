#pragma once
/// @file
/// ethoarena-ros2-bridge: offers a running arena to ROS 2 tools under ROS 2's conventions
/// (docs/interop.md, "ROS 2 face"). It reads the SST topics and republishes them as ROS 2 topics
/// (`rt/...`, ROS 2 type names, standard message shapes: PoseStamped per device, TFMessage, rgb8
/// Image and JPEG CompressedImage, rosgraph Clock, ethoarena_msgs for dog state/info and observer
/// figures), and forwards ROS 2 operator commands to the cyberdevices. Event driven, never part of
/// the lock-step: it only listens and forwards.

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "ethoarena/runtime/component.hpp"

namespace ethoarena::ros2_bridge {

class Ros2BridgeComponent final : public runtime::Component {
 public:
  Ros2BridgeComponent();
  ~Ros2BridgeComponent() override;
  Ros2BridgeComponent(const Ros2BridgeComponent&) = delete;
  Ros2BridgeComponent& operator=(const Ros2BridgeComponent&) = delete;

  void declare(runtime::Parameters& p) override;
  void on_configure(runtime::ComponentContext& ctx) override;

  /// Samples forwarded so far, per direction (for the exit log and tests).
  struct Counters {
    std::uint64_t to_ros = 0;
    std::uint64_t from_ros = 0;
    std::uint64_t bad_frames = 0;  ///< JPEGs that did not decode (no raw image sent)
  };
  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }

 private:
  struct Topics;
  void forward_poses();
  void forward_world();
  void forward_frames(runtime::ComponentContext& ctx);
  void forward_dog();
  void forward_observer();
  void forward_operator(runtime::ComponentContext& ctx);

  std::string room_frame_ = "room";
  bool raw_frames_ = true;
  std::unique_ptr<Topics> topics_;
  Counters counters_;
  double last_clock_ = -1.0;
};

}  // namespace ethoarena::ros2_bridge
