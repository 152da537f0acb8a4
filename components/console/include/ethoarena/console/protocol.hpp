#pragma once
/// @file
/// The console's WebSocket message protocol (docs/console.md, "Protocol"): what a browser may send,
/// parsed and checked before anything acts on it. Pure C++ (no DDS, no sockets), so it is unit
/// tested and fuzzed on its own. A client message is one JSON object of at most kMaxMessageBytes
/// with a "cmd" field; anything else is a ProtocolError, which the server counts, answers with an
/// error message and otherwise drops.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "ethoarena/homecare/incident.hpp"

namespace ethoarena::console {

/// The largest client message the console reads; longer ones are dropped (kTooLarge).
inline constexpr std::size_t kMaxMessageBytes = 4096;

/// The two people an operator can take over.
enum class Person : std::uint8_t { kOwner = 0, kStranger = 1 };
[[nodiscard]] const char* to_string(Person p) noexcept;

/// Actions an operator gives a person (keys in the page); each maps to a scenario statement.
enum class PersonAction : std::uint8_t { kSit, kPet, kPlay, kThrow, kLeave, kEnter, kPassive };
[[nodiscard]] const char* to_string(PersonAction a) noexcept;
/// The scenario statement an action of `person` stands for ("sit owner_chair", "invite_play", …):
/// what the console sends the person's cyberdevice.
[[nodiscard]] std::string operator_statement(Person person, PersonAction action);

struct Pause {};
struct Resume {};
struct Step {};
/// Simulation speed factor of a real-time run, kMinSpeed..kMaxSpeed.
struct Speed {
  double value = 1.0;
};
inline constexpr double kMinSpeed = 0.1;
inline constexpr double kMaxSpeed = 10.0;
struct Take {
  Person person = Person::kOwner;
};
struct Release {
  Person person = Person::kOwner;
};
/// Walk `person` to (x, y) in plan coordinates (metres); finite, within kMaxCoordinate of 0.
struct Move {
  Person person = Person::kOwner;
  double x = 0;
  double y = 0;
};
inline constexpr double kMaxCoordinate = 100.0;
struct Act {
  Person person = Person::kOwner;
  PersonAction action = PersonAction::kSit;
};
/// A live profile change: every factor in [0, 1].
struct SetProfile {
  double anxiety = 0;
  double acceptance = 0;
  double attachment = 0;
};
/// Start (on) or stop (off) the movement recording.
struct Record {
  bool on = false;
};
/// Echoed back as {"type":"pong","t":t} (clients measure round trips with it); any role.
struct Ping {
  double t = 0;
};

/// Home-care scene: an incident of the resident now, as `ethoarena homecare incident KIND` (the
/// console publishes it as the IncidentCommand). "kind" is one of the incident script's kinds
/// (fall, wander, inactive); "zone" (a wander only, optional) names a forbidden zone: 1 to
/// kMaxZoneName characters of [A-Za-z0-9_-] — whether the apartment has it is the resident's check.
struct TriggerIncident {
  homecare::IncidentKind kind = homecare::IncidentKind::kFall;
  std::string zone;
};
inline constexpr std::size_t kMaxZoneName = 40;

using ClientCommand = std::variant<Pause, Resume, Step, Speed, Take, Release, Move, Act, SetProfile,
                                   Record, Ping, TriggerIncident>;

/// The "cmd" name of a command, e.g. "take".
[[nodiscard]] const char* command_name(const ClientCommand& c) noexcept;
/// True for every command that changes the run (all but ping): only operators may send them.
[[nodiscard]] bool needs_operator(const ClientCommand& c) noexcept;

struct ProtocolError {
  enum class Kind : std::uint8_t { kTooLarge, kMalformed, kUnknownCommand, kBadArgument };
  Kind kind = Kind::kMalformed;
  std::string message;  ///< e.g. "take: 'person' must be \"owner\" or \"stranger\""
};
[[nodiscard]] const char* to_string(ProtocolError::Kind k) noexcept;

using ParseResult = std::variant<ClientCommand, ProtocolError>;

/// Parses one client message. Never throws; bounded time and memory (the size is checked first,
/// nesting deeper than a few levels is malformed).
[[nodiscard]] ParseResult parse_client_message(std::string_view text) noexcept;

/// {"type":"error","error":"<kind>","message":"…"} for a client.
[[nodiscard]] std::string error_message(std::string_view kind, std::string_view message);

}  // namespace ethoarena::console
