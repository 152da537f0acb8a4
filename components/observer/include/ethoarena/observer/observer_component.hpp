#pragma once
/// @file
/// ethoarena-observer: core/sst's Observer on the outside view only (the `after` state of every
/// step the arena publishes; never the dog's automaton). Publishes each step's classification
/// (ObserverEvent) and, when the arena announces the end, writes the same report directory as
/// `ethoarena sst run --inprocess` (report.json, report.txt, timeline.csv, plan_view.svg,
/// states.svg) and publishes the report (ObserverSummary). The timeline's state columns come from
/// the dog brain's DogState samples — what a lab's logging would record next to the coding.
///
/// It also watches every other component's heartbeat: one that goes dead during the run (five
/// silent heartbeat periods, or an error) makes the report degraded — which component, from its
/// last sign of life to its return or the end of the run, in simulated and wall time
/// (sst::ComponentLoss; docs/safety.md).

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/automaton/trace.hpp"
#include "ethoarena/runtime/component.hpp"
#include "ethoarena/runtime/heartbeat.hpp"
#include "ethoarena/sst/in_process_run.hpp"
#include "ethoarena/sst/observer.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::observer {

class ObserverComponent final : public runtime::Component {
 public:
  ObserverComponent();
  ~ObserverComponent() override;
  ObserverComponent(const ObserverComponent&) = delete;
  ObserverComponent& operator=(const ObserverComponent&) = delete;

  void declare(runtime::Parameters& p) override;
  void on_configure(runtime::ComponentContext& ctx) override;
  void on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) override;

  [[nodiscard]] bool finished() const noexcept { return finished_; }

 private:
  struct Topics;
  /// Returns true when the update for `tick` (or any, if tick == 0) was seen.
  bool take_updates(runtime::ComponentContext& ctx, std::uint64_t tick);
  void observe(const sst::Snapshot& after);
  void take_dog_topics();
  void finish(runtime::ComponentContext& ctx);
  /// Looks at the peers' heartbeats (at most every 100 ms unless `final`): opens a loss for a
  /// peer that went dead, closes it when the peer is heard again; `final`: the run ends, every
  /// peer not heard from now is lost up to here.
  void watch_peers(bool final);
  [[nodiscard]] sst::RunInstant now_instant() const;

  struct PeerWatch {
    std::uint64_t seq = 0;
    std::uint32_t pid = 0;
    sst::RunInstant heard;                 ///< its last heartbeat
    std::optional<std::size_t> open_loss;  ///< index into lost_ while it is lost
  };

  std::string out_;
  std::string scenario_path_;
  std::string model_path_;  ///< for the report's inputs (provenance)
  std::uint64_t seed_ = 1;
  double dt_ = 0.1;
  std::unique_ptr<Topics> topics_;
  std::unique_ptr<sst::Scenario> scenario_;
  std::unique_ptr<sst::Observer> observer_;
  sst::Room room_;
  std::string room_file_;
  sst::Tracks tracks_;
  std::uint64_t steps_ = 0;
  std::uint64_t last_step_ = 0;
  sst::Profile profile_;
  std::vector<std::string> secondary_names_;
  std::vector<double> secondary_values_;
  std::vector<std::string> state_names_;
  automaton::Trace trace_;
  std::uint64_t last_state_step_ = 0;
  std::size_t states_seen_ = 0;
  bool have_info_ = false;
  /// Dog states that came before the DogInfo naming their entries (the two writers are matched
  /// one after the other, so under load the first states can arrive first); appended to the trace
  /// when the info comes. Bounded by kMaxEarlyStates.
  std::vector<std::pair<double, std::vector<double>>> early_states_;
  static constexpr std::size_t kMaxEarlyStates = 100000;
  bool finished_ = false;
  std::string self_;
  std::optional<runtime::HeartbeatMonitor> monitor_;
  std::map<std::string, PeerWatch> peers_;
  std::vector<sst::ComponentLoss> lost_;
  std::chrono::steady_clock::time_point next_watch_{};
};

}  // namespace ethoarena::observer
