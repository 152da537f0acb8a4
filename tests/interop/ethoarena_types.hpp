#pragma once
/// @file
/// ethoarena's topic types, written by hand from idl/runtime/runtime.idl and idl/sst/sst.idl as an
/// independent DDS user would: plain C++ structs with the IDL's field order and types, and one
/// io() per struct for cdr_io.hpp. Every type is @final in our IDL, so its wire format is classic
/// CDR (XCDR1) without headers; the DDS type names are those `ethoarena topic list` prints.

#include <cstdint>
#include <string>
#include <vector>

#include "cdr_io.hpp"

namespace interop::ea {

// ---- idl/runtime/runtime.idl --------------------------------------------------------------------

struct Heartbeat {
  static constexpr const char* kTypeName = "ethoarena::runtime::Heartbeat";
  std::string name;  // @key
  std::string ns;
  std::uint8_t state = 0;
  double rate_hz = 0, measured_rate_hz = 0, period_s = 0;
  std::string last_error;
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;
  std::uint32_t pid = 0;
  std::string host;
  const std::string& key() const { return name; }
};
template <class Ar>
void io(Ar& ar, Heartbeat& v) {
  ar(v.name), ar(v.ns), ar(v.state), ar(v.rate_hz), ar(v.measured_rate_hz), ar(v.period_s);
  ar(v.last_error), ar(v.seq), ar(v.stamp_ns), ar(v.pid), ar(v.host);
}

struct ClockTick {
  static constexpr const char* kTypeName = "ethoarena::runtime::ClockTick";
  std::uint64_t seq = 0;
  std::int64_t sim_time_ns = 0, dt_ns = 0;
  bool last = false;
};
template <class Ar>
void io(Ar& ar, ClockTick& v) {
  ar(v.seq), ar(v.sim_time_ns), ar(v.dt_ns), ar(v.last);
}

struct ClockAck {
  static constexpr const char* kTypeName = "ethoarena::runtime::ClockAck";
  std::string participant;  // @key
  std::uint64_t seq = 0;
  const std::string& key() const { return participant; }
};
template <class Ar>
void io(Ar& ar, ClockAck& v) {
  ar(v.participant), ar(v.seq);
}

// ---- idl/sst/sst.idl ----------------------------------------------------------------------------

struct BodyState {
  double x = 0, y = 0, vx = 0, vy = 0, heading = 0;
};
template <class Ar>
void io(Ar& ar, BodyState& v) {
  ar(v.x), ar(v.y), ar(v.vx), ar(v.vy), ar(v.heading);
}

struct DogBody {
  BodyState body;
  double gaze = 0, tail_rate = 0, tail_length = 0;
};
template <class Ar>
void io(Ar& ar, DogBody& v) {
  ar(v.body), ar(v.gaze), ar(v.tail_rate), ar(v.tail_length);
}

struct HumanBody {
  BodyState body;
  std::uint8_t role = 0;
  bool in_room = false, sitting = false;
  std::uint8_t activity = 0;
};
template <class Ar>
void io(Ar& ar, HumanBody& v) {
  ar(v.body), ar(v.role), ar(v.in_room), ar(v.sitting), ar(v.activity);
}

struct ToyBody {
  double x = 0, y = 0, vx = 0, vy = 0;
  std::uint8_t holder = 0, last_thrower = 0;
};
template <class Ar>
void io(Ar& ar, ToyBody& v) {
  ar(v.x), ar(v.y), ar(v.vx), ar(v.vy), ar(v.holder), ar(v.last_thrower);
}

struct View {
  std::uint64_t step = 0;
  double time = 0;
  DogBody dog;
  HumanBody owner, stranger;
  ToyBody toy;
};
template <class Ar>
void io(Ar& ar, View& v) {
  ar(v.step), ar(v.time), ar(v.dog), ar(v.owner), ar(v.stranger), ar(v.toy);
}

enum class Phase : std::uint32_t { kInitial = 0, kDecision = 1, kFinal = 2 };

struct WorldUpdate {
  static constexpr const char* kTypeName = "ethoarena::sst::WorldUpdate";
  std::uint64_t tick = 0;
  Phase phase = Phase::kInitial;
  std::int32_t episode = 0;
  bool has_after = false;
  View after;
  bool has_decision = false;
  View decision;
};
template <class Ar>
void io(Ar& ar, WorldUpdate& v) {
  ar(v.tick), ar(v.phase), ar(v.episode), ar(v.has_after), ar(v.after), ar(v.has_decision);
  ar(v.decision);
}

struct DevicePose {
  static constexpr const char* kTypeName = "ethoarena::sst::DevicePose";
  std::string id;  // @key
  std::uint8_t kind = 0;
  double x = 0, y = 0, heading = 0, vx = 0, vy = 0;
  bool in_room = false;
  std::uint64_t step = 0;
  double time = 0;
  const std::string& key() const { return id; }
};
template <class Ar>
void io(Ar& ar, DevicePose& v) {
  ar(v.id), ar(v.kind), ar(v.x), ar(v.y), ar(v.heading), ar(v.vx), ar(v.vy), ar(v.in_room);
  ar(v.step), ar(v.time);
}

struct DogCommand {
  static constexpr const char* kTypeName = "ethoarena::sst::DogCommand";
  std::string id;  // @key
  std::uint64_t tick = 0, step = 0;
  double vx = 0, vy = 0, gaze = 0, tail_rate = 0, tail_length = 0;
  std::uint8_t toy = 0;
  const std::string& key() const { return id; }
};
template <class Ar>
void io(Ar& ar, DogCommand& v) {
  ar(v.id), ar(v.tick), ar(v.step), ar(v.vx), ar(v.vy), ar(v.gaze), ar(v.tail_rate);
  ar(v.tail_length), ar(v.toy);
}

struct NamedValue {
  std::string name;
  double value = 0;
};
template <class Ar>
void io(Ar& ar, NamedValue& v) {
  ar(v.name), ar(v.value);
}

struct DogState {
  static constexpr const char* kTypeName = "ethoarena::sst::DogState";
  std::string id;  // @key
  std::uint64_t tick = 0, step = 0;
  double time = 0;
  std::vector<double> states;
  const std::string& key() const { return id; }
};
template <class Ar>
void io(Ar& ar, DogState& v) {
  ar(v.id), ar(v.tick), ar(v.step), ar(v.time), ar(v.states);
}

struct DogInfo {
  static constexpr const char* kTypeName = "ethoarena::sst::DogInfo";
  std::string id;  // @key
  std::string profile_name, profile_file;
  double anxiety = 0, acceptance = 0, attachment = 0;
  std::vector<NamedValue> secondary;
  std::vector<std::string> state_names;
  const std::string& key() const { return id; }
};
template <class Ar>
void io(Ar& ar, DogInfo& v) {
  ar(v.id), ar(v.profile_name), ar(v.profile_file), ar(v.anxiety), ar(v.acceptance);
  ar(v.attachment), ar(v.secondary), ar(v.state_names);
}

struct HumanAction {
  std::uint32_t index = 0;
  double time = 0;
  std::uint8_t who = 0, kind = 0;
  bool has_target = false;
  std::uint8_t target_kind = 0;
  double target_x = 0, target_y = 0;
  std::uint8_t target_person = 0;
  std::string target_text;
};
template <class Ar>
void io(Ar& ar, HumanAction& v) {
  ar(v.index), ar(v.time), ar(v.who), ar(v.kind), ar(v.has_target), ar(v.target_kind);
  ar(v.target_x), ar(v.target_y), ar(v.target_person), ar(v.target_text);
}

struct DeviceIntent {
  static constexpr const char* kTypeName = "ethoarena::sst::DeviceIntent";
  std::string id;  // @key
  std::string component;
  std::uint8_t role = 0;
  std::uint64_t tick = 0;
  std::vector<HumanAction> actions;
  const std::string& key() const { return id; }
};
template <class Ar>
void io(Ar& ar, DeviceIntent& v) {
  ar(v.id), ar(v.component), ar(v.role), ar(v.tick), ar(v.actions);
}

struct DeviceState {
  static constexpr const char* kTypeName = "ethoarena::sst::DeviceState";
  std::string id;  // @key
  std::uint8_t role = 0;
  std::string mode, current_action;
  std::uint32_t actions_sent = 0;
  std::uint64_t step = 0;
  const std::string& key() const { return id; }
};
template <class Ar>
void io(Ar& ar, DeviceState& v) {
  ar(v.id), ar(v.role), ar(v.mode), ar(v.current_action), ar(v.actions_sent), ar(v.step);
}

struct OperatorCommand {
  static constexpr const char* kTypeName = "ethoarena::sst::OperatorCommand";
  std::string id;  // @key
  std::uint64_t seq = 0;
  std::string command;
  const std::string& key() const { return id; }
};
template <class Ar>
void io(Ar& ar, OperatorCommand& v) {
  ar(v.id), ar(v.seq), ar(v.command);
}

struct ObserverEvent {
  static constexpr const char* kTypeName = "ethoarena::sst::ObserverEvent";
  std::uint64_t step = 0;
  double time = 0;
  std::int32_t episode = 0;
  std::string behaviour;
  bool contact_owner = false, contact_stranger = false;
};
template <class Ar>
void io(Ar& ar, ObserverEvent& v) {
  ar(v.step), ar(v.time), ar(v.episode), ar(v.behaviour), ar(v.contact_owner);
  ar(v.contact_stranger);
}

struct ObserverSummary {
  static constexpr const char* kTypeName = "ethoarena::sst::ObserverSummary";
  std::uint64_t steps = 0;
  double duration = 0;
  std::string report_json;
};
template <class Ar>
void io(Ar& ar, ObserverSummary& v) {
  ar(v.steps), ar(v.duration), ar(v.report_json);
}

struct Frame {
  static constexpr const char* kTypeName = "ethoarena::sst::Frame";
  std::string camera;  // @key
  std::uint64_t seq = 0, step = 0;
  double time = 0;
  std::uint32_t width = 0, height = 0;
  std::string encoding;
  std::int64_t rendered_ns = 0;
  std::vector<std::uint8_t> data;
  const std::string& key() const { return camera; }
};
template <class Ar>
void io(Ar& ar, Frame& v) {
  ar(v.camera), ar(v.seq), ar(v.step), ar(v.time), ar(v.width), ar(v.height), ar(v.encoding);
  ar(v.rendered_ns), ar(v.data);
}

}  // namespace interop::ea
