#include "ethoarena/sst_dds/topics.hpp"

#include <cstring>
#include <memory>
#include <nlohmann/json.hpp>

namespace ethoarena::sst_dds {
namespace {

using runtime::JsonFields;

JsonFields<ethoarena_sst_BodyState> body_fields() {
  using B = ethoarena_sst_BodyState;
  return JsonFields<B>{}
      .value("x", &B::x)
      .value("y", &B::y)
      .value("vx", &B::vx)
      .value("vy", &B::vy)
      .value("heading", &B::heading);
}

JsonFields<ethoarena_sst_HumanBody> human_fields() {
  using H = ethoarena_sst_HumanBody;
  return JsonFields<H>{}
      .nested("body", &H::body, body_fields())
      .value("role", &H::role)
      .value("in_room", &H::in_room)
      .value("sitting", &H::sitting)
      .value("activity", &H::activity);
}

JsonFields<View> view_fields() {
  using D = ethoarena_sst_DogBody;
  using Toy = ethoarena_sst_ToyBody;
  return JsonFields<View>{}
      .value("step", &View::step)
      .value("time", &View::time)
      .nested("dog", &View::dog,
              JsonFields<D>{}
                  .nested("body", &D::body, body_fields())
                  .value("gaze", &D::gaze)
                  .value("tail_rate", &D::tail_rate)
                  .value("tail_length", &D::tail_length))
      .nested("owner", &View::owner, human_fields())
      .nested("stranger", &View::stranger, human_fields())
      .nested("toy", &View::toy,
              JsonFields<Toy>{}
                  .value("x", &Toy::x)
                  .value("y", &Toy::y)
                  .value("vx", &Toy::vx)
                  .value("vy", &Toy::vy)
                  .value("holder", &Toy::holder)
                  .value("last_thrower", &Toy::last_thrower));
}

/// The fields DevicePose v1 and v2 share (v1 adds `time`, v2 its two clocks).
template <class P>
JsonFields<P> pose_fields() {
  return JsonFields<P>{}
      .value("id", &P::id)
      .value("kind", &P::kind)
      .value("x", &P::x)
      .value("y", &P::y)
      .value("heading", &P::heading)
      .value("vx", &P::vx)
      .value("vy", &P::vy)
      .value("in_room", &P::in_room)
      .value("step", &P::step);
}

/// A HumanAction's target: null without one, else {kind, x, y, person, text}.
JsonFields<HumanAction> action_fields() {
  using A = HumanAction;
  auto target = std::make_shared<const JsonFields<A>>(JsonFields<A>{}
                                                          .value("kind", &A::target_kind)
                                                          .value("x", &A::target_x)
                                                          .value("y", &A::target_y)
                                                          .value("person", &A::target_person)
                                                          .value("text", &A::target_text));
  return JsonFields<A>{}
      .value("index", &A::index)
      .value("time", &A::time)
      .value("who", &A::who)
      .value("kind", &A::kind)
      .custom(
          "target",
          [target](const A& a) { return a.has_target ? target->to_json(a) : nlohmann::json(); },
          [target](const nlohmann::json& j, A& a, const std::string& path) {
            a.has_target = !j.is_null();
            if (a.has_target) target->from_json(j, a, path);
          });
}

/// DogInfo's secondary traits as an object name → value (at most 32, names of at most 48 bytes).
JsonFields<DogInfo>& secondary_field(JsonFields<DogInfo>& fields) {
  return fields.custom(
      "secondary",
      [](const DogInfo& i) {
        nlohmann::json out = nlohmann::json::object();
        for (std::uint32_t k = 0; k < i.secondary._length; ++k)
          out[i.secondary._buffer[k].name] = i.secondary._buffer[k].value;
        return out;
      },
      [](const nlohmann::json& j, DogInfo& i, const std::string& path) {
        if (!j.is_object()) runtime::json_field_error(path, "expected an object name → number");
        // Reuses the sequence reader on [{name, value}, …].
        nlohmann::json list = nlohmann::json::array();
        for (const auto& item : j.items())
          list.push_back({{"name", item.key()}, {"value", item.value()}});
        JsonFields<DogInfo>{}
            .sequence("secondary", &DogInfo::secondary, 32,
                      JsonFields<NamedValue>{}
                          .value("name", &NamedValue::name)
                          .value("value", &NamedValue::value))
            .from_json(nlohmann::json{{"secondary", list}}, i);
      });
}

}  // namespace


const std::vector<TopicEntry>& all_topics() {
  static const std::vector<TopicEntry> table{
      runtime::erased(topics::world),
      runtime::erased(topics::pose),
      runtime::erased(topics::pose_v2),
      runtime::erased(topics::dog_command),
      runtime::erased(topics::dog_state),
      runtime::erased(topics::dog_profile),
      runtime::erased(topics::dog_info),
      runtime::erased(topics::device_intent),
      runtime::erased(topics::device_state),
      runtime::erased(topics::operator_command),
      runtime::erased(topics::observer_event),
      runtime::erased(topics::observer_summary),
      runtime::erased(topics::frame),
      runtime::erased(topics::clock_control),
  };
  return table;
}

std::string v2_topic(std::string_view v1) {
  const auto slash = v1.rfind('/');
  if (slash == std::string_view::npos) return "v2/" + std::string(v1);
  return std::string(v1.substr(0, slash + 1)) + "v2/" + std::string(v1.substr(slash + 1));
}

DevicePoseV2 to_v2(const DevicePose& pose, double sim_time, std::int64_t capture_time_ns) noexcept {
  DevicePoseV2 out{};
  std::memcpy(out.id, pose.id, sizeof out.id);
  out.kind = pose.kind;
  out.x = pose.x;
  out.y = pose.y;
  out.heading = pose.heading;
  out.vx = pose.vx;
  out.vy = pose.vy;
  out.in_room = pose.in_room;
  out.step = pose.step;
  out.sim_time = sim_time;
  out.capture_time_ns = capture_time_ns;
  return out;
}

const TopicEntry* find_topic(std::string_view name) {
  for (const TopicEntry& t : all_topics()) {
    if (name == t.name) return &t;
  }
  return nullptr;
}

void add_sst_types(runtime::TypeRegistry& registry) {
  using W = WorldUpdate;
  registry.add(JsonFields<W>{}
                   .value("tick", &W::tick)
                   .names("phase", &W::phase, {"PHASE_INITIAL", "PHASE_DECISION", "PHASE_FINAL"})
                   .value("episode", &W::episode)
                   .optional("after", &W::has_after, &W::after, view_fields())
                   .optional("decision", &W::has_decision, &W::decision, view_fields()));
  JsonFields<DogInfo> info;
  info.value("id", &DogInfo::id)
      .value("profile", &DogInfo::profile_name)
      .value("profile_file", &DogInfo::profile_file)
      .value("anxiety", &DogInfo::anxiety)
      .value("acceptance", &DogInfo::acceptance)
      .value("attachment", &DogInfo::attachment);
  secondary_field(info).sequence("state_names", &DogInfo::state_names, 64);
  registry.add(std::move(info));
  registry.add(pose_fields<DevicePose>().value("time", &DevicePose::time));
  registry.add(pose_fields<DevicePoseV2>()
                   .value("sim_time", &DevicePoseV2::sim_time)
                   .value("capture_time_ns", &DevicePoseV2::capture_time_ns));
  registry.add(JsonFields<DogCommand>{}
                   .value("id", &DogCommand::id)
                   .value("tick", &DogCommand::tick)
                   .value("step", &DogCommand::step)
                   .value("vx", &DogCommand::vx)
                   .value("vy", &DogCommand::vy)
                   .value("gaze", &DogCommand::gaze)
                   .value("tail_rate", &DogCommand::tail_rate)
                   .value("tail_length", &DogCommand::tail_length)
                   .value("toy", &DogCommand::toy));
  registry.add(JsonFields<DogState>{}
                   .value("id", &DogState::id)
                   .value("tick", &DogState::tick)
                   .value("step", &DogState::step)
                   .value("time", &DogState::time)
                   .sequence("states", &DogState::states, 64));
  registry.add(JsonFields<DogProfile>{}
                   .value("id", &DogProfile::id)
                   .value("anxiety", &DogProfile::anxiety)
                   .value("acceptance", &DogProfile::acceptance)
                   .value("attachment", &DogProfile::attachment));
  registry.add(JsonFields<DeviceIntent>{}
                   .value("id", &DeviceIntent::id)
                   .value("component", &DeviceIntent::component)
                   .value("role", &DeviceIntent::role)
                   .value("tick", &DeviceIntent::tick)
                   .sequence("actions", &DeviceIntent::actions, 16, action_fields()));
  registry.add(JsonFields<DeviceState>{}
                   .value("id", &DeviceState::id)
                   .value("role", &DeviceState::role)
                   .value("mode", &DeviceState::mode)
                   .value("current_action", &DeviceState::current_action)
                   .value("actions_sent", &DeviceState::actions_sent)
                   .value("step", &DeviceState::step));
  registry.add(JsonFields<ClockControl>{}
                   .value("seq", &ClockControl::seq)
                   .value("paused", &ClockControl::paused)
                   .value("speed", &ClockControl::speed)
                   .value("steps", &ClockControl::steps)
                   .value("sender", &ClockControl::sender));
  registry.add(JsonFields<OperatorCommand>{}
                   .value("id", &OperatorCommand::id)
                   .value("seq", &OperatorCommand::seq)
                   .value("command", &OperatorCommand::command));
  registry.add(JsonFields<ObserverEvent>{}
                   .value("step", &ObserverEvent::step)
                   .value("time", &ObserverEvent::time)
                   .value("episode", &ObserverEvent::episode)
                   .value("behaviour", &ObserverEvent::behaviour)
                   .value("contact_owner", &ObserverEvent::contact_owner)
                   .value("contact_stranger", &ObserverEvent::contact_stranger));
  registry.add(JsonFields<ObserverSummary>{}
                   .value("steps", &ObserverSummary::steps)
                   .value("duration", &ObserverSummary::duration)
                   .value("report_json", &ObserverSummary::report_json));
  registry.add(JsonFields<Frame>{}
                   .value("camera", &Frame::camera)
                   .value("seq", &Frame::seq)
                   .value("step", &Frame::step)
                   .value("time", &Frame::time)
                   .value("width", &Frame::width)
                   .value("height", &Frame::height)
                   .value("encoding", &Frame::encoding)
                   .value("rendered_ns", &Frame::rendered_ns)
                   .byte_count("bytes", &Frame::data, std::uint32_t{16} << 20));
}

}  // namespace ethoarena::sst_dds
