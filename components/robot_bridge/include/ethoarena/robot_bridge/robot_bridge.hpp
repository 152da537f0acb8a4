#pragma once
/// @file
/// ethoarena-robot-bridge: the dog brain's commands (ethoarena/sst/dog/command) and the observed
/// poses (ethoarena/sst/pose, from the vision adapter) in; robot commands out over UDP or a serial
/// line; robot status back out on ethoarena/ispace/robot/status. The decisions are core/wire's
/// RobotController; this class only moves data between DDS, the link and the controller.
///
/// Bad input never ends the bridge: a dog command with a non-finite value or an unknown toy action
/// is dropped and counted (RobotState::bad_commands), logged at most once per 5 s, and the robot is
/// stopped at once and stays stopped until a valid command arrives; a non-finite observed pose is
/// dropped and counted (bad_poses); on UDP, datagrams from any other address or port than the
/// robot's are dropped and counted (foreign_status).

#include <memory>
#include <optional>
#include <string>

#include "ethoarena/ispace_dds/topics.hpp"
#include "ethoarena/ispace_io/log_throttle.hpp"
#include "ethoarena/ispace_io/robot_link.hpp"
#include "ethoarena/runtime/component.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "ethoarena/wire/robot_control.hpp"

namespace ethoarena::robot_bridge {

/// Why `command` cannot be obeyed ("gaze is not finite", "toy action 7 is unknown"), or nothing
/// when it can.
[[nodiscard]] std::optional<std::string> check_command(const sst_dds::DogCommand& command);

/// The dog brain's command as the controller's intent. `robot_heading` turns the absolute gaze into
/// a head pan relative to the body.
[[nodiscard]] wire::DogIntent to_intent(const sst_dds::DogCommand& command, double robot_heading,
                                        double speed_scale);

class RobotBridge final : public runtime::Component {
 public:
  void declare(runtime::Parameters& params) override;
  void on_configure(runtime::ComponentContext& ctx) override;
  void on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) override;
  void on_deactivate(runtime::ComponentContext& ctx) override;
  void on_shutdown(runtime::ComponentContext& ctx) override;

 private:
  [[nodiscard]] double now_s() const;
  void send(const runtime::ComponentContext& ctx, wire::RobotCommand command);
  void take_poses(const runtime::ComponentContext& ctx, double now);
  void take_commands(const runtime::ComponentContext& ctx, double now);
  void publish_state(const runtime::ComponentContext& ctx);

  std::string dog_id_;
  std::string toy_id_;
  double speed_scale_ = 1.0;
  std::unique_ptr<ispace_io::RobotLink> link_;
  std::optional<wire::RobotController> controller_;
  std::optional<runtime::Topic<sst_dds::DogCommand>> command_topic_;
  std::optional<runtime::Reader<sst_dds::DogCommand>> command_reader_;
  std::optional<runtime::Topic<sst_dds::DevicePose>> pose_topic_;
  std::optional<runtime::Reader<sst_dds::DevicePose>> pose_reader_;
  std::optional<runtime::Topic<ispace_dds::RobotState>> state_topic_;
  std::optional<runtime::Writer<ispace_dds::RobotState>> state_writer_;
  std::vector<wire::RobotStatus> statuses_;
  std::optional<wire::RobotStatus> last_status_;
  wire::RobotCommand last_command_;
  std::uint64_t seq_ = 0;
  std::uint64_t bad_commands_ = 0;
  std::uint64_t bad_poses_ = 0;
  std::uint64_t foreign_logged_ = 0;  ///< LinkStats::foreign already reported in the log
  bool halted_ = false;               ///< the newest dog command was bad: robot stopped
  ispace_io::LogThrottle command_log_;
  ispace_io::LogThrottle pose_log_;
  ispace_io::LogThrottle link_log_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace ethoarena::robot_bridge
