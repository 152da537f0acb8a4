#include "ethoarena/sst/scenario.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <sstream>

#include "ethoarena/common/parse_number.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/common/text_lines.hpp"

namespace ethoarena::sst {
namespace {

std::optional<double> parse_number(std::string_view s) {
  return parse_finite(s);
}

std::optional<double> parse_time(std::string_view s) {
  if (const auto colon = s.find(':'); colon != std::string_view::npos) {
    const auto m = parse_number(s.substr(0, colon));
    const auto sec = parse_number(s.substr(colon + 1));
    if (!m || !sec || *m < 0 || *sec < 0 || *sec >= 60) return std::nullopt;
    return *m * 60 + *sec;
  }
  const auto v = parse_number(s);
  if (!v || *v < 0) return std::nullopt;
  return v;
}

std::optional<Role> parse_role(std::string_view s) {
  if (s == "owner") return Role::kOwner;
  if (s == "stranger") return Role::kStranger;
  return std::nullopt;
}

}  // namespace

const char* to_string(ActionKind k) noexcept {
  switch (k) {
    case ActionKind::kEnter:
      return "enter";
    case ActionKind::kLeave:
      return "leave";
    case ActionKind::kAppear:
      return "appear";
    case ActionKind::kWalkTo:
      return "walk_to";
    case ActionKind::kSit:
      return "sit";
    case ActionKind::kInvitePlay:
      return "invite_play";
    case ActionKind::kThrowToy:
      return "throw_toy";
    case ActionKind::kPet:
      return "pet";
    case ActionKind::kPassive:
      return "passive";
  }
  return "?";
}

Scenario Scenario::parse(std::string_view text, const std::string& file, const Room& room,
                         const ScenarioOptions& options) {
  if (!(options.max_duration > 0) || !std::isfinite(options.max_duration)) {
    throw Error(ErrorCategory::kUsage,
                fmt::format("the longest scenario duration must be a positive number of seconds, "
                            "not {}",
                            options.max_duration));
  }
  Scenario sc;
  sc.file_ = file;
  double last_time = 0.0;
  int duration_line = 0;
  for (const TextLine& line : text_lines(text, file)) {
    const auto views = split_words(line.text);
    const std::vector<std::string> words(views.begin(), views.end());
    const SourceLocation& where = line.where;
    auto fail = [&](const std::string& msg) { return Error(ErrorCategory::kParse, where, msg); };
    auto need_time = [&](const std::string& w) {
      const auto t = parse_time(w);
      if (!t) throw fail(fmt::format("expected a time (seconds or m:ss), got '{}'", printable(w)));
      return *t;
    };
    if (words[0] == "duration") {
      if (words.size() != 2) throw fail("expected 'duration <time>'");
      if (duration_line > 0) {
        throw fail(fmt::format("second 'duration' line (the first is line {})", duration_line));
      }
      sc.duration_ = need_time(words[1]);
      if (!(sc.duration_ > 0)) throw fail("the duration must be longer than 0 s");
      if (sc.duration_ > options.max_duration) {
        throw Error(ErrorCategory::kValidation, where,
                    fmt::format("duration {} s is longer than the limit of {} s (one simulated "
                                "day unless raised: sst run --max-scenario-duration)",
                                sc.duration_, options.max_duration));
      }
      duration_line = where.line;
      continue;
    }
    if (words[0] == "episode") {
      if (words.size() < 3) throw fail("expected 'episode <number> <start time> [label]'");
      const auto n = parse_number(words[1]);
      // Whole numbers 1..kMaxEpisodeNumber (the fuzzer found 6.7e29, which no int holds).
      if (!n || *n != std::floor(*n) || *n < 1 || *n > kMaxEpisodeNumber) {
        throw fail(fmt::format("bad episode number '{}' (expected a whole number 1..{})",
                               printable(words[1]), kMaxEpisodeNumber));
      }
      EpisodeMark mark{static_cast<int>(*n), need_time(words[2]), {}, where};
      for (std::size_t i = 3; i < words.size(); ++i)
        mark.label += (i > 3 ? " " : "") + words[i];
      if (printable(mark.label, mark.label.size()) != mark.label) {
        throw fail(fmt::format("episode label '{}' holds control characters or invalid UTF-8",
                               printable(mark.label)));
      }
      if (!sc.episodes_.empty()) {
        if (mark.start <= sc.episodes_.back().start) {
          throw fail(fmt::format(
              "episode {} starts at {} s, not after episode {} ({} s): time goes backwards",
              mark.number, mark.start, sc.episodes_.back().number, sc.episodes_.back().start));
        }
        if (mark.number != sc.episodes_.back().number + 1) {
          throw fail(fmt::format("episode {} follows episode {}", mark.number,
                                 sc.episodes_.back().number));
        }
      }
      sc.episodes_.push_back(std::move(mark));
      continue;
    }
    // <time> <who> <action> [target]
    if (words.size() < 3) throw fail("expected '<time> <owner|stranger> <action> [target]'");
    Action a;
    a.where = where;
    a.time = need_time(words[0]);
    if (a.time < last_time) {
      throw fail(
          fmt::format("time {} s goes backwards (previous action at {} s)", a.time, last_time));
    }
    last_time = a.time;
    const auto who = parse_role(words[1]);
    if (!who) {
      throw fail(
          fmt::format("unknown person '{}' (expected owner or stranger)", printable(words[1])));
    }
    a.who = *who;
    static constexpr std::pair<std::string_view, ActionKind> kActions[] = {
        {"enter", ActionKind::kEnter},
        {"leave", ActionKind::kLeave},
        {"appear", ActionKind::kAppear},
        {"walk_to", ActionKind::kWalkTo},
        {"sit", ActionKind::kSit},
        {"invite_play", ActionKind::kInvitePlay},
        {"throw_toy", ActionKind::kThrowToy},
        {"pet", ActionKind::kPet},
        {"passive", ActionKind::kPassive}};
    bool found = false;
    for (const auto& [name, kind] : kActions) {
      if (words[2] == name) {
        a.kind = kind;
        found = true;
      }
    }
    if (!found) {
      throw fail(
          fmt::format("unknown action '{}' (expected enter, leave, appear, walk_to, sit, "
                      "invite_play, throw_toy, pet or passive)",
                      printable(words[2])));
    }
    const bool needs_target = a.kind == ActionKind::kAppear || a.kind == ActionKind::kWalkTo ||
                              a.kind == ActionKind::kSit;
    const bool may_target = needs_target || a.kind == ActionKind::kThrowToy;
    if (words.size() > 4 || (words.size() == 4 && !may_target)) {
      throw fail(fmt::format("too many arguments for '{}'", words[2]));
    }
    if (needs_target && words.size() < 4) throw fail(fmt::format("'{}' needs a target", words[2]));
    const std::string quoted = words.size() == 4 ? printable(words[3]) : std::string();
    if (words.size() == 4) {
      const std::string& t = words[3];
      Target target;
      target.text = t;
      if (t == "door")
        target.place = room.door_inside();
      else if (t == "centre" || t == "center")
        target.place = room.centre();
      else if (t == "owner_chair")
        target.place = room.owner_chair;
      else if (t == "stranger_chair")
        target.place = room.stranger_chair;
      else if (t == "toy")
        target.kind = Target::Kind::kToy;
      else if (t == "dog")
        target.kind = Target::Kind::kDog;
      else if (const auto r = parse_role(t)) {
        if (*r == a.who) throw fail(fmt::format("{} cannot walk to themself", t));
        target.kind = Target::Kind::kPerson;
        target.person = *r;
      } else if (const auto comma = t.find(','); comma != std::string::npos) {
        const auto x = parse_number(std::string_view(t).substr(0, comma));
        const auto y = parse_number(std::string_view(t).substr(comma + 1));
        if (!x || !y)
          throw fail(fmt::format("bad coordinates '{}' (expected x,y in metres)", quoted));
        target.place = {*x, *y};
        if (!room.inside(target.place))
          throw fail(fmt::format("place '{}' is outside the room", quoted));
      } else {
        throw fail(
            fmt::format("unknown target '{}' (expected door, centre, owner_chair, "
                        "stranger_chair, toy, dog, owner, stranger or x,y)",
                        quoted));
      }
      if (a.kind == ActionKind::kSit && t != "owner_chair" && t != "stranger_chair") {
        throw fail(fmt::format("can only sit on owner_chair or stranger_chair, not '{}'", quoted));
      }
      if (a.kind == ActionKind::kAppear && target.kind != Target::Kind::kPlace) {
        throw fail("appear needs a place");
      }
      a.target = std::move(target);
    }
    sc.actions_.push_back(std::move(a));
  }
  const SourceLocation at_end{file, std::max(line_count(text), 1), 0};
  if (duration_line == 0) throw Error(ErrorCategory::kParse, at_end, "missing 'duration <time>'");
  if (options.require_episodes && sc.episodes_.empty()) {
    throw Error(ErrorCategory::kValidation, at_end,
                "no 'episode <number> <start time> [label]' line: a scenario needs at least one "
                "episode");
  }
  if (last_time > sc.duration_) {
    throw Error(
        ErrorCategory::kValidation, at_end,
        fmt::format("actions run until {} s, beyond the duration {} s", last_time, sc.duration_));
  }
  if (!sc.episodes_.empty() && sc.episodes_.back().start >= sc.duration_) {
    throw Error(ErrorCategory::kValidation, sc.episodes_.back().where,
                "episode starts after the end");
  }
  return sc;
}

Scenario Scenario::load(const std::filesystem::path& file, const Room& room,
                        const ScenarioOptions& options) {
  return parse(read_file(file, kMaxScenarioFileBytes), file.string(), room, options);
}

int Scenario::episode_at(double t) const noexcept {
  int e = 0;
  for (const auto& m : episodes_) {
    if (t >= m.start) e = m.number;
  }
  return e;
}

double Scenario::episode_end(std::size_t i) const noexcept {
  return i + 1 < episodes_.size() ? episodes_[i + 1].start : duration_;
}

}  // namespace ethoarena::sst
