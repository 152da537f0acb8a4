// JSON <-> sample for every registered type (interfaces::known_types(), the table `topic echo`
// prints with and `topic pub` reads with): the round trip json -> sample -> json gives the input
// back for every type, the keys land in the C fields the IDL names, and bad input is refused with
// the field named.
#include <gtest/gtest.h>

#include <cctype>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare_dds/topics.hpp"
#include "ethoarena/interfaces/known_types.hpp"
#include "ethoarena/runtime/json_fields.hpp"
#include "ethoarena/runtime/type_registry.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::runtime {
namespace {

using nlohmann::json;

const TypeRegistry& Registry() {
  static const TypeRegistry r = interfaces::known_types();
  return r;
}

const RegisteredType& Type(const std::string& name) {
  const RegisteredType* t = Registry().find(name);
  if (t == nullptr) throw std::runtime_error("not registered: " + name);
  return *t;
}

// Gives every number and boolean and every empty string of `j` its own value (names of enums,
// non-empty in a zeroed sample, stay), so a key read into another key's member shows.
void Distinct(json& j, int& next) {
  if (j.is_object() || j.is_array()) {
    for (auto& v : j)
      Distinct(v, next);
  } else if (j.is_number_float()) {
    j = ++next + 0.25;
  } else if (j.is_number()) {
    j = ++next % 120 + 1;  // fits every integer type (uint8 too)
  } else if (j.is_boolean()) {
    j = (++next % 2) == 0;
  } else if (j.is_string() && j.get_ref<const std::string&>().empty()) {
    j = "s" + std::to_string(++next);
  }
}

json RoundTrip(const std::string& type, const json& in) {
  const RegisteredType& t = Type(type);
  const DynamicSample sample = sample_from_json(t, in);
  return t.to_json(sample.get());
}

class EveryRegisteredType : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryRegisteredType, JsonToSampleToJsonGivesTheInputBack) {
  const RegisteredType& t = Type(GetParam());
  ASSERT_TRUE(t.from_json) << GetParam() << " has no JSON reader";
  const DynamicSample zero(*t.descriptor);
  json in = t.to_json(zero.get());
  int next = 0;
  Distinct(in, next);
  EXPECT_GT(next, 0) << in.dump();
  EXPECT_EQ(RoundTrip(GetParam(), in), in) << in.dump();
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryRegisteredType, ::testing::ValuesIn(Registry().names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name;
                           for (const char c : info.param)
                             name += std::isalnum(static_cast<unsigned char>(c)) != 0 ? c : '_';
                           return name;
                         });

TEST(JsonSample, EveryToolTypeIsRegistered) {
  // The SST's 13 topic types and DevicePose v2, the Intelligent Space's 3, the runtime's 3, the
  // demo's 2 and home care's 6 public ones.
  EXPECT_EQ(Registry().names().size(), 28U);
}

TEST(JsonSample, HomecareIncidentCommandTakesTheScriptsKindNames) {
  const DynamicSample s = sample_from_json(
      Type("ethoarena::homecare::IncidentCommand"),
      json::parse(R"({"seq": 3, "kind": "wander", "target": "front_door", "duration": 60,
                      "by": "lab"})"));
  const auto& c = *static_cast<const homecare_dds::IncidentCommand*>(s.get());
  EXPECT_EQ(c.kind, 1U);  // IDL: 0 fall, 1 wander, 2 inactive
  EXPECT_STREQ(c.target, "front_door");
  EXPECT_EQ(c.seq, 3U);
  EXPECT_EQ(c.duration, 60.0);
  EXPECT_THROW((void)sample_from_json(Type("ethoarena::homecare::IncidentCommand"),
                                      json::parse(R"({"seq": 3, "kind": "flood", "target": "",
                                                      "duration": 0, "by": "lab"})")),
               Error);
}

TEST(JsonSample, KeysFillTheFieldsTheIdlNames) {
  const DynamicSample s =
      sample_from_json(Type("ethoarena::sst::OperatorCommand"),
                       json::parse(R"({"id": "owner", "seq": 7, "command": "walk_to 1.5,2"})"));
  const auto& c = *static_cast<const sst_dds::OperatorCommand*>(s.get());
  EXPECT_STREQ(c.id, "owner");
  EXPECT_EQ(c.seq, 7U);
  EXPECT_STREQ(c.command, "walk_to 1.5,2");

  const DynamicSample p = sample_from_json(
      Type("ethoarena::sst::DevicePose"),
      json::parse(R"({"id": "dog", "kind": 0, "x": 1.5, "y": -2, "heading": 0.25, "vx": 3,
                      "vy": 4, "in_room": true, "step": 12, "time": 1.2})"));
  const auto& d = *static_cast<const sst_dds::DevicePose*>(p.get());
  EXPECT_STREQ(d.id, "dog");
  EXPECT_EQ(d.x, 1.5);
  EXPECT_EQ(d.y, -2.0);
  EXPECT_EQ(d.heading, 0.25);
  EXPECT_EQ(d.vx, 3.0);
  EXPECT_EQ(d.vy, 4.0);
  EXPECT_TRUE(d.in_room);
  EXPECT_EQ(d.step, 12U);
  EXPECT_EQ(d.time, 1.2);
}

TEST(JsonSample, EnumsAreReadByNameOrNumberAndPrintedByName) {
  const json in = json::parse(R"({"tick": 3, "phase": "PHASE_DECISION", "episode": 2})");
  const DynamicSample s = sample_from_json(Type("ethoarena::sst::WorldUpdate"), in);
  const auto& w = *static_cast<const sst_dds::WorldUpdate*>(s.get());
  EXPECT_EQ(w.phase, ethoarena_sst_PHASE_DECISION);
  EXPECT_FALSE(w.has_after);
  EXPECT_EQ(RoundTrip("ethoarena::sst::WorldUpdate", in), in);
  json by_number = in;
  by_number["phase"] = 2;
  EXPECT_EQ(RoundTrip("ethoarena::sst::WorldUpdate", by_number)["phase"], "PHASE_FINAL");
}

TEST(JsonSample, OptionalNestedAndSequenceFieldsRoundTrip) {
  const RegisteredType& world = Type("ethoarena::sst::WorldUpdate");
  json full = world.to_json(DynamicSample(*world.descriptor).get());
  // "after" present: has_after set and the view read.
  full["after"] = json::parse(R"({"step": 5, "time": 0.5,
      "dog": {"body": {"x": 1, "y": 2, "vx": 0, "vy": 0, "heading": 0.5}, "gaze": 0.1,
              "tail_rate": 2, "tail_length": 0.7},
      "owner": {"body": {"x": 3, "y": 1, "vx": 0, "vy": 0, "heading": 0}, "role": 0,
                "in_room": true, "sitting": true, "activity": 1},
      "stranger": {"body": {"x": 0, "y": 0, "vx": 0, "vy": 0, "heading": 0}, "role": 1,
                   "in_room": false, "sitting": false, "activity": 0},
      "toy": {"x": 2, "y": 2, "vx": 0, "vy": 0, "holder": 1, "last_thrower": 2}})");
  const DynamicSample s = sample_from_json(world, full);
  const auto& w = *static_cast<const sst_dds::WorldUpdate*>(s.get());
  EXPECT_TRUE(w.has_after);
  EXPECT_FALSE(w.has_decision);
  EXPECT_EQ(w.after.dog.body.y, 2.0);
  EXPECT_EQ(w.after.owner.activity, 1);
  EXPECT_EQ(w.after.toy.last_thrower, 2);
  EXPECT_EQ(world.to_json(s.get()), full);

  const json info = json::parse(R"({"id": "dog", "profile": "anxious", "profile_file": "a.yaml",
      "anxiety": 0.8, "acceptance": 0.2, "attachment": 0.6,
      "secondary": {"curiosity": 0.5, "playfulness": 0.25},
      "state_names": ["DogExplore", "DogPlay"]})");
  EXPECT_EQ(RoundTrip("ethoarena::sst::DogInfo", info), info);
  const json state =
      json::parse(R"({"id": "dog", "tick": 4, "step": 8, "time": 0.8, "states": [0.25, 1, 0]})");
  EXPECT_EQ(RoundTrip("ethoarena::sst::DogState", state), state);
  const json intent = json::parse(R"({"id": "owner", "component": "owner_device", "role": 0,
      "tick": 9, "actions": [
        {"index": 0, "time": 1, "who": 0, "kind": 3, "target": null},
        {"index": 1, "time": 2, "who": 1, "kind": 4,
         "target": {"kind": 1, "x": 2.5, "y": 1, "person": 0, "text": "3.0,2.5"}}]})");
  const DynamicSample i = sample_from_json(Type("ethoarena::sst::DeviceIntent"), intent);
  const auto& di = *static_cast<const sst_dds::DeviceIntent*>(i.get());
  ASSERT_EQ(di.actions._length, 2U);
  EXPECT_FALSE(di.actions._buffer[0].has_target);
  EXPECT_TRUE(di.actions._buffer[1].has_target);
  EXPECT_EQ(di.actions._buffer[1].target_x, 2.5);
  EXPECT_STREQ(di.actions._buffer[1].target_text, "3.0,2.5");
  EXPECT_EQ(Type("ethoarena::sst::DeviceIntent").to_json(i.get()), intent);
  const json frame = json::parse(R"({"camera": "top", "seq": 1, "step": 2, "time": 0.2,
      "width": 4, "height": 2, "encoding": "jpeg", "rendered_ns": -5, "bytes": 32})");
  EXPECT_EQ(RoundTrip("ethoarena::sst::Frame", frame), frame);
}

// The error for `text` on `type` names `field` and says `what`.
void ExpectRefused(const std::string& type, const std::string& text, const std::string& needle) {
  try {
    const DynamicSample s = sample_from_json(Type(type), parse_bounded_json(text, "sample"));
    ADD_FAILURE() << "accepted: " << text;
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kParse) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << e.what() << "\n(expected: " << needle << ")";
  }
}

TEST(JsonSample, BadSamplesAreRefusedNamingTheField) {
  const std::string op = "ethoarena::sst::OperatorCommand";
  ExpectRefused(op, R"({"id": "owner", "seq": 1})", "field 'command': missing");
  ExpectRefused(op, R"({"id": "owner", "seq": 1, "command": "x", "extra": 2})",
                "field 'extra': unknown field (known: id, seq, command)");
  ExpectRefused(op, R"({"id": "owner", "seq": "1", "command": "x"})",
                "field 'seq': expected an integer");
  ExpectRefused(op, R"({"id": "owner", "seq": -1, "command": "x"})",
                "field 'seq': expected an integer in [0, 18446744073709551615]");
  ExpectRefused(op, R"({"id": "owner", "seq": 1.5, "command": "x"})", "field 'seq'");
  ExpectRefused(op, R"({"id": ")" + std::string(33, 'a') + R"(", "seq": 1, "command": "x"})",
                "field 'id': expected a string of at most 32 bytes, got 33");
  ExpectRefused(op, R"({"id": "a\u0000b", "seq": 1, "command": "x"})", "field 'id': a string");
  ExpectRefused(op, R"(["id"])", "sample: expected an object, got an array");
  ExpectRefused("ethoarena::sst::DevicePose",
                R"({"id": "dog", "kind": 256, "x": 0, "y": 0, "heading": 0, "vx": 0, "vy": 0,
                    "in_room": true, "step": 0, "time": 0})",
                "field 'kind': expected an integer in [0, 255], got a number (256)");
  ExpectRefused("ethoarena::sst::DevicePose",
                R"({"id": "dog", "kind": 0, "x": "1", "y": 0, "heading": 0, "vx": 0, "vy": 0,
                    "in_room": 1, "step": 0, "time": 0})",
                "field 'x': expected a number, got a string (\"1\")");
  ExpectRefused("ethoarena::sst::WorldUpdate", R"({"tick": 1, "phase": "LATE", "episode": 1})",
                "field 'phase': expected one of PHASE_INITIAL, PHASE_DECISION, PHASE_FINAL");
  ExpectRefused("ethoarena::sst::WorldUpdate",
                R"({"tick": 1, "phase": 0, "episode": 1, "after": {"dog": {"body": {}}}})",
                "field 'after.step': missing");
  ExpectRefused("ethoarena::sst::DogState",
                R"({"id": "d", "tick": 0, "step": 0, "time": 0, "states": [1, "x"]})",
                "field 'states[1]': expected a number");
  json too_many = json::parse(R"({"id": "d", "tick": 0, "step": 0, "time": 0})");
  too_many["states"] = json(std::vector<double>(65, 0.5));
  ExpectRefused("ethoarena::sst::DogState", too_many.dump(),
                "field 'states': expected at most 64 elements, got 65");
  ExpectRefused("ethoarena::sst::Frame",
                R"({"camera": "c", "seq": 1, "step": 2, "time": 0, "width": 1, "height": 1,
                    "encoding": "jpeg", "rendered_ns": 0, "bytes": 4000000000})",
                "field 'bytes': expected at most 16777216 bytes");
}

TEST(JsonSample, JsonTextIsBoundedInSizeAndDepth) {
  ExpectRefused("ethoarena::sst::OperatorCommand", std::string(200, '[') + std::string(200, ']'),
                "sample: JSON nested deeper than 32 levels");
  ExpectRefused("ethoarena::sst::OperatorCommand", R"({"id": "owner",)",
                "sample: parse error at line 1, column 16");
  try {
    (void)parse_bounded_json(std::string((1U << 20) + 1, ' '), "arg");
    ADD_FAILURE() << "an oversized text was parsed";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("arg: 1048577 bytes of JSON, at most 1048576"),
              std::string::npos)
        << e.what();
  }
}

// Every leaf of `j` (objects and arrays are walked), for structured mutations.
void Leaves(json& j, std::vector<json*>& out) {
  if (j.is_object() || j.is_array()) {
    for (auto& v : j)
      Leaves(v, out);
  } else {
    out.push_back(&j);
  }
}

// A fuzzer's worth of hostile input in milliseconds (the sanitizer build has no DDS types): samples
// of every type with a leaf replaced by a value of another kind or range, or their text with bytes
// flipped, dropped or inserted. Each is accepted or refused with Error (parse); nothing else
// escapes (no JSON library exception, no crash).
TEST(JsonSample, RandomlyMutatedSamplesAreAcceptedOrRefusedCleanly) {
  std::mt19937 rng(20261218);
  const std::vector<json> values{nullptr,
                                 true,
                                 -1,
                                 1.5,
                                 std::uint64_t{1} << 63,
                                 -1e300,
                                 "",
                                 "x",
                                 json::array(),
                                 json::object(),
                                 json::array({1, "a"}),
                                 std::string(300, 'a'),
                                 255,
                                 256,
                                 65536};
  const std::string alphabet = "{}[]\",:0123456789.-eEtrufalsn \\u";
  int refused = 0;
  int accepted = 0;
  for (const std::string& name : Registry().names()) {
    const RegisteredType& t = Type(name);
    json base = t.to_json(DynamicSample(*t.descriptor).get());
    int next = 0;
    Distinct(base, next);
    for (int round = 0; round < 150; ++round) {
      std::string text;
      if (round % 2 == 0) {
        json m = base;
        std::vector<json*> leaves;
        Leaves(m, leaves);
        if (leaves.empty()) continue;
        *leaves[rng() % leaves.size()] = values[rng() % values.size()];
        if (rng() % 4 == 0 && m.is_object() && !m.empty()) m.erase(m.begin());
        text = m.dump();
      } else {
        text = base.dump();
        for (int k = 0; k < 3; ++k) {
          const std::size_t at = rng() % text.size();
          switch (rng() % 3) {
            case 0:
              text[at] = alphabet[rng() % alphabet.size()];
              break;
            case 1:
              text.erase(at, 1);
              break;
            default:
              text.insert(at, 1, alphabet[rng() % alphabet.size()]);
              break;
          }
          if (text.empty()) text = "{";
        }
      }
      try {
        const DynamicSample s = sample_from_json(t, parse_bounded_json(text, "fuzz"));
        ++accepted;
      } catch (const Error& e) {
        EXPECT_EQ(e.category(), ErrorCategory::kParse) << e.what();
        ++refused;
      } catch (const std::exception& e) {
        ADD_FAILURE() << name << ": " << text << ": " << e.what();
      }
    }
  }
  EXPECT_GT(refused, 1000);
  EXPECT_GT(accepted, 10);
}

}  // namespace
}  // namespace ethoarena::runtime
