#include "ethoarena/robot_bridge/robot_bridge.hpp"

#include <cmath>

#include "ethoarena/common/error.hpp"
#include "ethoarena/ispace_io/wall_clock.hpp"
#include "ethoarena/runtime/runtime_types.hpp"

namespace ethoarena::robot_bridge {
using ispace_io::wall_us;

std::optional<std::string> check_command(const sst_dds::DogCommand& command) {
  const std::pair<const char*, double> values[] = {{"vx", command.vx},
                                                   {"vy", command.vy},
                                                   {"gaze", command.gaze},
                                                   {"tail_rate", command.tail_rate},
                                                   {"tail_length", command.tail_length}};
  for (const auto& [name, value] : values) {
    if (!std::isfinite(value)) return std::string(name) + " is not finite";
  }
  if (command.toy > 2) return "toy action " + std::to_string(command.toy) + " is unknown";
  return std::nullopt;
}

wire::DogIntent to_intent(const sst_dds::DogCommand& command, double robot_heading,
                          double speed_scale) {
  wire::DogIntent intent;
  intent.move_x = command.vx * speed_scale;
  intent.move_y = command.vy * speed_scale;
  intent.head.pan = wire::wrap_angle(command.gaze - robot_heading);
  intent.tail = {.wag_rate_hz = command.tail_rate, .length = command.tail_length};
  // sst::ToyAction: 0 none, 1 pick, 2 drop.
  intent.action = command.toy == 1   ? wire::DogIntent::Action::kFetchToy
                  : command.toy == 2 ? wire::DogIntent::Action::kReleaseToy
                                     : wire::DogIntent::Action::kMove;
  return intent;
}

void RobotBridge::declare(runtime::Parameters& params) {
  params.declare("udp", "", "robot at UDP ADDR:PORT (--udp); exclusive with serial");
  params.declare("bind", "",
                 "local ADDR or ADDR:PORT of the UDP link (--bind); default: the address that "
                 "routes to the robot, any port");
  params.declare("serial", "", "robot on a serial device (--serial /dev/ttyX)");
  params.declare("baud", 115200, "serial baud rate (--baud)");
  params.declare("dog_id", "dog", "device id of the dog the robot embodies");
  params.declare("toy_id", "toy", "device id of the toy");
  params.declare("pose_topic", sst_dds::topics::pose.name,
                 "observed poses (the vision adapter's topic)");
  params.declare("command_timeout", 0.5, "s without a dog command before the robot is stopped");
  params.declare("vision_timeout", 0.3, "s without a vision pose before odometry is used");
  params.declare("max_speed", 0.5, "m/s");
  params.declare("max_omega", 2.0, "rad/s");
  params.declare("max_accel", 1.5, "m/s^2");
  params.declare("speed_scale", 1.0, "dog velocity (simulated room) -> robot velocity (real room)");
  params.declare("grasp_distance", 0.25, "robot centre to toy centre when gripping, m");
}

void RobotBridge::on_configure(runtime::ComponentContext& ctx) {
  const auto& p = ctx.params();
  const std::string udp = p.get_string("udp");
  const std::string serial = p.get_string("serial");
  if (udp.empty() == serial.empty())
    throw Error(ErrorCategory::kUsage, "give exactly one of --udp ADDR:PORT, --serial DEV");
  const std::string bind = p.get_string("bind");
  if (!bind.empty() && udp.empty()) throw Error(ErrorCategory::kUsage, "--bind needs --udp");
  if (serial.empty()) {
    const ispace_io::Endpoint robot = ispace_io::parse_endpoint(udp);
    const ispace_io::Endpoint local =
        bind.empty() ? ispace_io::Endpoint{.address = ispace_io::local_address_towards(robot)}
        : bind.find(':') == std::string::npos
            ? ispace_io::Endpoint{.address = ispace_io::parse_address(bind)}
            : ispace_io::parse_endpoint(bind);
    link_ = ispace_io::make_udp_link(robot, local);
    ctx.log("robot link udp " + robot.str() + ", bound to " + local.str() +
            (local.port == 0 ? " (any port)" : "") + "; status accepted only from " + robot.str());
  } else {
    link_ = ispace_io::make_serial_link(serial, static_cast<int>(p.get_int("baud")));
  }
  dog_id_ = p.get_string("dog_id");
  toy_id_ = p.get_string("toy_id");
  speed_scale_ = p.get_double("speed_scale");
  wire::ControllerConfig config;
  config.command_timeout = p.get_double("command_timeout");
  config.vision_timeout = p.get_double("vision_timeout");
  config.limits.max_speed = p.get_double("max_speed");
  config.limits.max_omega = p.get_double("max_omega");
  config.limits.max_accel = p.get_double("max_accel");
  config.grip.grasp_distance = p.get_double("grasp_distance");
  controller_.emplace(config);
  command_topic_.emplace(ctx.participant(), ctx.resolve(sst_dds::topics::dog_command.name),
                         sst_dds::topics::dog_command.qos);
  command_reader_.emplace(*command_topic_);
  pose_topic_.emplace(ctx.participant(), ctx.resolve(p.get_string("pose_topic")),
                      sst_dds::topics::pose.qos);
  pose_reader_.emplace(*pose_topic_);
  state_topic_.emplace(ctx.participant(), ctx.resolve(ispace_dds::topics::robot_status.name),
                       ispace_dds::topics::robot_status.qos);
  state_writer_.emplace(*state_topic_);
  if (!serial.empty()) {
    ctx.log("robot link serial " + serial +
            (link_->connected() ? " (open)" : " (not yet open, retrying)"));
  }
}

double RobotBridge::now_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void RobotBridge::send(const runtime::ComponentContext& ctx, wire::RobotCommand command) {
  command.seq = ++seq_;
  command.time_us = wall_us();
  try {
    (void)link_->send(command);
    last_command_ = command;
  } catch (const Error& e) {
    // The wire refuses a value (inputs are checked, so this is a bug): stop instead of exiting.
    if (auto line =
            link_log_.event(std::string("not sent, stopping the robot instead: ") + e.what())) {
      ctx.log(*line);
    }
    wire::RobotCommand stop = wire::RobotController::stop_command();
    stop.seq = command.seq;
    stop.time_us = command.time_us;
    (void)link_->send(stop);
    last_command_ = stop;
  }
}

void RobotBridge::take_poses(const runtime::ComponentContext& ctx, double now) {
  for (const auto& sample : pose_reader_->take()) {
    if (!sample.valid()) continue;
    const std::string_view id = sst_dds::view(sample->id);
    if (id != dog_id_ && id != toy_id_) continue;
    const wire::Pose2 pose{.x = sample->x, .y = sample->y, .heading = sample->heading};
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.heading)) {
      ++bad_poses_;
      if (auto line = pose_log_.event("dropped a non-finite observed pose of " + std::string(id)))
        ctx.log(*line);
      continue;
    }
    if (id == dog_id_) controller_->on_vision_robot(pose, now);
    if (id == toy_id_) controller_->on_vision_toy(pose, now);
  }
}

void RobotBridge::take_commands(const runtime::ComponentContext& ctx, double now) {
  // In arrival order: a bad command stops the robot, a valid one after it moves it again.
  for (const auto& sample : command_reader_->take()) {
    if (!sample.valid() || sst_dds::view(sample->id) != dog_id_) continue;
    if (const auto why = check_command(sample.data())) {
      ++bad_commands_;
      controller_->drop_intent();
      halted_ = true;
      if (auto line = command_log_.event("dropped a bad dog command (" + *why +
                                         "): the robot is stopped until a valid one arrives")) {
        ctx.log(*line);
      }
      continue;
    }
    if (halted_) {
      halted_ = false;
      ctx.log("valid dog commands again: the robot follows them");
    }
    controller_->on_intent(
        to_intent(sample.data(), controller_->state().pose.heading, speed_scale_), now);
  }
}

void RobotBridge::on_execute(runtime::ComponentContext& ctx, const runtime::Tick& /*tick*/) {
  const double now = now_s();
  take_poses(ctx, now);
  take_commands(ctx, now);
  statuses_.clear();
  link_->poll(statuses_);
  for (const wire::RobotStatus& status : statuses_) {
    controller_->on_status(status, now);
    last_status_ = status;
  }
  if (const std::uint64_t foreign = link_->stats().foreign; foreign > foreign_logged_) {
    if (auto line = link_log_.event("dropped " + std::to_string(foreign - foreign_logged_) +
                                    " status datagram(s) not from the robot's address and port")) {
      ctx.log(*line);
      foreign_logged_ = foreign;
    }
  }
  send(ctx, controller_->tick(now));
  publish_state(ctx);
}

void RobotBridge::on_deactivate(runtime::ComponentContext& ctx) {
  // Stop the robot before we go: a robot must never keep driving on a bridge that is gone.
  if (link_) send(ctx, wire::RobotController::stop_command());
}

void RobotBridge::on_shutdown(runtime::ComponentContext& ctx) {
  if (link_) send(ctx, wire::RobotController::stop_command());
}

void RobotBridge::publish_state(const runtime::ComponentContext& /*ctx*/) {
  const wire::ControllerState& c = controller_->state();
  const ispace_io::LinkStats s = link_->stats();
  ispace_dds::RobotState out{};
  runtime::copy_bounded(out.id, dog_id_);
  out.link_up = link_->connected();
  out.x = c.pose.x;
  out.y = c.pose.y;
  out.heading = c.pose.heading;
  out.pose_source = static_cast<std::uint8_t>(c.pose_source);
  if (const auto* v = std::get_if<wire::BaseVelocity>(&last_command_.motion)) {
    out.vx = v->vx;
    out.vy = v->vy;
    out.omega = v->omega;
  }
  out.grip_phase = static_cast<std::uint8_t>(c.grip_phase);
  out.timed_out = c.timed_out;
  if (last_status_) {
    out.online = last_status_->online;
    out.battery = last_status_->battery;
    out.odom_x = last_status_->odometry.x;
    out.odom_y = last_status_->odometry.y;
    out.odom_heading = last_status_->odometry.heading;
    out.gripper = static_cast<std::uint8_t>(last_status_->gripper);
    out.error_code = last_status_->error_code;
    runtime::copy_bounded(out.error_text, last_status_->error_text);
  }
  out.commands_sent = s.sent;
  out.status_received = s.received;
  out.crc_errors = s.crc_errors;
  out.skipped_bytes = s.skipped_bytes;
  out.malformed = s.malformed;
  out.connects = s.connects;
  out.disconnects = s.disconnects;
  out.bad_commands = bad_commands_;
  out.bad_poses = bad_poses_;
  out.foreign_status = s.foreign;
  state_writer_->write(out);
}

}  // namespace ethoarena::robot_bridge
