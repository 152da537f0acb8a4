#pragma once
/// @file
/// ethoarena-cyberdevice --role owner|stranger|toy --id ID: one participant of the test. A human
/// device announces its intent — the scenario's actions for its role, or an operator's command from
/// the operator topic — ahead of time on the intent topic; the arena fires each when the World
/// reaches its time and moves the person's body (a VirCA cyberdevice: intent here, body in the
/// arena). In lock-step mode it answers every tick with exactly one intent (often empty). A toy
/// device has no script; it takes operator commands (e.g. `throw_toy`) for the person who holds it.
/// It publishes its own DeviceState (transient-local) for consoles. The operator commands
/// `operator` and `script` switch a scripted device to operator mode (the console's take-over: only
/// operator commands move the person) and back to the script.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/runtime/component.hpp"
#include "ethoarena/sst/scenario.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::cyberdevice {

enum class DeviceRole : std::uint8_t { kOwner = 0, kStranger = 1, kToy = 2 };
/// "owner", "stranger", "toy"; throws Error(kValidation) otherwise.
[[nodiscard]] DeviceRole device_role_from_string(const std::string& text);

/// Index offset of operator actions: above every scripted action, so a scenario never reorders
/// them.
inline constexpr std::uint32_t kOperatorIndexBase = 1'000'000;

/// Parses an operator command ("walk_to 2.0,3.5", "sit owner_chair", "leave") for `who` at `time`.
/// Throws ethoarena::Error (parse) naming the command.
[[nodiscard]] sst::Action parse_operator_command(const std::string& command, sst::Role who,
                                                 double time);

class CyberdeviceComponent final : public runtime::Component {
 public:
  CyberdeviceComponent();
  ~CyberdeviceComponent() override;
  CyberdeviceComponent(const CyberdeviceComponent&) = delete;
  CyberdeviceComponent& operator=(const CyberdeviceComponent&) = delete;

  void declare(runtime::Parameters& p) override;
  void on_configure(runtime::ComponentContext& ctx) override;
  void on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) override;

 private:
  struct Topics;
  /// Announces what is due at `update` (and queued operator actions); true when an intent went
  /// out. `always_send` (lock-step): answer every tick, with an empty intent or — a scripted
  /// device with nothing due for a while — with a horizon instead (lockstep_horizon()).
  bool handle_update(runtime::ComponentContext& ctx, const sst_dds::WorldUpdate& update,
                     bool always_send);
  /// Lock-step: the last tick up to which this device has nothing to announce, counted from
  /// `update` (a decision); 0 when that is not beyond this tick. The script's announcements depend
  /// on the World's time alone (an action is announced lookahead_s before it is due, whatever
  /// the World looks like), so the next one, the end of the run and `horizon_s` bound it; an
  /// operator (held, or a queued command) makes it "now".
  [[nodiscard]] std::uint64_t lockstep_horizon(const sst_dds::WorldUpdate& update) const;
  void take_operator_commands(runtime::ComponentContext& ctx);
  /// Real time: subscribes to the world updates (once), each handled as it comes.
  void follow_world(runtime::ComponentContext& ctx);
  void publish_state(std::uint64_t step);
  /// The operator takes the person over ("operator") or hands it back ("script"): while held the
  /// script's actions are skipped; on release the latest scripted action that is due is re-issued,
  /// so the person goes on as the script says.
  void set_held(runtime::ComponentContext& ctx, bool held);

  std::string id_;
  DeviceRole role_ = DeviceRole::kOwner;
  bool scripted_ = true;
  double lookahead_ = 0.25;
  double horizon_s_ = 2.0;  ///< lock-step: the longest horizon, in simulated seconds
  std::unique_ptr<Topics> topics_;
  std::unique_ptr<sst::Scenario> scenario_;
  std::vector<std::pair<std::uint32_t, sst::Action>> script_;  ///< this role's actions, in order
  std::size_t next_ = 0;
  std::vector<std::pair<std::uint32_t, sst::Action>> operator_queue_;
  std::uint32_t operator_seq_ = 0;
  std::uint32_t sent_ = 0;
  std::string current_ = "-";
  double time_ = 0.0;
  bool finished_ = false;
  bool held_ = false;  ///< an operator holds the person (operator mode)
  std::uint64_t step_ = 0;
  std::uint64_t promised_ = 0;  ///< lock-step: the horizon given (no answers up to this tick)
};

}  // namespace ethoarena::cyberdevice
