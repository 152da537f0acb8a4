#include "ethoarena/sst_dds/topics.hpp"

#include <cstring>
#include <nlohmann/json.hpp>

namespace ethoarena::sst_dds {
namespace {

using runtime::QosSpec;

nlohmann::json body_json(const ethoarena_sst_BodyState& b) {
  return {{"x", b.x}, {"y", b.y}, {"vx", b.vx}, {"vy", b.vy}, {"heading", b.heading}};
}

nlohmann::json human_json(const ethoarena_sst_HumanBody& h) {
  return {{"body", body_json(h.body)},
          {"role", h.role},
          {"in_room", h.in_room},
          {"sitting", h.sitting},
          {"activity", h.activity}};
}

nlohmann::json view_json(const ethoarena_sst_View& s) {
  return {{"step", s.step},
          {"time", s.time},
          {"dog",
           {{"body", body_json(s.dog.body)},
            {"gaze", s.dog.gaze},
            {"tail_rate", s.dog.tail_rate},
            {"tail_length", s.dog.tail_length}}},
          {"owner", human_json(s.owner)},
          {"stranger", human_json(s.stranger)},
          {"toy",
           {{"x", s.toy.x},
            {"y", s.toy.y},
            {"vx", s.toy.vx},
            {"vy", s.toy.vy},
            {"holder", s.toy.holder},
            {"last_thrower", s.toy.last_thrower}}}};
}

template <class Seq>
nlohmann::json named_values(const Seq& seq) {
  nlohmann::json out = nlohmann::json::object();
  for (std::uint32_t i = 0; i < seq._length; ++i)
    out[seq._buffer[i].name] = seq._buffer[i].value;
  return out;
}

}  // namespace


const std::vector<TopicEntry>& all_topics() {
  static const std::vector<TopicEntry> table{
      runtime::erased(topics::world),
      runtime::erased(topics::pose),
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

const TopicEntry* find_topic(std::string_view name) {
  for (const TopicEntry& t : all_topics()) {
    if (name == t.name) return &t;
  }
  return nullptr;
}

void add_sst_types(runtime::TypeRegistry& registry) {
  registry.add<WorldUpdate>([](const WorldUpdate& u) {
    nlohmann::json j{{"tick", u.tick}, {"phase", u.phase}, {"episode", u.episode}};
    if (u.has_after) j["after"] = view_json(u.after);
    if (u.has_decision) j["decision"] = view_json(u.decision);
    return j;
  });
  registry.add<DogInfo>([](const DogInfo& i) {
    nlohmann::json names = nlohmann::json::array();
    for (std::uint32_t k = 0; k < i.state_names._length; ++k)
      names.push_back(i.state_names._buffer[k]);
    return nlohmann::json{{"id", i.id},
                          {"profile", i.profile_name},
                          {"profile_file", i.profile_file},
                          {"anxiety", i.anxiety},
                          {"acceptance", i.acceptance},
                          {"attachment", i.attachment},
                          {"secondary", named_values(i.secondary)},
                          {"state_names", names}};
  });
  registry.add<DevicePose>([](const DevicePose& p) {
    return nlohmann::json{{"id", p.id},    {"kind", p.kind},       {"x", p.x},
                          {"y", p.y},      {"heading", p.heading}, {"vx", p.vx},
                          {"vy", p.vy},    {"in_room", p.in_room}, {"step", p.step},
                          {"time", p.time}};
  });
  registry.add<DogCommand>([](const DogCommand& c) {
    return nlohmann::json{
        {"id", c.id},  {"tick", c.tick}, {"step", c.step},           {"vx", c.vx},
        {"vy", c.vy},  {"gaze", c.gaze}, {"tail_rate", c.tail_rate}, {"tail_length", c.tail_length},
        {"toy", c.toy}};
  });
  registry.add<DogState>([](const DogState& s) {
    nlohmann::json states = nlohmann::json::array();
    for (std::uint32_t k = 0; k < s.states._length; ++k)
      states.push_back(s.states._buffer[k]);
    return nlohmann::json{
        {"id", s.id}, {"tick", s.tick}, {"step", s.step}, {"time", s.time}, {"states", states}};
  });
  registry.add<DogProfile>([](const DogProfile& p) {
    return nlohmann::json{{"id", p.id},
                          {"anxiety", p.anxiety},
                          {"acceptance", p.acceptance},
                          {"attachment", p.attachment}};
  });
  registry.add<DeviceIntent>([](const DeviceIntent& i) {
    nlohmann::json actions = nlohmann::json::array();
    for (std::uint32_t k = 0; k < i.actions._length; ++k) {
      const HumanAction& a = i.actions._buffer[k];
      actions.push_back(
          {{"index", a.index},
           {"time", a.time},
           {"who", a.who},
           {"kind", a.kind},
           {"target", a.has_target ? nlohmann::json(a.target_text) : nlohmann::json()}});
    }
    return nlohmann::json{{"id", i.id},
                          {"component", i.component},
                          {"role", i.role},
                          {"tick", i.tick},
                          {"actions", actions}};
  });
  registry.add<DeviceState>([](const DeviceState& s) {
    return nlohmann::json{{"id", s.id},
                          {"role", s.role},
                          {"mode", s.mode},
                          {"current_action", s.current_action},
                          {"actions_sent", s.actions_sent},
                          {"step", s.step}};
  });
  registry.add<ClockControl>([](const ClockControl& c) {
    return nlohmann::json{{"seq", c.seq},
                          {"paused", c.paused},
                          {"speed", c.speed},
                          {"steps", c.steps},
                          {"sender", c.sender}};
  });
  registry.add<OperatorCommand>([](const OperatorCommand& c) {
    return nlohmann::json{{"id", c.id}, {"seq", c.seq}, {"command", c.command}};
  });
  registry.add<ObserverEvent>([](const ObserverEvent& e) {
    return nlohmann::json{{"step", e.step},
                          {"time", e.time},
                          {"episode", e.episode},
                          {"behaviour", e.behaviour},
                          {"contact_owner", e.contact_owner},
                          {"contact_stranger", e.contact_stranger}};
  });
  registry.add<ObserverSummary>([](const ObserverSummary& s) {
    return nlohmann::json{
        {"steps", s.steps},
        {"duration", s.duration},
        {"report_json_bytes", s.report_json != nullptr ? std::strlen(s.report_json) : 0}};
  });
  registry.add<Frame>([](const Frame& f) {
    return nlohmann::json{{"camera", f.camera},     {"seq", f.seq},           {"step", f.step},
                          {"time", f.time},         {"width", f.width},       {"height", f.height},
                          {"encoding", f.encoding}, {"bytes", f.data._length}};
  });
}

}  // namespace ethoarena::sst_dds
