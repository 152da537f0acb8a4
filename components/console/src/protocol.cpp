#include "ethoarena/console/protocol.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>

namespace ethoarena::console {
namespace {

using nlohmann::json;

constexpr int kMaxDepth = 4;

// The one table of person actions: the protocol's name and the scenario statement it stands for
// ("sit" adds the person's chair).
struct ActionEntry {
  PersonAction action;
  const char* name;
  const char* statement;
};
constexpr std::array<ActionEntry, 7> kActions{{{PersonAction::kSit, "sit", "sit"},
                                               {PersonAction::kPet, "pet", "pet"},
                                               {PersonAction::kPlay, "play", "invite_play"},
                                               {PersonAction::kThrow, "throw", "throw_toy"},
                                               {PersonAction::kLeave, "leave", "leave"},
                                               {PersonAction::kEnter, "enter", "enter"},
                                               {PersonAction::kPassive, "passive", "passive"}}};

// Deepest nesting of objects/arrays outside strings (JSON's own grammar; the parser checks the
// rest).
int nesting(std::string_view text) noexcept {
  int depth = 0;
  int deepest = 0;
  bool in_string = false;
  bool escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      deepest = std::max(deepest, ++depth);
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return deepest;
}

const ActionEntry& entry(PersonAction a) noexcept {
  for (const auto& e : kActions) {
    if (e.action == a) return e;
  }
  return kActions.back();
}

ProtocolError bad(std::string message) {
  return {ProtocolError::Kind::kBadArgument, std::move(message)};
}

// Small typed accessors: each returns nullopt (and sets `error`) when the field is missing or of
// the wrong type.
struct Fields {
  const json& j;
  std::string_view cmd;
  std::optional<ProtocolError> error;

  void fail(std::string message) {  // the first problem is the one reported
    if (!error) error = bad(std::move(message));
  }

  std::optional<double> number(const char* key, double lo, double hi) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_number()) {
      fail(fmt::format("{}: '{}' must be a number", cmd, key));
      return std::nullopt;
    }
    const double v = it->get<double>();
    if (!std::isfinite(v) || v < lo || v > hi) {
      fail(fmt::format("{}: '{}' must be a number in [{}, {}]", cmd, key, lo, hi));
      return std::nullopt;
    }
    return v;
  }
  std::optional<Person> person() {
    const auto it = j.find("person");
    if (it != j.end() && it->is_string()) {
      const auto& s = it->get_ref<const std::string&>();
      if (s == "owner") return Person::kOwner;
      if (s == "stranger") return Person::kStranger;
    }
    fail(fmt::format("{}: 'person' must be \"owner\" or \"stranger\"", cmd));
    return std::nullopt;
  }
  std::optional<PersonAction> action() {
    const auto it = j.find("action");
    if (it != j.end() && it->is_string()) {
      const auto& s = it->get_ref<const std::string&>();
      for (const auto& e : kActions) {
        if (s == e.name) return e.action;
      }
    }
    fail(fmt::format("{}: 'action' must be one of sit, pet, play, throw, leave, enter, passive",
                     cmd));
    return std::nullopt;
  }
  std::optional<bool> flag(const char* key) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_boolean()) {
      fail(fmt::format("{}: '{}' must be true or false", cmd, key));
      return std::nullopt;
    }
    return it->get<bool>();
  }
};

ParseResult parse_object(const json& j) {
  const auto cmd_it = j.find("cmd");
  if (cmd_it == j.end() || !cmd_it->is_string()) {
    return ProtocolError{ProtocolError::Kind::kMalformed, "a message needs a string field 'cmd'"};
  }
  const std::string& cmd = cmd_it->get_ref<const std::string&>();
  Fields f{j, cmd, std::nullopt};
  const auto done = [&](auto&& command) -> ParseResult {
    if (f.error) return *f.error;
    return ClientCommand{std::forward<decltype(command)>(command)};
  };
  if (cmd == "pause") return ClientCommand{Pause{}};
  if (cmd == "resume") return ClientCommand{Resume{}};
  if (cmd == "step") return ClientCommand{Step{}};
  if (cmd == "speed") {
    const auto v = f.number("value", kMinSpeed, kMaxSpeed);
    return done(Speed{v.value_or(1.0)});
  }
  if (cmd == "take") {
    const auto p = f.person();
    return done(Take{p.value_or(Person::kOwner)});
  }
  if (cmd == "release") {
    const auto p = f.person();
    return done(Release{p.value_or(Person::kOwner)});
  }
  if (cmd == "move") {
    const auto p = f.person();
    const auto x = f.number("x", -kMaxCoordinate, kMaxCoordinate);
    const auto y = f.number("y", -kMaxCoordinate, kMaxCoordinate);
    return done(Move{p.value_or(Person::kOwner), x.value_or(0), y.value_or(0)});
  }
  if (cmd == "act") {
    const auto p = f.person();
    const auto a = f.action();
    return done(Act{p.value_or(Person::kOwner), a.value_or(PersonAction::kSit)});
  }
  if (cmd == "profile") {
    const auto an = f.number("anxiety", 0, 1);
    const auto ac = f.number("acceptance", 0, 1);
    const auto at = f.number("attachment", 0, 1);
    return done(SetProfile{an.value_or(0), ac.value_or(0), at.value_or(0)});
  }
  if (cmd == "record") {
    const auto on = f.flag("on");
    return done(Record{on.value_or(false)});
  }
  if (cmd == "incident") {
    const auto it = j.find("kind");
    std::optional<homecare::IncidentKind> kind;
    if (it != j.end() && it->is_string())
      kind = homecare::parse_incident_kind(it->get_ref<const std::string&>());
    if (!kind) f.fail("incident: 'kind' must be \"fall\", \"wander\" or \"inactive\"");
    TriggerIncident t{kind.value_or(homecare::IncidentKind::kFall), {}};
    if (const auto z = j.find("zone"); z != j.end()) {
      const std::string* zone = z->is_string() ? &z->get_ref<const std::string&>() : nullptr;
      const bool name_ok =
          zone != nullptr && !zone->empty() && zone->size() <= kMaxZoneName &&
          std::all_of(zone->begin(), zone->end(), [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
          });
      if (!name_ok)
        f.fail(fmt::format("incident: 'zone' must be 1 to {} characters of A-Z a-z 0-9 _ -",
                           kMaxZoneName));
      else if (t.kind != homecare::IncidentKind::kWander)
        f.fail("incident: only a wander has a 'zone'");
      else
        t.zone = *zone;
    }
    return done(std::move(t));
  }
  if (cmd == "ping") {
    const auto t = f.number("t", -1e300, 1e300);
    return done(Ping{t.value_or(0)});
  }
  std::string shown = cmd.substr(0, 32);
  for (char& c : shown) {
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  }
  return ProtocolError{ProtocolError::Kind::kUnknownCommand,
                       fmt::format("unknown command '{}' (known: pause, resume, step, speed, take, "
                                   "release, move, act, profile, record, ping, incident)",
                                   shown)};
}

}  // namespace

const char* to_string(Person p) noexcept {
  return p == Person::kOwner ? "owner" : "stranger";
}

const char* to_string(PersonAction a) noexcept {
  return entry(a).name;
}

std::string operator_statement(Person person, PersonAction action) {
  if (action == PersonAction::kSit)
    return person == Person::kOwner ? "sit owner_chair" : "sit stranger_chair";
  return entry(action).statement;
}

const char* to_string(ProtocolError::Kind k) noexcept {
  switch (k) {
    case ProtocolError::Kind::kTooLarge:
      return "too_large";
    case ProtocolError::Kind::kMalformed:
      return "malformed";
    case ProtocolError::Kind::kUnknownCommand:
      return "unknown_command";
    case ProtocolError::Kind::kBadArgument:
      return "bad_argument";
  }
  return "?";
}

const char* command_name(const ClientCommand& c) noexcept {
  static constexpr const char* kNames[] = {"pause",   "resume",  "step", "speed",
                                           "take",    "release", "move", "act",
                                           "profile", "record",  "ping", "incident"};
  static_assert(std::size(kNames) == std::variant_size_v<ClientCommand>);
  return kNames[c.index()];
}

bool needs_operator(const ClientCommand& c) noexcept {
  return !std::holds_alternative<Ping>(c);
}

ParseResult parse_client_message(std::string_view text) noexcept {
  try {
    if (text.size() > kMaxMessageBytes) {
      return ProtocolError{
          ProtocolError::Kind::kTooLarge,
          fmt::format("message of {} bytes (at most {})", text.size(), kMaxMessageBytes)};
    }
    if (nesting(text) > kMaxDepth) {
      return ProtocolError{ProtocolError::Kind::kMalformed,
                           fmt::format("nested deeper than {} levels", kMaxDepth)};
    }
    const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (j.is_discarded()) {
      return ProtocolError{ProtocolError::Kind::kMalformed, "not a JSON text"};
    }
    if (!j.is_object()) {
      return ProtocolError{ProtocolError::Kind::kMalformed, "a message must be a JSON object"};
    }
    return parse_object(j);
  } catch (const std::exception& e) {  // allocation failure or a library surprise: still no crash
    return ProtocolError{ProtocolError::Kind::kMalformed, e.what()};
  }
}

std::string error_message(std::string_view kind, std::string_view message) {
  return json{{"type", "error"}, {"error", kind}, {"message", message}}.dump(
      -1, ' ', false, json::error_handler_t::replace);
}

}  // namespace ethoarena::console
