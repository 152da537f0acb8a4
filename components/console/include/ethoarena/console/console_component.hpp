#pragma once
/// @file
/// ethoarena-console: the operator console of a running Strange Situation Test (docs/console.md).
/// A DDS component that subscribes to the test's topics (world, poses, dog state and info, device
/// states, observer events and report, frames, heartbeats), keeps a WorldState, and serves it to
/// browsers over HTTP + WebSocket (HttpServer). Operators' commands become DDS samples: clock
/// control (pause, resume, step, speed → the arena), operator commands to a cyberdevice (take over
/// → the device follows the operator; walk, sit, pet, play, throw, leave, enter; release → back to
/// the script), live profile changes (→ the dog brain) and movement recordings (the recorder's
/// file format, replayable with `ethoarena replay`). Every command is logged with who sent it.
/// With `scene: homecare` the state and the scene's commands come from a ConsoleScene plug-in
/// (HomecareScene) instead; server, access, flood limits and protocol checks stay the same.

#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "ethoarena/console/claims.hpp"
#include "ethoarena/console/console_scene.hpp"
#include "ethoarena/console/http_server.hpp"
#include "ethoarena/console/world_state.hpp"
#include "ethoarena/runtime/component.hpp"

namespace ethoarena::recording {
class Recorder;
}

namespace ethoarena::console {

/// The console's web root: `web_root` when given, else `<exe>/../share/ethoarena/console/web`
/// (installed), else the first `components/console/web` walking up from the executable (a build
/// tree inside the source tree), else the source tree this was built from. Error (io) when none
/// holds index.html.
[[nodiscard]] std::filesystem::path find_web_root(const std::filesystem::path& web_root = {});

/// The console's command line with its shorthands expanded: `--listen A`, `--tokens F`,
/// `--tls-cert F`, `--tls-key F`, `--web-root D` become `--param listen=A` etc.
[[nodiscard]] std::vector<std::string> expand_shorthands(int argc, char** argv);

class ConsoleComponent final : public runtime::Component, public ConsoleBackend {
 public:
  ConsoleComponent();
  ~ConsoleComponent() override;
  ConsoleComponent(const ConsoleComponent&) = delete;
  ConsoleComponent& operator=(const ConsoleComponent&) = delete;

  void declare(runtime::Parameters& p) override;
  void on_configure(runtime::ComponentContext& ctx) override;
  void on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) override;
  void on_shutdown(runtime::ComponentContext& ctx) override;

 private:
  struct Topics;
  struct Recording;

  // ConsoleBackend (server thread)
  std::optional<HttpReply> get(const std::string& path, const ClientInfo& client) override;
  std::string hello(const ClientInfo& client) override;
  std::string handle(const ClientInfo& client, const ClientCommand& command) override;
  void closed(const ClientInfo& client) override;

  // main thread: DDS in
  void take_world();
  void take_poses();
  void take_others();
  void take_frames();
  void watch_components();
  void take_scene();

  // with mutex_ held
  nlohmann::json full_state() const;
  std::string command(const ClientInfo& client, const ClientCommand& command);
  void send_operator(Person person, const std::string& statement);
  void publish_clock(const std::string& sender);
  void publish_event_locked(const Event& e);
  /// An event in the scene's log (the SST's WorldState, or the plug-in's), sent to the browsers.
  void add_event_locked(std::string kind, std::string text);
  void push_state_locked();
  std::string start_recording(const std::string& who);
  std::string stop_recording(const std::string& who);

  runtime::ComponentContext* ctx_ = nullptr;
  std::unique_ptr<Topics> topics_;
  mutable std::mutex mutex_;
  WorldState world_;
  /// The scene plug-in (`scene` parameter); null: the SST scene (world_ and the SST topics).
  std::unique_ptr<ConsoleScene> scene_;
  Claims claims_;
  ethoarena_sst_ClockControl clock_{};
  std::uint64_t operator_seq_ = 0;
  std::string dog_id_ = "dog";
  std::string owner_id_ = "owner";
  std::string stranger_id_ = "stranger";
  std::string toy_id_ = "toy";
  std::uint64_t pushed_step_ = 0;  ///< the World step of the last state pushed from the poses
  std::filesystem::path recordings_dir_;
  std::filesystem::path profiles_dir_;
  std::unique_ptr<Recording> recording_;
  std::vector<std::filesystem::path> recordings_;  ///< finished ones, downloadable
  std::optional<nlohmann::json> frame_meta_;
  std::vector<double> dds_latency_ms_;  ///< the dog's pose: source time stamp → taken here
  std::map<std::string, bool> alive_;   ///< components by heartbeat
  std::chrono::steady_clock::time_point next_watch_{};
  std::unique_ptr<HttpServer> server_;  ///< last: stopped first
};

}  // namespace ethoarena::console
