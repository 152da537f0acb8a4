#pragma once
/// @file
/// ethoarena-arena: owns the World (through ArenaSim), fires the humans' announced actions, applies
/// the dog brain's commands, publishes the authoritative state (WorldUpdate, DevicePose per device)
/// and, in lock-step mode, is the clock master. Renders the room offscreen and publishes JPEG
/// frames (and PNG files with `frames_out`).
///
/// Lock-step protocol, one tick per step (docs/distributed.md):
///   tick 1: phase initial — devices announce their first actions;
///   tick n: ArenaSim::begin_step → update(decision, after of the previous step) → tick → dog brain
///           answers with DogCommand(tick n), devices with DeviceIntent(tick n), observer codes
///           `after` → all acked → ArenaSim::end_step(command);
///   last:   phase final with the state after the last step; the observer writes the report.
/// A dog brain that is not (or no longer) registered gets the dog stopped, and so does one whose
/// command does not arrive within `command_timeout_s` (real-time mode: no fresh command).
/// Real time: the World advances by dt per dt of wall clock; before its first step the arena
/// publishes the initial view (phase initial) and waits up to `start_timeout_s` until the devices
/// announced the scenario's actions due at t = 0, so they fire at t = 0 as in the in-process run.
///
/// Intelligent Space mode (`tracked: dog[,owner,…]`, real time only): the tracked bodies follow the
/// observed poses on `observed_pose_topic` (the vision adapter's `pose_topic`) instead of being
/// simulated (TrackedBodies); the test starts once each was seen (or after
/// `track_start_timeout_s`); a body whose poses stop is held and reported — in the log and on
/// ethoarena/ispace/arena/tracking (TrackedBody) — and picked up again when they return.

#include <chrono>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "ethoarena/arena/arena_sim.hpp"
#include "ethoarena/arena/tracked_bodies.hpp"
#include "ethoarena/render/gl_context.hpp"
#include "ethoarena/render/jpeg.hpp"
#include "ethoarena/render/scene_renderer.hpp"
#include "ethoarena/runtime/clock.hpp"
#include "ethoarena/runtime/component.hpp"
#include "ethoarena/sst/scenario.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::arena {

class ArenaComponent final : public runtime::Component {
 public:
  ArenaComponent();
  ~ArenaComponent() override;
  ArenaComponent(const ArenaComponent&) = delete;
  ArenaComponent& operator=(const ArenaComponent&) = delete;

  void declare(runtime::Parameters& p) override;
  void on_configure(runtime::ComponentContext& ctx) override;
  void on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) override;
  void on_shutdown(runtime::ComponentContext& ctx) override;

  /// Frames rendered so far (for tests).
  [[nodiscard]] std::uint64_t frames() const noexcept { return frame_seq_; }

 private:
  struct Topics;

  void lockstep_step(runtime::ComponentContext& ctx);
  void realtime_step(runtime::ComponentContext& ctx);
  void publish_update(std::uint64_t tick, sst_dds::Phase phase,
                      const std::optional<sst::Snapshot>& decision);
  /// Lock-step: whether the scripted devices get this tick's update (device_world): the first and
  /// last tick, and a tick beyond some device's horizon.
  [[nodiscard]] bool devices_need(std::uint64_t tick, sst_dds::Phase phase);
  void publish_poses(const sst::Snapshot& view);
  /// Announces the intents' actions; the devices whose intent names `tick` go into `heard` and
  /// (lock-step) their intent counts as their ack of it.
  void take_intents(std::uint64_t tick, std::set<std::string>* heard);
  /// Lock-step: the dog brain's command of `tick` into command_ (it counts as the brain's ack).
  void take_command(std::uint64_t tick);
  /// Lock-step: publishes the tick and waits for its acks, answers counting as acks.
  void step_master(std::uint64_t tick, bool last);
  void wait_for_intents(runtime::ComponentContext& ctx, std::uint64_t tick);
  [[nodiscard]] sst::DogCommand wait_for_command(runtime::ComponentContext& ctx,
                                                 std::uint64_t tick);
  [[nodiscard]] sst::DogCommand latest_command(runtime::ComponentContext& ctx);
  void take_dog_state();
  void maybe_render(const sst::Snapshot& view, bool force);
  /// The frame as JPEG on the frame topic.
  void publish_frame(const sst::Snapshot& view, const render::Image& image);
  [[nodiscard]] double since_start_s() const;
  void take_observations(runtime::ComponentContext& ctx);
  [[nodiscard]] bool realtime_ready(runtime::ComponentContext& ctx);
  /// Real time: takes the operator's clock control (pause, single steps, speed; docs/console.md).
  void take_clock_control(runtime::ComponentContext& ctx);
  void publish_tracking();

  // parameters
  std::string scenario_path_;
  std::vector<sst::EpisodeMark> episode_marks_;  ///< to stamp frames with their episode
  std::uint64_t seed_ = 1;
  double dt_ = 0.1;
  double command_wait_ = 0.5;  ///< share of a real-time step waited for the step's command
  std::uint64_t late_command_steps_ = 0;  ///< real-time steps acting on an older command
  bool lockstep_ = true;
  std::vector<std::string> participants_;
  std::vector<std::string> devices_;
  std::string dog_brain_;
  std::chrono::nanoseconds step_timeout_{};
  std::chrono::nanoseconds start_timeout_{};
  std::chrono::nanoseconds command_timeout_{};
  double frame_rate_ = 0;
  int frame_width_ = 640;
  int frame_height_ = 480;
  std::string frames_out_;
  std::string dog_id_, owner_id_, stranger_id_, toy_id_;
  std::string anxiety_state_;
  std::string observed_topic_;
  std::chrono::nanoseconds track_start_timeout_{};

  std::unique_ptr<Topics> topics_;
  std::optional<runtime::LockstepMaster> master_;
  std::unique_ptr<ArenaSim> sim_;
  sst::Room room_;
  std::optional<sst::Snapshot> last_after_;
  bool started_ = false;
  bool done_ = false;
  bool dog_stopped_reported_ = false;
  std::set<std::string> lost_devices_;
  // Lock-step, the tick in progress: the devices whose intent came, the dog brain's command.
  std::set<std::string> heard_;
  std::optional<sst::DogCommand> command_;

  // Intelligent Space: bodies that follow observed poses
  std::optional<TrackedBodies> tracking_;
  std::string component_name_;  ///< in TrackedBody samples
  std::chrono::steady_clock::time_point created_at_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point next_tracking_status_{};

  // real-time start: the initial view out, then the first actions and tracked bodies awaited
  std::vector<std::uint32_t> first_actions_;  ///< scenario indices of the actions due at t = 0
  bool initial_sent_ = false;
  bool actions_wait_done_ = false;
  bool actions_wait_reported_ = false;
  bool tracking_wait_done_ = false;
  bool tracking_wait_reported_ = false;
  std::chrono::steady_clock::time_point actions_deadline_{};
  std::chrono::steady_clock::time_point track_deadline_{};

  // real-time: the newest command and when it arrived
  std::optional<sst::DogCommand> latest_;
  std::chrono::steady_clock::time_point latest_at_{};
  std::chrono::steady_clock::time_point next_realtime_step_{};
  // The operator's clock control (real time only): paused, single steps still to make, speed.
  bool clock_paused_ = false;
  std::uint64_t clock_steps_seen_ = 0;
  std::uint64_t clock_steps_pending_ = 0;
  double clock_speed_ = 1.0;
  std::chrono::steady_clock::time_point started_at_{};
  std::uint64_t last_decision_step_ = 0;
  std::chrono::steady_clock::time_point last_decision_at_{};
  std::vector<double> latencies_us_;
  std::vector<double> command_hop_us_;  // real time: the fresh command's DDS one-way latency
  bool fresh_command_ = false;

  // dog state → anxiety colour
  std::optional<std::size_t> anxiety_index_;
  double anxiety_ = 0.0;

  // rendering
  std::unique_ptr<render::GlContext> gl_;
  std::unique_ptr<render::SceneRenderer> renderer_;
  std::unique_ptr<render::JpegEncoder> jpeg_;
  double next_frame_time_ = 0.0;
  std::uint64_t frame_seq_ = 0;
};

}  // namespace ethoarena::arena
