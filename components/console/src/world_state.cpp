#include "ethoarena/console/world_state.hpp"

#include <fmt/format.h>

#include <cmath>

namespace ethoarena::console {
namespace {

using nlohmann::json;

const char* phase_name(sst_dds::Phase p) {
  switch (p) {
    case ethoarena_sst_PHASE_INITIAL:
      return "initial";
    case ethoarena_sst_PHASE_DECISION:
      return "running";
    case ethoarena_sst_PHASE_FINAL:
      return "ended";
  }
  return "?";
}

const char* activity_name(std::uint8_t a) {
  switch (a) {
    case 1:
      return "passive";
    case 2:
      return "invite_play";
    case 3:
      return "petting";
    default:
      return "none";
  }
}

const char* holder_name(std::uint8_t h) {
  switch (h) {
    case 1:
      return "dog";
    case 2:
      return "owner";
    case 3:
      return "stranger";
    default:
      return "none";
  }
}

json human(const ethoarena_sst_HumanBody& h) {
  return {{"x", h.body.x},
          {"y", h.body.y},
          {"vx", h.body.vx},
          {"vy", h.body.vy},
          {"heading", h.body.heading},
          {"in_room", h.in_room},
          {"sitting", h.sitting},
          {"activity", activity_name(h.activity)}};
}

}  // namespace

json to_json(const Event& e) {
  return {{"time", e.time}, {"kind", e.kind}, {"text", e.text}};
}

WorldState::WorldState(sst::Room room, DeviceIds ids) : room_(room), ids_(std::move(ids)) {}

void WorldState::on_pose(const sst_dds::DevicePose& pose, std::int64_t source_ns) {
  poses_[std::string(sst_dds::view(pose.id))] = pose;
  source_ns_ = std::max(source_ns_, source_ns);
}

Event& WorldState::push(std::string kind, std::string text) {
  if (events_.size() >= kEventLog) events_.pop_front();
  events_.push_back(Event{time(), std::move(kind), std::move(text)});
  return events_.back();
}

Event WorldState::add_event(std::string kind, std::string text) {
  return push(std::move(kind), std::move(text));
}

std::vector<Event> WorldState::on_world(const sst_dds::WorldUpdate& u, std::int64_t source_ns) {
  std::vector<Event> out;
  const std::optional<sst_dds::View> before = view_;
  const sst_dds::View* next = u.has_decision ? &u.decision : (u.has_after ? &u.after : nullptr);
  if (next != nullptr) view_ = *next;
  ++updates_;
  source_ns_ = std::max(source_ns_, source_ns);
  const std::string phase = phase_name(u.phase);
  if (phase != phase_) {
    phase_ = phase;
    if (phase_ == "running") out.push_back(push("run", "the test runs"));
    if (phase_ == "ended") out.push_back(push("run", "the test has ended"));
  }
  if (u.phase == ethoarena_sst_PHASE_DECISION && u.episode != 0 && u.episode != episode_) {
    episode_ = u.episode;
    out.push_back(push("episode", fmt::format("episode {} begins", episode_)));
  }
  if (before && view_) {
    const auto entry = [&](const char* who, bool was, bool is) {
      if (was == is) return;
      out.push_back(push(is ? "entry" : "exit",
                         fmt::format("{} {} the room", who, is ? "enters" : "leaves")));
    };
    entry("owner", before->owner.in_room, view_->owner.in_room);
    entry("stranger", before->stranger.in_room, view_->stranger.in_room);
    if (before->toy.holder != view_->toy.holder && view_->toy.holder != 0) {
      out.push_back(push("toy", fmt::format("the {} has the toy", holder_name(view_->toy.holder))));
    }
  }
  return out;
}

void WorldState::on_dog_state(const sst_dds::DogState& s) {
  states_.assign(s.states._buffer, s.states._buffer + s.states._length);
}

std::vector<Event> WorldState::on_dog_info(const sst_dds::DogInfo& info) {
  std::vector<Event> out;
  state_names_.clear();
  anxiety_index_.reset();
  for (std::uint32_t i = 0; i < info.state_names._length; ++i) {
    state_names_.emplace_back(sst_dds::view(info.state_names._buffer[i]));
    if (state_names_.back() == "DogAnxietyLevel") anxiety_index_ = i;
  }
  json secondary = json::object();
  for (std::uint32_t i = 0; i < info.secondary._length; ++i)
    secondary[std::string(sst_dds::view(info.secondary._buffer[i].name))] =
        info.secondary._buffer[i].value;
  const bool changed = !profile_.is_null() && (profile_["anxiety"] != info.anxiety ||
                                               profile_["acceptance"] != info.acceptance ||
                                               profile_["attachment"] != info.attachment);
  profile_ = {{"name", std::string(sst_dds::view(info.profile_name))},
              {"anxiety", info.anxiety},
              {"acceptance", info.acceptance},
              {"attachment", info.attachment},
              {"secondary", secondary}};
  if (changed) {
    out.push_back(push("profile", fmt::format("the dog brain runs anxiety {:.2f}, acceptance "
                                              "{:.2f}, attachment {:.2f}",
                                              info.anxiety, info.acceptance, info.attachment)));
  }
  return out;
}

std::vector<Event> WorldState::on_device_state(const sst_dds::DeviceState& s) {
  std::vector<Event> out;
  const std::string id(sst_dds::view(s.id));
  const std::string mode(sst_dds::view(s.mode));
  auto& d = devices_[id];
  if (!d.is_null() && d["mode"] != mode) {
    out.push_back(push("mode", fmt::format("{} follows {}", id,
                                           mode == "operator" ? "the operator" : "the script")));
  }
  d = {{"mode", mode}, {"action", std::string(sst_dds::view(s.current_action))}};
  return out;
}

std::vector<Event> WorldState::on_observer_event(const sst_dds::ObserverEvent& e) {
  std::vector<Event> out;
  if (e.episode != observer_episode_) {
    observer_episode_ = e.episode;
    // The observer knows the scenario's episode marks (world updates may carry none).
    if (e.episode > episode_) {
      episode_ = e.episode;
      out.push_back(push("episode", fmt::format("episode {} begins", episode_)));
    }
    class_seconds_.clear();
    observer_last_time_ = -1;
  }
  observer_class_ = std::string(sst_dds::view(e.behaviour));
  contact_owner_ = e.contact_owner;
  contact_stranger_ = e.contact_stranger;
  // Each event codes one step: the step's length is the time since the previous event.
  const double dt = observer_last_time_ < 0 ? 0.0 : e.time - observer_last_time_;
  if (dt > 0 && dt < 5.0) class_seconds_[observer_class_] += dt;
  observer_last_time_ = e.time;
  return out;
}

std::vector<Event> WorldState::on_summary(const sst_dds::ObserverSummary& s) {
  report_ = s.report_json != nullptr ? s.report_json : "";
  return {push("run", "the observer's report is ready (GET /api/report)")};
}

std::optional<std::array<double, 3>> WorldState::profile() const {
  if (profile_.is_null()) return std::nullopt;
  return std::array<double, 3>{profile_["anxiety"].get<double>(),
                               profile_["acceptance"].get<double>(),
                               profile_["attachment"].get<double>()};
}

json WorldState::state() const {
  json j{{"type", "state"},
         {"seq", updates_},
         {"source_ns", source_ns_},
         {"phase", phase_},
         {"episode", episode_},
         {"room",
          {{"width", room_.width},
           {"depth", room_.depth},
           {"wall", room_.wall},
           {"door_x", room_.door_x},
           {"door_width", room_.door_width},
           {"owner_chair", {room_.owner_chair.x(), room_.owner_chair.y()}},
           {"stranger_chair", {room_.stranger_chair.x(), room_.stranger_chair.y()}},
           {"dog_radius", room_.dog_radius},
           {"human_radius", room_.human_radius},
           {"toy_radius", room_.toy_radius}}}};
  if (view_) {
    const auto& v = *view_;
    const double anxiety =
        anxiety_index_ && *anxiety_index_ < states_.size() ? states_[*anxiety_index_] : 0.0;
    j["time"] = v.time;
    j["step"] = v.step;
    j["dog"] = {{"x", v.dog.body.x},
                {"y", v.dog.body.y},
                {"vx", v.dog.body.vx},
                {"vy", v.dog.body.vy},
                {"heading", v.dog.body.heading},
                {"gaze", v.dog.gaze},
                {"tail_rate", v.dog.tail_rate},
                {"tail_length", v.dog.tail_length},
                {"anxiety", anxiety}};
    j["owner"] = human(v.owner);
    j["stranger"] = human(v.stranger);
    j["toy"] = {{"x", v.toy.x}, {"y", v.toy.y}, {"holder", holder_name(v.toy.holder)}};
  } else {
    j["time"] = 0.0;
    j["step"] = 0;
  }
  // The newest authoritative poses (one World step ahead of the view while the world update of
  // the next step is not out yet).
  const auto pose = [&](const std::string& id, const char* key, bool heading) {
    const auto it = poses_.find(id);
    if (it == poses_.end() || !j.contains(key)) return;
    const auto& p = it->second;
    auto& e = j[key];
    e["x"] = p.x;
    e["y"] = p.y;
    e["vx"] = p.vx;
    e["vy"] = p.vy;
    if (heading) e["heading"] = p.heading;
    if (std::string(key) != "dog" && std::string(key) != "toy") e["in_room"] = p.in_room;
    j["step"] = std::max(j["step"].get<std::uint64_t>(), p.step);
    j["time"] = std::max(j["time"].get<double>(), p.time);
  };
  pose(ids_.dog, "dog", true);
  pose(ids_.owner, "owner", true);
  pose(ids_.stranger, "stranger", true);
  pose(ids_.toy, "toy", false);
  j["door"] = {{"x", room_.door_x}, {"y", room_.depth}, {"width", room_.door_width}};
  json automaton = json::array();
  for (std::size_t i = 0; i < state_names_.size(); ++i)
    automaton.push_back(
        {{"name", state_names_[i]}, {"value", i < states_.size() ? states_[i] : 0.0}});
  j["automaton"] = automaton;
  j["profile"] = profile_;
  json devices = json::object();
  for (const auto& [id, d] : devices_)
    devices[id] = d;
  j["devices"] = devices;
  json seconds = json::object();
  for (const char* c : {"playing", "door", "exploring", "passive"})
    seconds[c] = 0.0;
  for (const auto& [c, s] : class_seconds_)
    seconds[c] = std::round(s * 1000.0) / 1000.0;
  j["observer"] = {{"class", observer_class_},
                   {"episode", observer_episode_},
                   {"contact_owner", contact_owner_},
                   {"contact_stranger", contact_stranger_},
                   {"seconds", seconds}};
  j["report_ready"] = !report_.empty();
  return j;
}

}  // namespace ethoarena::console
