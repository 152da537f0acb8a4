#include "ethoarena/sst_dds/convert.hpp"

#include "ethoarena/runtime/runtime_types.hpp"

namespace ethoarena::sst_dds {
namespace {

ethoarena_sst_BodyState body(const sst::BodyView& b) {
  return {b.position.x(), b.position.y(), b.velocity.x(), b.velocity.y(), b.heading};
}

void body(const ethoarena_sst_BodyState& in, sst::BodyView& out) {
  out.position = {in.x, in.y};
  out.velocity = {in.vx, in.vy};
  out.heading = in.heading;
}

ethoarena_sst_HumanBody human(const sst::HumanView& h) {
  ethoarena_sst_HumanBody out{};
  out.body = body(h);
  out.role = static_cast<std::uint8_t>(h.role);
  out.in_room = h.in_room;
  out.sitting = h.sitting;
  out.activity = static_cast<std::uint8_t>(h.activity);
  return out;
}

sst::HumanView human(const ethoarena_sst_HumanBody& in) {
  sst::HumanView h;
  body(in.body, h);
  h.role = static_cast<sst::Role>(in.role);
  h.in_room = in.in_room;
  h.sitting = in.sitting;
  h.activity = static_cast<sst::HumanActivity>(in.activity);
  return h;
}

}  // namespace

View to_idl(const sst::Snapshot& s) {
  View v{};
  v.step = s.step;
  v.time = s.time;
  v.dog.body = body(s.dog);
  v.dog.gaze = s.dog.gaze;
  v.dog.tail_rate = s.dog.tail_rate;
  v.dog.tail_length = s.dog.tail_length;
  v.owner = human(s.human(sst::Role::kOwner));
  v.stranger = human(s.human(sst::Role::kStranger));
  v.toy.x = s.toy.position.x();
  v.toy.y = s.toy.position.y();
  v.toy.vx = s.toy.velocity.x();
  v.toy.vy = s.toy.velocity.y();
  v.toy.holder = static_cast<std::uint8_t>(s.toy.holder);
  v.toy.last_thrower = static_cast<std::uint8_t>(s.toy.last_thrower);
  return v;
}

sst::Snapshot from_idl(const View& v) {
  sst::Snapshot s;
  s.step = v.step;
  s.time = v.time;
  body(v.dog.body, s.dog);
  s.dog.gaze = v.dog.gaze;
  s.dog.tail_rate = v.dog.tail_rate;
  s.dog.tail_length = v.dog.tail_length;
  s.humans[static_cast<int>(sst::Role::kOwner)] = human(v.owner);
  s.humans[static_cast<int>(sst::Role::kStranger)] = human(v.stranger);
  s.toy.position = {v.toy.x, v.toy.y};
  s.toy.velocity = {v.toy.vx, v.toy.vy};
  s.toy.holder = static_cast<sst::ToyHolder>(v.toy.holder);
  s.toy.last_thrower = static_cast<sst::ToyHolder>(v.toy.last_thrower);
  return s;
}

DogCommand to_idl(const sst::DogCommand& c, std::string_view dog_id, std::uint64_t tick,
                  std::uint64_t step) {
  DogCommand out{};
  runtime::copy_bounded(out.id, dog_id);
  out.tick = tick;
  out.step = step;
  out.vx = c.velocity.x();
  out.vy = c.velocity.y();
  out.gaze = c.gaze;
  out.tail_rate = c.tail_rate;
  out.tail_length = c.tail_length;
  out.toy = static_cast<std::uint8_t>(c.toy);
  return out;
}

sst::DogCommand from_idl(const DogCommand& c) {
  sst::DogCommand out;
  out.velocity = {c.vx, c.vy};
  out.gaze = c.gaze;
  out.tail_rate = c.tail_rate;
  out.tail_length = c.tail_length;
  out.toy = static_cast<sst::ToyAction>(c.toy);
  return out;
}

HumanAction to_idl(const sst::Action& a, std::uint32_t index) {
  HumanAction out{};
  out.index = index;
  out.time = a.time;
  out.who = static_cast<std::uint8_t>(a.who);
  out.kind = static_cast<std::uint8_t>(a.kind);
  out.has_target = a.target.has_value();
  if (a.target) {
    out.target_kind = static_cast<std::uint8_t>(a.target->kind);
    out.target_x = a.target->place.x();
    out.target_y = a.target->place.y();
    out.target_person = static_cast<std::uint8_t>(a.target->person);
    runtime::copy_bounded(out.target_text, a.target->text);
  }
  return out;
}

sst::Action from_idl(const HumanAction& a) {
  sst::Action out;
  out.time = a.time;
  out.who = static_cast<sst::Role>(a.who);
  out.kind = static_cast<sst::ActionKind>(a.kind);
  if (a.has_target) {
    sst::Target t;
    t.kind = static_cast<sst::Target::Kind>(a.target_kind);
    t.place = {a.target_x, a.target_y};
    t.person = static_cast<sst::Role>(a.target_person);
    t.text = view(a.target_text);
    out.target = t;
  }
  return out;
}

}  // namespace ethoarena::sst_dds
