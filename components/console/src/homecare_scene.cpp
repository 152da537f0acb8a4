#include "ethoarena/console/homecare_scene.hpp"

#include <fmt/format.h>

#include "ethoarena/homecare/geometry.hpp"
#include "ethoarena/homecare/monitoring_run.hpp"
#include "ethoarena/homecare/routine.hpp"
#include "ethoarena/homecare_dds/convert.hpp"
#include "ethoarena/runtime/runtime_types.hpp"

namespace ethoarena::console {
namespace {
using nlohmann::json;
using runtime::bounded_view;
using runtime::Reader;
using runtime::Topic;
using runtime::Writer;
constexpr auto kPushPeriod = std::chrono::milliseconds(40);  ///< at most 25 states a second

json rect(const homecare::Rect& r) {
  return json::array({r.x0, r.y0, r.x1, r.y1});
}

homecare::Scene load(const std::filesystem::path& file) {
  homecare::RunOptions o;
  o.scene_file = file;
  return homecare::load_scene(homecare::checked_options(o).scene_file);
}

std::string alert_line(const homecare::Alert& a) {
  return fmt::format("alert {} ({}, {}{}): {}", a.id, homecare::to_string(a.reason),
                     a.room.empty() ? "?" : a.room, a.zone.empty() ? "" : ", " + a.zone,
                     homecare::to_string(a.level));
}
}  // namespace

struct HomecareScene::Topics {
  explicit Topics(const runtime::Participant& p)
      : resident(p, homecare_dds::topics::resident_step),
        fix(p, homecare_dds::topics::fix),
        robot(p, homecare_dds::topics::robot),
        alert(p, homecare_dds::topics::alert),
        ack(p, homecare_dds::topics::alert_ack),
        incident(p, homecare_dds::topics::incident_command),
        // A shallow history: the console shows the newest; the run's own readers keep every step.
        resident_reader(resident, {}, runtime::with_depth(homecare_dds::topics::kStepQos, 8)),
        fix_reader(fix),
        robot_reader(robot),
        alert_reader(alert, {}, runtime::with_depth(homecare_dds::topics::alert.qos, 16)),
        ack_reader(ack),
        incident_writer(incident) {}
  Topic<homecare_dds::ResidentStep> resident;
  Topic<homecare_dds::TagFix> fix;
  Topic<homecare_dds::RobotState> robot;
  Topic<homecare_dds::Alert> alert;
  Topic<homecare_dds::AlertAck> ack;
  Topic<homecare_dds::IncidentCommand> incident;
  Reader<homecare_dds::ResidentStep> resident_reader;
  Reader<homecare_dds::TagFix> fix_reader;
  Reader<homecare_dds::RobotState> robot_reader;
  Reader<homecare_dds::Alert> alert_reader;
  Reader<homecare_dds::AlertAck> ack_reader;
  Writer<homecare_dds::IncidentCommand> incident_writer;
};

HomecareScene::HomecareScene(const runtime::Participant& participant,
                             const std::filesystem::path& scene_file)
    : scene_(load(scene_file)), topics_(std::make_unique<Topics>(participant)) {}

HomecareScene::~HomecareScene() = default;

std::vector<dds_entity_t> HomecareScene::readers() const {
  return {topics_->resident_reader.handle(), topics_->fix_reader.handle(),
          topics_->robot_reader.handle(), topics_->alert_reader.handle(),
          topics_->ack_reader.handle()};
}

Event& HomecareScene::push_event(std::string kind, std::string text) {
  events_.push_back({time_, std::move(kind), std::move(text)});
  while (events_.size() > WorldState::kEventLog)
    events_.pop_front();
  return events_.back();
}

Event HomecareScene::add_event(std::string kind, std::string text) {
  return push_event(std::move(kind), std::move(text));
}

std::vector<Event> HomecareScene::take(bool& push) {
  std::vector<Event> out;
  for (const auto& s : topics_->resident_reader.take(32)) {
    if (!s.valid()) continue;
    resident_ = Resident{s->tag_x,   s->tag_y,   s->tag_z,
                         s->posture, s->walking, std::string(bounded_view(s->doing))};
  }
  for (const auto& s : topics_->fix_reader.take(32)) {
    if (s.valid()) fix_ = s.data();
  }
  for (const auto& s : topics_->robot_reader.take(32)) {
    if (!s.valid()) continue;
    robot_ = s.data();
    time_ = std::max(time_, s->time);
  }
  for (const auto& s : topics_->alert_reader.take(16)) {
    if (!s.valid()) continue;
    const homecare::Alert a = homecare_dds::from_idl(s.data());
    const bool is_new = !alert_ || alert_->id != s->id;
    const bool changed =
        is_new || alert_->level != s->level || alert_->acknowledged != s->acknowledged;
    alert_ = s.data();
    if (!changed) continue;
    std::string text = alert_line(a);
    if (is_new) text += ": " + a.text();
    if (a.acknowledged) text += " (acknowledged)";
    out.push_back(push_event("alert", std::move(text)));
  }
  for (const auto& s : topics_->ack_reader.take(16)) {
    if (!s.valid()) continue;
    acks_.push_back(s.data());
    while (acks_.size() > kAcks)
      acks_.pop_front();
    out.push_back(
        push_event("ack", fmt::format("{} acknowledged alert {}", bounded_view(s->by), s->id)));
  }
  const auto now = std::chrono::steady_clock::now();
  if (!out.empty() || now - last_push_ >= kPushPeriod) {
    push = true;
    last_push_ = now;
  }
  return out;
}

json HomecareScene::apartment_json(const homecare::Apartment& a, double t) {
  json rooms = json::array();
  for (const auto& r : a.rooms) {
    json parts = json::array();
    for (const auto& p : r.parts)
      parts.push_back(rect(p));
    rooms.push_back({{"name", r.name}, {"parts", parts}});
  }
  json doors = json::array();
  for (const auto& d : a.doorways)
    doors.push_back({{"rect", rect(d.area)}, {"front_door", d.front_door}});
  json furniture = json::array();
  for (const auto& f : a.furniture)
    furniture.push_back({{"name", f.name}, {"rect", rect(f.footprint)}, {"rest", f.rest}});
  json zones = json::array();
  for (const auto& z : a.zones)
    zones.push_back({{"name", z.name}, {"rect", rect(z.area)}, {"active", z.active(t)}});
  return {{"width", a.width},  {"depth", a.depth},       {"rooms", rooms},
          {"doorways", doors}, {"furniture", furniture}, {"zones", zones}};
}

json HomecareScene::state() const {
  json j;
  j["type"] = "state";  // the WebSocket message's type, as the SST's state
  j["scene"] = "homecare";
  j["time"] = time_;
  j["clock"] = homecare::clock_text(time_);
  j["phase"] = robot_ ? "running" : "waiting";
  j["apartment"] = apartment_json(scene_.apartment, time_);
  j["resident"] = nullptr;
  if (resident_) {
    const auto posture =
        static_cast<homecare::Posture>(std::min<std::uint8_t>(resident_->posture, 3));
    j["resident"] = {{"x", resident_->x},
                     {"y", resident_->y},
                     {"z", resident_->z},
                     {"posture", homecare::to_string(posture)},
                     {"walking", resident_->walking},
                     {"doing", resident_->doing},
                     {"room", scene_.apartment.room_name({resident_->x, resident_->y})}};
  }
  j["fix"] =
      fix_ ? json{{"x", fix_->x}, {"y", fix_->y}, {"z", fix_->z}, {"time", fix_->time}} : json();
  j["robot"] = nullptr;
  if (robot_) {
    const auto led = static_cast<homecare::LedColour>(std::min<std::uint8_t>(robot_->led, 4));
    j["robot"] = {{"x", robot_->x},
                  {"y", robot_->y},
                  {"theta", robot_->theta},
                  {"v", robot_->v},
                  {"led", homecare::to_string(led)},
                  {"led_on", robot_->led_on},
                  {"left_ear_deg", robot_->left_ear_deg},
                  {"right_ear_deg", robot_->right_ear_deg},
                  {"speech", bounded_view(robot_->speech)}};
  }
  j["alert"] = nullptr;
  if (alert_ && alert_->id != 0) {
    const homecare::Alert a = homecare_dds::from_idl(*alert_);
    j["alert"] = {{"id", a.id},
                  {"level", homecare::to_string(a.level)},
                  {"reason", homecare::to_string(a.reason)},
                  {"room", a.room},
                  {"zone", a.zone},
                  {"raised", a.raised},
                  {"acknowledged", a.acknowledged},
                  {"text", a.text()}};
  }
  json acks = json::array();
  for (const auto& a : acks_)
    acks.push_back({{"id", a.id}, {"time", a.time}, {"by", bounded_view(a.by)}});
  j["acks"] = acks;
  json kinds = json::array();
  for (int k = 0; k < homecare::kIncidentKinds; ++k)
    kinds.push_back(homecare::to_string(static_cast<homecare::IncidentKind>(k)));
  j["incidents"] = {{"kinds", kinds}, {"sent", incidents_sent_}};
  return j;
}

std::optional<std::string> HomecareScene::command(const std::string& who, const ClientCommand& c) {
  const auto* t = std::get_if<TriggerIncident>(&c);
  if (t == nullptr) return std::nullopt;
  ++incidents_sent_;
  topics_->incident_writer.write(
      homecare_dds::incident_command(t->kind, t->zone, 0, who, incidents_sent_));
  return fmt::format("incident {} sent to the resident{}", homecare::to_string(t->kind),
                     t->zone.empty() ? "" : " (zone " + t->zone + ")");
}

}  // namespace ethoarena::console
