#pragma once
/// @file
/// ethoarena-robot-sim: a simulated "MOGI robi" (core/wire RobotSimulator) that speaks the real
/// robot protocol on a pseudo-terminal (--pty LINK: the slave is reachable under LINK) or on UDP
/// (--udp ADDR:PORT). Its ground truth goes out on DDS for the vision simulator and tests: the
/// robot and toy poses on ethoarena/ispace/sim/truth, the full state on ethoarena/ispace/sim/robot.

#include <memory>
#include <optional>
#include <string>

#include "ethoarena/ispace_dds/topics.hpp"
#include "ethoarena/ispace_io/robot_link.hpp"
#include "ethoarena/runtime/component.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "ethoarena/wire/robot_sim.hpp"

namespace ethoarena::robot_sim {

class RobotSim final : public runtime::Component {
 public:
  void declare(runtime::Parameters& params) override;
  void on_configure(runtime::ComponentContext& ctx) override;
  void on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) override;

 private:
  [[nodiscard]] double now_s() const;
  void publish_truth(double now);

  std::string dog_id_;
  std::string toy_id_;
  std::unique_ptr<ispace_io::RobotPort> port_;
  ispace_io::PtyRobotPort* pty_ = nullptr;  ///< non-owning view of port_ when it is a pty
  std::optional<wire::RobotSimulator> sim_;
  std::optional<runtime::Topic<sst_dds::DevicePose>> truth_topic_;
  std::optional<runtime::Writer<sst_dds::DevicePose>> truth_writer_;
  std::optional<runtime::Topic<ispace_dds::RobotState>> state_topic_;
  std::optional<runtime::Writer<ispace_dds::RobotState>> state_writer_;
  std::vector<wire::RobotCommand> commands_;
  double status_period_ = 0.05;
  double next_status_ = 0.0;
  double reopen_every_ = 0.0;
  double reopen_gap_ = 0.0;
  double next_drop_ = 0.0;
  std::optional<double> reopen_at_;
  std::uint64_t step_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace ethoarena::robot_sim
