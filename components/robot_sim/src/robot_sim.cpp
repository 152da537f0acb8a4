#include "ethoarena/robot_sim/robot_sim.hpp"

#include <algorithm>
#include <cmath>

#include "ethoarena/common/error.hpp"
#include "ethoarena/runtime/runtime_types.hpp"

namespace ethoarena::robot_sim {

void RobotSim::declare(runtime::Parameters& params) {
  params.declare("pty", "",
                 "make a pseudo-terminal and name its slave with this symlink (--pty LINK)");
  params.declare("udp", "", "listen for commands on UDP ADDR:PORT (--udp)");
  params.declare("dog_id", "dog", "device id of the robot in the truth topic");
  params.declare("toy_id", "toy", "device id of the toy in the truth topic");
  params.declare("start_x", 0.0, "m");
  params.declare("start_y", 0.0, "m");
  params.declare("start_heading", 0.0, "rad");
  params.declare("toy_x", 1.5, "m");
  params.declare("toy_y", 0.0, "m");
  params.declare("max_speed", 0.6, "m/s");
  params.declare("failsafe_timeout", 2.0, "s without a command before the firmware stops; 0 = off");
  params.declare("status_rate", 20.0, "status reports per second");
  params.declare("reopen_every", 0.0,
                 "drop the serial line every this many seconds (tests); 0 = never");
  params.declare("reopen_gap", 0.5, "seconds the line stays down when dropped");
}

void RobotSim::on_configure(runtime::ComponentContext& ctx) {
  const auto& p = ctx.params();
  const std::string pty = p.get_string("pty");
  const std::string udp = p.get_string("udp");
  if (pty.empty() == udp.empty())
    throw Error(ErrorCategory::kUsage, "give exactly one of --pty LINK, --udp ADDR:PORT");
  if (!pty.empty()) {
    auto port = std::make_unique<ispace_io::PtyRobotPort>(pty);
    pty_ = port.get();
    ctx.log("robot on pty " + port->slave_path() + " (link " + pty + ")");
    port_ = std::move(port);
  } else {
    auto port = std::make_unique<ispace_io::UdpRobotPort>(ispace_io::parse_endpoint(udp));
    ctx.log("robot on udp " + port->local_endpoint().str());
    port_ = std::move(port);
  }
  dog_id_ = p.get_string("dog_id");
  toy_id_ = p.get_string("toy_id");
  wire::RobotSimConfig config;
  config.start = {.x = p.get_double("start_x"),
                  .y = p.get_double("start_y"),
                  .heading = p.get_double("start_heading")};
  config.toy = {.x = p.get_double("toy_x"), .y = p.get_double("toy_y"), .heading = 0.0};
  config.max_speed = p.get_double("max_speed");
  config.failsafe_timeout = p.get_double("failsafe_timeout");
  sim_.emplace(config, now_s());
  status_period_ = 1.0 / std::max(1.0, p.get_double("status_rate"));
  reopen_every_ = p.get_double("reopen_every");
  reopen_gap_ = p.get_double("reopen_gap");
  next_drop_ = reopen_every_;
  truth_topic_.emplace(ctx.participant(), ctx.resolve(ispace_dds::topics::kTruth),
                       sst_dds::topics::pose.qos);
  truth_writer_.emplace(*truth_topic_);
  state_topic_.emplace(ctx.participant(), ctx.resolve(ispace_dds::topics::sim_robot.name),
                       ispace_dds::topics::robot_status.qos);
  state_writer_.emplace(*state_topic_);
}

double RobotSim::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void RobotSim::on_execute(runtime::ComponentContext& ctx, const runtime::Tick& /*tick*/) {
  const double now = now_s();
  if (pty_ != nullptr && reopen_every_ > 0.0) {
    if (!reopen_at_ && now >= next_drop_) {
      pty_->close();
      reopen_at_ = now + reopen_gap_;
      ctx.log("serial line dropped");
    } else if (reopen_at_ && now >= *reopen_at_) {
      pty_->reopen();
      reopen_at_.reset();
      next_drop_ = now + reopen_every_;
      ctx.log("serial line back on " + pty_->slave_path());
    }
  }
  commands_.clear();
  port_->poll(commands_);
  for (const wire::RobotCommand& command : commands_)
    sim_->apply(command, now);
  sim_->advance(now);
  if (now >= next_status_) {
    next_status_ = now + status_period_;
    port_->send(sim_->status());
    publish_truth(now);
  }
}

void RobotSim::publish_truth(double now) {
  ++step_;
  const wire::Pose2& pose = sim_->pose();
  const wire::Pose2& toy = sim_->toy();
  const wire::BaseVelocity room = [&] {
    const double c = std::cos(pose.heading);
    const double s = std::sin(pose.heading);
    const wire::BaseVelocity& v = sim_->velocity();
    return wire::BaseVelocity{
        .vx = c * v.vx - s * v.vy, .vy = s * v.vx + c * v.vy, .omega = v.omega};
  }();
  sst_dds::DevicePose dog{};
  runtime::copy_bounded(dog.id, dog_id_);
  dog.kind = 0;
  dog.x = pose.x;
  dog.y = pose.y;
  dog.heading = pose.heading;
  dog.vx = room.vx;
  dog.vy = room.vy;
  dog.in_room = true;
  dog.step = step_;
  dog.time = now;
  truth_writer_->write(dog);
  sst_dds::DevicePose t{};
  runtime::copy_bounded(t.id, toy_id_);
  t.kind = 2;
  t.x = toy.x;
  t.y = toy.y;
  t.heading = toy.heading;
  t.in_room = true;
  t.step = step_;
  t.time = now;
  truth_writer_->write(t);

  const ispace_io::LinkStats s = port_->stats();
  ispace_dds::RobotState state{};
  runtime::copy_bounded(state.id, dog_id_);
  state.link_up = pty_ == nullptr || !reopen_at_;
  state.online = true;
  state.x = pose.x;
  state.y = pose.y;
  state.heading = pose.heading;
  state.vx = sim_->velocity().vx;
  state.vy = sim_->velocity().vy;
  state.omega = sim_->velocity().omega;
  state.gripper = static_cast<std::uint8_t>(sim_->gripper());
  state.toy_x = toy.x;
  state.toy_y = toy.y;
  state.status_received = s.received;  // commands received, from the robot's side
  state.commands_sent = sim_->commands();
  state.crc_errors = s.crc_errors;
  state.skipped_bytes = s.skipped_bytes;
  state.malformed = s.malformed;
  state.connects = s.connects;
  state.disconnects = s.disconnects;
  state_writer_->write(state);
}

}  // namespace ethoarena::robot_sim
