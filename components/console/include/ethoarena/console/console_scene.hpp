#pragma once
/// @file
/// A scene plug-in of the operator console (docs/console.md, "Scenes"): what the console shows of
/// one kind of run and which of the client's commands it turns into DDS samples. The console
/// itself — the HTTP/WebSocket server, tokens and roles, flood limits, claims, the protocol's
/// checks, the heartbeat watch — is the same for every scene; the `scene` parameter picks the
/// plug-in (`sst`, the Strange Situation Test, the console's first scene and its default, is still
/// built into ConsoleComponent; `homecare`: HomecareScene). The console calls every method with
/// its lock held, on its main thread (take) or on the server's thread (the others).

#include <deque>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/console/protocol.hpp"
#include "ethoarena/console/world_state.hpp"
#include "ethoarena/runtime/entity.hpp"

namespace ethoarena::console {

class ConsoleScene {
 public:
  virtual ~ConsoleScene() = default;
  /// "homecare": the state's "scene" field, which the page chooses its panels by.
  [[nodiscard]] virtual std::string_view name() const noexcept = 0;
  /// The readers take() takes from (the console calls take() when one of them has data).
  [[nodiscard]] virtual std::vector<dds_entity_t> readers() const = 0;
  /// What arrived: the events it caused (already in events()); `push` is set when a new state
  /// should go to the browsers.
  virtual std::vector<Event> take(bool& push) = 0;
  /// The scene's state (GET /api/state, the "state" message) without the console's sections.
  [[nodiscard]] virtual nlohmann::json state() const = 0;
  /// The event log new clients get.
  [[nodiscard]] virtual const std::deque<Event>& events() const noexcept = 0;
  /// An event from the console (a component lost, a command); appended and returned.
  virtual Event add_event(std::string kind, std::string text) = 0;
  /// A command of this scene from `who`: the acknowledgement's text. nullopt: not a command this
  /// scene knows (the console answers an error).
  virtual std::optional<std::string> command(const std::string& who, const ClientCommand& c) = 0;
};

}  // namespace ethoarena::console
