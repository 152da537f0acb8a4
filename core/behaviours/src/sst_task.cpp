#include "ethoarena/behaviours/sst_task.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "ethoarena/common/error.hpp"

namespace ethoarena::behaviours {

SstTask::SstTask() = default;
SstTask::~SstTask() = default;

friq::Discrete SstTask::action_space() const {
  return {static_cast<std::int64_t>(levels().size()), 0};
}

friq::ResetResult SstTask::reset(std::optional<std::uint64_t> seed) {
  if (seed) rng_ = sst::Random(*seed);
  EpisodeScript script = draw(rng_);
  sst::WorldSettings settings;
  settings.room = room_;
  settings.room.dog_start = script.dog_start;
  settings.room.toy_start = script.toy_start;
  // The world and the humans get their own seeds from the stream (jitter, throws).
  const auto world_seed = static_cast<std::uint64_t>(rng_.uniform() * 0x1.0p53);
  world_ = std::make_unique<sst::World>(settings, world_seed);
  scenario_ = std::make_unique<sst::Scenario>(
      sst::Scenario::parse(script.scenario, "<generated episode>", room_));
  player_ = std::make_unique<sst::ScenarioPlayer>(*scenario_, room_, world_seed);
  start_time_ = world_->time();
  // The first control step places the humans (`appear`), so the first observation sees them.
  player_->update(world_->snapshot(), kControlPeriod, *world_);
  world_->step(kControlPeriod);
  success_ = false;
  collision_ = false;
  const sst::Snapshot view = world_->snapshot();
  start_episode(view);
  return {observe(view), {}};
}

friq::StepResult SstTask::step(std::int64_t action) {
  if (!world_) throw Error(ErrorCategory::kValidation, "step() before reset()");
  const friq::Discrete space = action_space();
  if (!space.contains(action)) {
    throw Error(ErrorCategory::kValidation, fmt::format("action {} not in Discrete({}, start={})",
                                                        action, space.n, space.start));
  }
  const double level = levels()[static_cast<std::size_t>(action - space.start)];
  const sst::Snapshot before = world_->snapshot();
  player_->update(before, kControlPeriod, *world_);
  world_->apply_dog(command(level, world_->snapshot()));
  world_->step(kControlPeriod);
  const sst::Snapshot after = world_->snapshot();
  const Judgement j = judge(before, after, level);
  friq::StepResult result;
  result.observation = observe(after);
  result.reward = j.reward;
  result.terminated = j.terminated;
  result.info = {{"success", success_ ? 1.0 : 0.0}, {"collision", collision_ ? 1.0 : 0.0}};
  return result;
}

const sst::World& SstTask::world() const {
  if (!world_) throw Error(ErrorCategory::kValidation, "no episode yet (reset() first)");
  return *world_;
}

double SstTask::time() const {
  return world().time() - start_time_;
}

void ScriptText::add(double time, std::string statement) {
  lines_.emplace_back(time, std::move(statement));
}

std::string ScriptText::str() const {
  auto sorted = lines_;
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::string text = header_;
  for (const auto& [time, statement] : sorted)
    text += fmt::format("{:.1f} {}\n", time, statement);
  return text;
}

sst::Vec2 random_place(sst::Random& rng, const sst::Room& room, double margin) {
  return {rng.uniform(margin, room.width - margin), rng.uniform(margin, room.depth - margin)};
}

std::string place_text(const sst::Vec2& p) {
  return fmt::format("{:.3f},{:.3f}", p.x(), p.y());
}

double chair_distance(const sst::Vec2& p, const sst::Vec2& centre, const sst::Room& room) {
  const double h = room.chair_size / 2;
  const double dx = std::max(0.0, std::abs(p.x() - centre.x()) - h);
  const double dy = std::max(0.0, std::abs(p.y() - centre.y()) - h);
  return std::hypot(dx, dy);
}

bool clear_of_chairs(const sst::Vec2& p, const sst::Room& room, double gap) {
  return chair_distance(p, room.owner_chair, room) >= gap &&
         chair_distance(p, room.stranger_chair, room) >= gap;
}

sst::Vec2 arrive(const sst::Vec2& from, const sst::Vec2& to, double stop, double slow) {
  const sst::Vec2 d = to - from;
  const double n = d.norm();
  if (n <= stop || n < 1e-9) return sst::Vec2::Zero();
  return d / n * std::min(1.0, (n - stop) / slow);
}

sst::DogCommand fuse(const sst::Snapshot& view, const std::vector<Proposal>& proposals,
                     double& gaze) {
  std::vector<automaton::MovementProposal> movements;
  for (const auto& p : proposals)
    movements.push_back(p.movement);
  const automaton::Fusion fusion({.sharpness = 2.0, .min_weight = 0.03, .max_speed = 1.0});
  const auto w = fusion.resolved_weights(movements);
  double best = 0.05;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i] > best) {
      best = w[i];
      const sst::Vec2 d = proposals[i].look_at - view.dog.position;
      gaze = std::atan2(d.y(), d.x());
    }
  }
  sst::DogCommand cmd;
  cmd.velocity = kDogMaxSpeed * fusion.fuse_movement(movements);
  cmd.gaze = gaze;
  return cmd;
}

bool facing(const sst::Snapshot& view, const sst::Vec2& target, double degrees) {
  const sst::Vec2 d = target - view.dog.position;
  if (d.norm() < 1e-9) return true;
  const double a = std::atan2(d.y(), d.x()) - view.dog.gaze;
  const double wrapped = std::remainder(a, 2 * std::numbers::pi);
  return std::abs(wrapped) <= degrees * std::numbers::pi / 180.0;
}

}  // namespace ethoarena::behaviours
