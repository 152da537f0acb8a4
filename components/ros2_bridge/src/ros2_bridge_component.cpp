#include "ethoarena/ros2_bridge/ros2_bridge_component.hpp"

#include <fmt/format.h>

#include <span>
#include <string>
#include <vector>

#include "ethoarena/render/jpeg.hpp"
#include "ethoarena/ros2_bridge/ros2_convert.hpp"
#include "ethoarena/ros2_dds/topics.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::ros2_bridge {
namespace {

using runtime::Reader;
using runtime::Topic;
using runtime::Writer;

/// Points an idlc sequence at a vector's elements (the vector outlives the write).
template <class Seq, class E>
void point(Seq& seq, std::vector<E>& v) {
  seq._buffer = v.data();
  seq._length = seq._maximum = static_cast<std::uint32_t>(v.size());
  seq._release = false;
}

ros2_dds::Header header(double time, std::string& frame_id) {
  return {to_ros_time(time), frame_id.data()};
}

}  // namespace

struct Ros2BridgeComponent::Topics {
  explicit Topics(const runtime::Participant& p)
      : world(p, sst_dds::topics::world),
        pose(p, sst_dds::topics::pose),
        frame(p, sst_dds::topics::frame),
        dog_state(p, sst_dds::topics::dog_state),
        dog_info(p, sst_dds::topics::dog_info),
        observer_event(p, sst_dds::topics::observer_event),
        observer_summary(p, sst_dds::topics::observer_summary),
        op(p, sst_dds::topics::operator_command),
        world_reader(world),
        pose_reader(pose),
        frame_reader(frame),
        dog_state_reader(dog_state),
        dog_info_reader(dog_info),
        observer_event_reader(observer_event),
        observer_summary_reader(observer_summary),
        op_writer(op),
        participant(p),
        clock(p, ros2_dds::topics::clock),
        tf(p, ros2_dds::topics::tf),
        frame_raw(p, ros2_dds::topics::frame_raw),
        frame_compressed(p, ros2_dds::topics::frame_compressed),
        ros_dog_state(p, ros2_dds::topics::dog_state),
        ros_dog_info(p, ros2_dds::topics::dog_info),
        ros_observer_event(p, ros2_dds::topics::observer_event),
        ros_observer_summary(p, ros2_dds::topics::observer_summary),
        ros_op(p, ros2_dds::topics::operator_command) {}

  // ethoarena side
  Topic<sst_dds::WorldUpdate> world;
  Topic<sst_dds::DevicePose> pose;
  Topic<sst_dds::Frame> frame;
  Topic<sst_dds::DogState> dog_state;
  Topic<sst_dds::DogInfo> dog_info;
  Topic<sst_dds::ObserverEvent> observer_event;
  Topic<sst_dds::ObserverSummary> observer_summary;
  Topic<sst_dds::OperatorCommand> op;
  Reader<sst_dds::WorldUpdate> world_reader;
  Reader<sst_dds::DevicePose> pose_reader;
  Reader<sst_dds::Frame> frame_reader;
  Reader<sst_dds::DogState> dog_state_reader;
  Reader<sst_dds::DogInfo> dog_info_reader;
  Reader<sst_dds::ObserverEvent> observer_event_reader;
  Reader<sst_dds::ObserverSummary> observer_summary_reader;
  Writer<sst_dds::OperatorCommand> op_writer;

  // ROS 2 side
  const runtime::Participant& participant;
  Writer<ros2_dds::Clock> clock;
  Writer<ros2_dds::TFMessage> tf;
  Writer<ros2_dds::Image> frame_raw;
  Writer<ros2_dds::CompressedImage> frame_compressed;
  Writer<ros2_dds::DogState> ros_dog_state;
  Writer<ros2_dds::DogInfo> ros_dog_info;
  Writer<ros2_dds::ObserverEvent> ros_observer_event;
  Writer<ros2_dds::ObserverSummary> ros_observer_summary;
  Topic<ros2_dds::OperatorCommand> ros_op;
  Reader<ros2_dds::OperatorCommand> ros_op_reader{ros_op};
  /// One PoseStamped writer per device id, created when the device first appears.
  std::map<std::string, std::pair<Topic<ros2_dds::PoseStamped>, Writer<ros2_dds::PoseStamped>>,
           std::less<>>
      poses;

  const Writer<ros2_dds::PoseStamped>& pose_writer(const std::string& id) {
    auto it = poses.find(id);
    if (it == poses.end()) {
      Topic<ros2_dds::PoseStamped> t(participant, ros2_dds::topics::pose_topic(id),
                                     ros2_dds::topics::kPose);
      Writer<ros2_dds::PoseStamped> w(t);
      it = poses.emplace(id, std::make_pair(std::move(t), std::move(w))).first;
    }
    return it->second.second;
  }
};

Ros2BridgeComponent::Ros2BridgeComponent() = default;
Ros2BridgeComponent::~Ros2BridgeComponent() = default;

void Ros2BridgeComponent::declare(runtime::Parameters& p) {
  p.declare("room_frame", "room", "tf frame of the room (poses' frame_id, the parent in /tf)");
  p.declare("raw_frames", true, "also publish decoded rgb8 frames on /ethoarena/sst/frame");
}

void Ros2BridgeComponent::on_configure(runtime::ComponentContext& ctx) {
  room_frame_ = ctx.params().get_string("room_frame");
  raw_frames_ = ctx.params().get_bool("raw_frames");
  topics_ = std::make_unique<Topics>(ctx.participant());
  ctx.on_data(topics_->pose_reader, [this] { forward_poses(); });
  ctx.on_data(topics_->world_reader, [this] { forward_world(); });
  ctx.on_data(topics_->frame_reader, [this, &ctx] { forward_frames(ctx); });
  ctx.on_data(topics_->dog_state_reader, [this] { forward_dog(); });
  ctx.on_data(topics_->dog_info_reader, [this] { forward_dog(); });
  ctx.on_data(topics_->observer_event_reader, [this] { forward_observer(); });
  ctx.on_data(topics_->observer_summary_reader, [this] { forward_observer(); });
  ctx.on_data(topics_->ros_op_reader, [this, &ctx] { forward_operator(ctx); });
  ctx.log(fmt::format("ROS 2 face: rt/ethoarena/sst/..., rt/tf, rt/clock (room frame '{}')",
                      room_frame_));
}

void Ros2BridgeComponent::forward_poses() {
  std::vector<ros2_dds::TransformStamped> transforms;
  std::vector<std::string> ids;  // storage for child_frame_id strings
  const auto samples = topics_->pose_reader.take(64);
  ids.reserve(samples.size());
  for (const auto& s : samples) {
    if (!s.valid()) continue;
    const std::string id(sst_dds::view(s->id));
    const Quaternion q = yaw_quaternion(s->heading);
    ros2_dds::PoseStamped pose{};
    pose.header = header(s->time, room_frame_);
    pose.pose.position = {s->x, s->y, 0.0};
    pose.pose.orientation = {q.x, q.y, q.z, q.w};
    topics_->pose_writer(id).write(pose);
    ids.push_back(id);
    ros2_dds::TransformStamped t{};
    t.header = pose.header;
    t.child_frame_id = ids.back().data();
    t.transform.translation = {s->x, s->y, 0.0};
    t.transform.rotation = pose.pose.orientation;
    transforms.push_back(t);
    ++counters_.to_ros;
  }
  if (transforms.empty()) return;
  ros2_dds::TFMessage tf{};
  point(tf.transforms, transforms);
  topics_->tf.write(tf);
}

void Ros2BridgeComponent::forward_world() {
  for (const auto& s : topics_->world_reader.take(16)) {
    if (!s.valid()) continue;
    const double t = s->has_decision ? s->decision.time : s->has_after ? s->after.time : -1.0;
    if (t < 0.0 || t <= last_clock_) continue;  // /clock never runs backwards
    last_clock_ = t;
    topics_->clock.write(ros2_dds::Clock{to_ros_time(t)});
    ++counters_.to_ros;
  }
}

void Ros2BridgeComponent::forward_frames(runtime::ComponentContext& ctx) {
  for (const auto& s : topics_->frame_reader.take(4)) {
    if (!s.valid()) continue;
    std::string frame_id(sst_dds::view(s->camera));
    std::string format = "jpeg";
    ros2_dds::CompressedImage c{};
    c.header = header(s->time, frame_id);
    c.format = format.data();
    c.data._buffer = s->data._buffer;  // borrowed for the write
    c.data._length = c.data._maximum = s->data._length;
    c.data._release = false;
    topics_->frame_compressed.write(c);
    ++counters_.to_ros;
    if (!raw_frames_) continue;
    try {
      render::Image image = render::decode_jpeg(std::span<const std::uint8_t>(
          s->data._buffer, static_cast<std::size_t>(s->data._length)));
      std::string encoding = "rgb8";
      ros2_dds::Image raw{};
      raw.header = c.header;
      raw.height = static_cast<std::uint32_t>(image.height);
      raw.width = static_cast<std::uint32_t>(image.width);
      raw.encoding = encoding.data();
      raw.is_bigendian = 0;
      raw.step = raw.width * 3;
      point(raw.data, image.rgb);
      topics_->frame_raw.write(raw);
      ++counters_.to_ros;
    } catch (const std::exception& e) {
      if (counters_.bad_frames++ == 0) ctx.log(fmt::format("frame not decoded: {}", e.what()));
    }
  }
}

void Ros2BridgeComponent::forward_dog() {
  for (const auto& s : topics_->dog_state_reader.take(16)) {
    if (!s.valid()) continue;
    ros2_dds::DogState d{};
    runtime::copy_bounded(d.id, sst_dds::view(s->id));
    d.tick = s->tick;
    d.step = s->step;
    d.time = s->time;
    d.states._buffer = s->states._buffer;
    d.states._length = d.states._maximum = s->states._length;
    d.states._release = false;
    topics_->ros_dog_state.write(d);
    ++counters_.to_ros;
  }
  for (const auto& s : topics_->dog_info_reader.take(4)) {
    if (!s.valid()) continue;
    ros2_dds::DogInfo d{};
    runtime::copy_bounded(d.id, sst_dds::view(s->id));
    runtime::copy_bounded(d.profile_name, sst_dds::view(s->profile_name));
    runtime::copy_bounded(d.profile_file, sst_dds::view(s->profile_file));
    d.anxiety = s->anxiety;
    d.acceptance = s->acceptance;
    d.attachment = s->attachment;
    std::vector<ros2_dds::NamedValue> secondary(s->secondary._length);
    for (std::uint32_t i = 0; i < s->secondary._length; ++i) {
      runtime::copy_bounded(secondary[i].name, sst_dds::view(s->secondary._buffer[i].name));
      secondary[i].value = s->secondary._buffer[i].value;
    }
    point(d.secondary, secondary);
    // string<48> elements have the same layout on both sides (char[49]).
    static_assert(sizeof(*d.state_names._buffer) == sizeof(*s->state_names._buffer));
    d.state_names._buffer =
        reinterpret_cast<decltype(d.state_names._buffer)>(s->state_names._buffer);
    d.state_names._length = d.state_names._maximum = s->state_names._length;
    d.state_names._release = false;
    topics_->ros_dog_info.write(d);
    ++counters_.to_ros;
  }
}

void Ros2BridgeComponent::forward_observer() {
  for (const auto& s : topics_->observer_event_reader.take(16)) {
    if (!s.valid()) continue;
    ros2_dds::ObserverEvent e{};
    e.step = s->step;
    e.time = s->time;
    e.episode = s->episode;
    runtime::copy_bounded(e.behaviour, sst_dds::view(s->behaviour));
    e.contact_owner = s->contact_owner;
    e.contact_stranger = s->contact_stranger;
    topics_->ros_observer_event.write(e);
    ++counters_.to_ros;
  }
  for (const auto& s : topics_->observer_summary_reader.take(4)) {
    if (!s.valid()) continue;
    ros2_dds::ObserverSummary o{};
    o.steps = s->steps;
    o.duration = s->duration;
    o.report_json = s->report_json;  // borrowed for the write
    topics_->ros_observer_summary.write(o);
    ++counters_.to_ros;
  }
}

void Ros2BridgeComponent::forward_operator(runtime::ComponentContext& ctx) {
  for (const auto& s : topics_->ros_op_reader.take(16)) {
    if (!s.valid()) continue;
    sst_dds::OperatorCommand c{};
    runtime::copy_bounded(c.id, sst_dds::view(s->id));
    c.seq = s->seq;
    runtime::copy_bounded(c.command, sst_dds::view(s->command));
    topics_->op_writer.write(c);
    ++counters_.from_ros;
    ctx.log(fmt::format("ROS 2 operator command for '{}': {}", sst_dds::view(s->id),
                        sst_dds::view(s->command)));
  }
}

}  // namespace ethoarena::ros2_bridge
