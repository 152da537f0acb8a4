// The console's WebSocket messages: every command a browser may send parses to what it says, and
// everything else — malformed JSON, wrong types, unknown commands, out-of-range values, oversized
// or deeply nested text — is a ProtocolError of the right kind, never an exception or a crash.
#include "ethoarena/console/protocol.hpp"

#include <gtest/gtest.h>

#include <string>

namespace ethoarena::console {
namespace {

ClientCommand ok(const std::string& text) {
  const ParseResult r = parse_client_message(text);
  const auto* c = std::get_if<ClientCommand>(&r);
  EXPECT_NE(c, nullptr) << text << ": " << std::get<ProtocolError>(r).message;
  return c != nullptr ? *c : ClientCommand{Ping{}};
}

ProtocolError fails(const std::string& text) {
  const ParseResult r = parse_client_message(text);
  const auto* e = std::get_if<ProtocolError>(&r);
  EXPECT_NE(e, nullptr) << text << " parsed as a command";
  return e != nullptr ? *e : ProtocolError{};
}

TEST(ConsoleProtocol, ClockCommandsParse) {
  EXPECT_TRUE(std::holds_alternative<Pause>(ok(R"({"cmd":"pause"})")));
  EXPECT_TRUE(std::holds_alternative<Resume>(ok(R"({"cmd":"resume"})")));
  EXPECT_TRUE(std::holds_alternative<Step>(ok(R"({"cmd":"step"})")));
  const auto speed = std::get<Speed>(ok(R"({"cmd":"speed","value":2.5})"));
  EXPECT_DOUBLE_EQ(speed.value, 2.5);
}

TEST(ConsoleProtocol, PersonCommandsParse) {
  EXPECT_EQ(std::get<Take>(ok(R"({"cmd":"take","person":"stranger"})")).person, Person::kStranger);
  EXPECT_EQ(std::get<Release>(ok(R"({"cmd":"release","person":"owner"})")).person, Person::kOwner);
  const auto m = std::get<Move>(ok(R"({"cmd":"move","person":"owner","x":4.25,"y":-0.5})"));
  EXPECT_EQ(m.person, Person::kOwner);
  EXPECT_DOUBLE_EQ(m.x, 4.25);
  EXPECT_DOUBLE_EQ(m.y, -0.5);
  const auto a = std::get<Act>(ok(R"({"cmd":"act","person":"stranger","action":"throw"})"));
  EXPECT_EQ(a.action, PersonAction::kThrow);
  for (const char* action : {"sit", "pet", "play", "throw", "leave", "enter", "passive"}) {
    const auto parsed = std::get<Act>(
        ok(std::string(R"({"cmd":"act","person":"owner","action":")") + action + "\"}"));
    EXPECT_STREQ(to_string(parsed.action), action);
  }
}

TEST(ConsoleProtocol, ActionsBecomeScenarioStatements) {
  EXPECT_EQ(operator_statement(Person::kOwner, PersonAction::kSit), "sit owner_chair");
  EXPECT_EQ(operator_statement(Person::kStranger, PersonAction::kSit), "sit stranger_chair");
  EXPECT_EQ(operator_statement(Person::kOwner, PersonAction::kPlay), "invite_play");
  EXPECT_EQ(operator_statement(Person::kStranger, PersonAction::kThrow), "throw_toy");
  EXPECT_EQ(operator_statement(Person::kOwner, PersonAction::kLeave), "leave");
}

TEST(ConsoleProtocol, ProfileRecordAndPingParse) {
  const auto p =
      std::get<SetProfile>(ok(R"({"cmd":"profile","anxiety":1,"acceptance":0,"attachment":0.25})"));
  EXPECT_DOUBLE_EQ(p.anxiety, 1.0);
  EXPECT_DOUBLE_EQ(p.acceptance, 0.0);
  EXPECT_DOUBLE_EQ(p.attachment, 0.25);
  EXPECT_TRUE(std::get<Record>(ok(R"({"cmd":"record","on":true})")).on);
  EXPECT_FALSE(std::get<Record>(ok(R"({"cmd":"record","on":false})")).on);
  EXPECT_DOUBLE_EQ(std::get<Ping>(ok(R"({"cmd":"ping","t":12.5})")).t, 12.5);
}

TEST(ConsoleProtocol, OnlyPingIsAllowedToViewers) {
  EXPECT_FALSE(needs_operator(ok(R"({"cmd":"ping","t":0})")));
  for (const char* text : {R"({"cmd":"pause"})", R"({"cmd":"take","person":"owner"})",
                           R"({"cmd":"profile","anxiety":0,"acceptance":0,"attachment":0})",
                           R"({"cmd":"record","on":true})"}) {
    EXPECT_TRUE(needs_operator(ok(text))) << text;
  }
  EXPECT_STREQ(command_name(ok(R"({"cmd":"move","person":"owner","x":1,"y":1})")), "move");
}

TEST(ConsoleProtocol, MalformedTextIsMalformed) {
  for (const char* text :
       {"", "{", "not json", "[1,2]", "42", "\"pause\"", "{\"cmd\":7}", "{\"command\":\"pause\"}",
        "{\"cmd\":\"pause\"} trailing", "{\"cmd\":\"pa\xff\xfeuse\"}"}) {
    EXPECT_EQ(fails(text).kind, ProtocolError::Kind::kMalformed) << text;
  }
}

TEST(ConsoleProtocol, UnknownCommandsAreNamedSafely) {
  const auto e = fails(R"({"cmd":"format_disk\u0001"})");
  EXPECT_EQ(e.kind, ProtocolError::Kind::kUnknownCommand);
  EXPECT_NE(e.message.find("format_disk?"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("known: pause"), std::string::npos) << e.message;
}

TEST(ConsoleProtocol, BadArgumentsSayWhatWasExpected) {
  struct Case {
    const char* text;
    const char* expected;
  };
  for (const auto& c : std::vector<Case>{
           {R"({"cmd":"speed"})", "'value' must be a number"},
           {R"({"cmd":"speed","value":0})", "in [0.1, 10]"},
           {R"({"cmd":"speed","value":1e308})", "in [0.1, 10]"},
           {R"({"cmd":"take"})", "'person' must be \"owner\" or \"stranger\""},
           {R"({"cmd":"take","person":"dog"})", "'person' must be"},
           {R"({"cmd":"move","person":"owner","x":"1","y":2})", "'x' must be a number"},
           {R"({"cmd":"move","person":"owner","x":1,"y":1000})", "'y' must be a number in"},
           {R"({"cmd":"act","person":"owner","action":"fly"})", "'action' must be one of"},
           {R"({"cmd":"profile","anxiety":1.5,"acceptance":0,"attachment":0})",
            "'anxiety' must be a number in [0, 1]"},
           {R"({"cmd":"profile","anxiety":0.5})", "'acceptance' must be a number"},
           {R"({"cmd":"record","on":"yes"})", "'on' must be true or false"},
       }) {
    const auto e = fails(c.text);
    EXPECT_EQ(e.kind, ProtocolError::Kind::kBadArgument) << c.text;
    EXPECT_NE(e.message.find(c.expected), std::string::npos) << c.text << " → " << e.message;
  }
}

TEST(ConsoleProtocol, IncidentCommandsParse) {
  const auto fall = std::get<TriggerIncident>(ok(R"({"cmd":"incident","kind":"fall"})"));
  EXPECT_EQ(fall.kind, homecare::IncidentKind::kFall);
  EXPECT_TRUE(fall.zone.empty());
  const auto wander =
      std::get<TriggerIncident>(ok(R"({"cmd":"incident","kind":"wander","zone":"front_door"})"));
  EXPECT_EQ(wander.kind, homecare::IncidentKind::kWander);
  EXPECT_EQ(wander.zone, "front_door");
  EXPECT_EQ(std::get<TriggerIncident>(ok(R"({"cmd":"incident","kind":"inactive"})")).kind,
            homecare::IncidentKind::kInactive);
  const ClientCommand c = TriggerIncident{};
  EXPECT_STREQ(command_name(c), "incident");
  EXPECT_TRUE(needs_operator(c));  // a viewer cannot trigger one
}

TEST(ConsoleProtocol, BadIncidentCommandsAreRejected) {
  for (const char* text :
       {R"({"cmd":"incident"})", R"({"cmd":"incident","kind":"Fall"})",
        R"({"cmd":"incident","kind":2})", R"({"cmd":"incident","kind":"flood"})"}) {
    const ProtocolError e = fails(text);
    EXPECT_EQ(e.kind, ProtocolError::Kind::kBadArgument) << text;
    EXPECT_NE(e.message.find("'kind' must be \"fall\", \"wander\" or \"inactive\""),
              std::string::npos)
        << e.message;
  }
  for (const char* text : {R"({"cmd":"incident","kind":"wander","zone":""})",
                           R"({"cmd":"incident","kind":"wander","zone":"a b"})",
                           R"({"cmd":"incident","kind":"wander","zone":7})",
                           R"({"cmd":"incident","kind":"wander","zone":"x\u0000y"})"}) {
    const ProtocolError e = fails(text);
    EXPECT_EQ(e.kind, ProtocolError::Kind::kBadArgument) << text;
    EXPECT_NE(e.message.find("'zone' must be 1 to 40 characters"), std::string::npos) << e.message;
  }
  EXPECT_EQ(fails(std::string(R"({"cmd":"incident","kind":"wander","zone":")") +
                  std::string(41, 'z') + "\"}")
                .kind,
            ProtocolError::Kind::kBadArgument);
  EXPECT_NE(fails(R"({"cmd":"incident","kind":"fall","zone":"stove"})")
                .message.find("only a wander has a 'zone'"),
            std::string::npos);
}

TEST(ConsoleProtocol, OversizedAndDeepMessagesAreRefusedBeforeParsing) {
  std::string big = R"({"cmd":"ping","t":0,"pad":")" + std::string(kMaxMessageBytes, 'x') + "\"}";
  EXPECT_EQ(fails(big).kind, ProtocolError::Kind::kTooLarge);
  std::string deep(3000, '[');
  EXPECT_EQ(fails(deep).kind, ProtocolError::Kind::kMalformed);
  // Brackets inside strings do not count as nesting.
  EXPECT_TRUE(std::holds_alternative<Ping>(ok(R"({"cmd":"ping","t":1,"note":"[[[[[[[[{{{{"})")));
}

TEST(ConsoleProtocol, ErrorMessagesAreJsonEvenForBadBytes) {
  const std::string m = error_message("malformed", "bad \xff byte");
  EXPECT_EQ(m.rfind(R"({"error":"malformed","message":"bad )", 0), 0u) << m;
  EXPECT_NE(m.find(R"("type":"error")"), std::string::npos) << m;
}

}  // namespace
}  // namespace ethoarena::console
