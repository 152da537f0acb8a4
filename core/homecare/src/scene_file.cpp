#include "ethoarena/homecare/scene_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <system_error>
#include <vector>

#include "ethoarena/common/parse_number.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/common/text_lines.hpp"

namespace ethoarena::homecare {
namespace {

constexpr double kMaxExtent = 100.0;  ///< the largest plan accepted [m]
constexpr std::size_t kMaxWords = 64;

std::optional<Posture> parse_posture(std::string_view s) {
  if (s == "stand") return Posture::kStand;
  if (s == "sit") return Posture::kSit;
  if (s == "lie") return Posture::kLie;
  if (s == "walk") return Posture::kWalkAround;
  return std::nullopt;
}

bool valid_name(std::string_view s) {
  if (s.empty() || s.size() > 40) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

struct LineParser {
  const std::vector<std::string_view>& w;
  SourceLocation where;

  [[nodiscard]] Error fail(const std::string& msg) const {
    return Error(ErrorCategory::kParse, where, msg);
  }
  void count(std::size_t lo, std::size_t hi, std::string_view usage) const {
    if (w.size() < lo || w.size() > hi) throw fail(fmt::format("expected '{}'", usage));
  }
  [[nodiscard]] double number(std::size_t i, double lo, double hi, std::string_view what) const {
    const auto v = parse_finite(w.at(i));
    if (!v) throw fail(fmt::format("expected a number for {}, got '{}'", what, printable(w[i])));
    if (*v < lo || *v > hi) {
      throw Error(ErrorCategory::kValidation, where,
                  fmt::format("{} {} is outside [{}, {}]", what, *v, lo, hi));
    }
    return *v;
  }
  [[nodiscard]] double clock(std::size_t i, std::string_view what) const {
    const auto v = parse_clock(w.at(i));
    if (!v)
      throw fail(
          fmt::format("expected a clock time hh:mm for {}, got '{}'", what, printable(w[i])));
    return *v;
  }
  [[nodiscard]] std::string name(std::size_t i, std::string_view what) const {
    if (!valid_name(w.at(i))) {
      throw fail(fmt::format("expected a {} name (letters, digits, _ or -, at most 40), got '{}'",
                             what, printable(w[i])));
    }
    return std::string(w[i]);
  }
  [[nodiscard]] Posture posture(std::size_t i) const {
    const auto p = parse_posture(w.at(i));
    if (!p) {
      throw fail(
          fmt::format("expected a posture stand, sit, lie or walk, got '{}'", printable(w[i])));
    }
    return *p;
  }
  [[nodiscard]] Rect rect(std::size_t i, double width, double depth) const {
    Rect r{number(i, 0, width, "x0"), number(i + 1, 0, depth, "y0"), number(i + 2, 0, width, "x1"),
           number(i + 3, 0, depth, "y1")};
    if (!(r.x0 <= r.x1 && r.y0 <= r.y1)) {
      throw Error(ErrorCategory::kValidation, where,
                  "expected x0 <= x1 and y0 <= y1 (lower-left corner first)");
    }
    return r;
  }
};

}  // namespace

std::optional<double> parse_clock(std::string_view s) {
  const auto colon = s.find(':');
  if (colon == std::string_view::npos || colon == 0 || colon > 2 || s.size() - colon != 3)
    return std::nullopt;
  int h = 0, m = 0;
  const auto hs = s.substr(0, colon), ms = s.substr(colon + 1);
  if (std::from_chars(hs.data(), hs.data() + hs.size(), h).ptr != hs.data() + hs.size())
    return std::nullopt;
  if (std::from_chars(ms.data(), ms.data() + ms.size(), m).ptr != ms.data() + ms.size())
    return std::nullopt;
  if (h < 0 || h > 24 || m < 0 || m > 59 || (h == 24 && m != 0)) return std::nullopt;
  return h * 3600.0 + m * 60.0;
}

const char* to_string(Posture p) noexcept {
  switch (p) {
    case Posture::kStand:
      return "stand";
    case Posture::kSit:
      return "sit";
    case Posture::kLie:
      return "lie";
    case Posture::kWalkAround:
      return "walk";
  }
  return "?";
}

Scene parse_scene(std::string_view text, const std::string& file) {
  if (text.size() > kMaxSceneBytes) {
    throw Error(ErrorCategory::kValidation, SourceLocation{file, 1, 0},
                fmt::format("scene text is longer than {} bytes", kMaxSceneBytes));
  }
  Scene scene;
  scene.file = file;
  Apartment& a = scene.apartment;
  bool have_size = false;
  int statements = 0;
  std::vector<SourceLocation> place_refs_where;
  std::vector<SourceLocation> place_where;  // per Apartment::places
  std::vector<std::string> place_refs;
  auto refer = [&](const std::string& n, const SourceLocation& w) {
    place_refs.push_back(n);
    place_refs_where.push_back(w);
  };
  for (const TextLine& line : text_lines(text, file)) {
    const SourceLocation& where = line.where;
    const std::vector<std::string_view> w = split_words(line.text);
    if (w.size() > kMaxWords)
      throw Error(ErrorCategory::kParse, where, "too many words on one line");
    if (++statements > kMaxStatements) {
      throw Error(ErrorCategory::kValidation, where,
                  fmt::format("more than {} statements", kMaxStatements));
    }
    const LineParser p{w, where};
    const std::string_view k = w[0];
    if (k != "size" && !have_size)
      throw p.fail("expected 'size <width> <depth>' before anything else");
    if (k == "size") {
      p.count(3, 3, "size <width> <depth>");
      if (have_size) throw p.fail("second 'size' line");
      a.width = p.number(1, 1, kMaxExtent, "width");
      a.depth = p.number(2, 1, kMaxExtent, "depth");
      have_size = true;
    } else if (k == "ceiling") {
      p.count(2, 2, "ceiling <height>");
      a.ceiling = p.number(1, 1.8, 10, "ceiling height");
    } else if (k == "night") {
      p.count(3, 3, "night <from hh:mm> <to hh:mm>");
      a.night = {p.clock(1, "from"), p.clock(2, "to")};
    } else if (k == "room") {
      p.count(6, 6, "room <name> <x0> <y0> <x1> <y1>");
      const std::string n = p.name(1, "room");
      const Rect r = p.rect(2, a.width, a.depth);
      auto it =
          std::find_if(a.rooms.begin(), a.rooms.end(), [&](const Room& x) { return x.name == n; });
      if (it == a.rooms.end()) {
        a.rooms.push_back({n, {r}});
      } else {
        it->parts.push_back(r);
      }
    } else if (k == "doorway" || k == "front_door") {
      p.count(5, 5, fmt::format("{} <x0> <y0> <x1> <y1>", k));
      a.doorways.push_back({p.rect(1, a.width, a.depth), k == "front_door"});
    } else if (k == "furniture") {
      p.count(6, 9, "furniture <name> <x0> <y0> <x1> <y1> [height <h>] [rest]");
      Furniture f{p.name(1, "furniture"), p.rect(2, a.width, a.depth), 0.5, false};
      for (std::size_t i = 6; i < w.size(); ++i) {
        if (w[i] == "height" && i + 1 < w.size()) {
          f.height = p.number(++i, 0, 3, "height");
        } else if (w[i] == "rest") {
          f.rest = true;
        } else {
          throw p.fail(fmt::format("expected 'height <h>' or 'rest', got '{}'", printable(w[i])));
        }
      }
      a.furniture.push_back(std::move(f));
    } else if (k == "place") {
      p.count(4, 5, "place <name> <x> <y> [robot]");
      const std::string n = p.name(1, "place");
      if (a.find_place(n)) throw p.fail(fmt::format("place '{}' is defined twice", n));
      if (w.size() == 5 && w[4] != "robot")
        throw p.fail(
            fmt::format("expected 'robot' or nothing after the place, got '{}'", printable(w[4])));
      a.places.push_back(
          {n, {p.number(2, 0, a.width, "x"), p.number(3, 0, a.depth, "y")}, w.size() == 5});
      place_where.push_back(where);
    } else if (k == "beacon") {
      p.count(4, 5, "beacon <id> <x> <y> [z]");
      const std::string id = p.name(1, "beacon");
      for (const auto& b : a.beacons)
        if (b.id == id) throw p.fail(fmt::format("beacon '{}' is defined twice", id));
      const double z = w.size() == 5 ? p.number(4, 0.5, a.ceiling, "z") : a.ceiling;
      a.beacons.push_back({id, {p.number(2, 0, a.width, "x"), p.number(3, 0, a.depth, "y"), z}});
    } else if (k == "forbidden") {
      p.count(8, 8, "forbidden <name> <x0> <y0> <x1> <y1> <from hh:mm> <to hh:mm>");
      a.zones.push_back(
          {p.name(1, "zone"), p.rect(2, a.width, a.depth), {p.clock(6, "from"), p.clock(7, "to")}});
    } else if (k == "caregiver" || k == "dock") {
      p.count(2, 2, fmt::format("{} <place>", k));
      (k == "caregiver" ? a.caregiver_place : a.dock_place) = p.name(1, "place");
      refer(std::string(w[1]), where);
    } else if (k == "patrol") {
      p.count(2, 32, "patrol <place> [<place> …]");
      a.patrol.clear();
      for (std::size_t i = 1; i < w.size(); ++i) {
        a.patrol.push_back(p.name(i, "place"));
        refer(a.patrol.back(), where);
      }
    } else if (k == "routine") {
      p.count(4, 5,
              "routine <hh:mm> <jitter minutes> <place> <stand|sit|lie> | routine <hh:mm> <jitter "
              "minutes> walk");
      Activity act;
      act.start = p.clock(1, "start");
      act.jitter = p.number(2, 0, 120, "jitter (minutes)") * 60;
      act.where = where;
      if (w.size() == 4) {
        if (w[3] != "walk") throw p.fail("expected 'walk' or '<place> <posture>' after the jitter");
        act.posture = Posture::kWalkAround;
      } else {
        act.place = p.name(3, "place");
        act.posture = p.posture(4);
        if (act.posture == Posture::kWalkAround) throw p.fail("'walk' takes no place");
        refer(act.place, where);
      }
      if (!scene.routine.activities.empty() && act.start <= scene.routine.activities.back().start) {
        throw p.fail("routine times must increase (each activity lasts until the next)");
      }
      scene.routine.activities.push_back(std::move(act));
    } else if (k == "event") {
      p.count(7, 7,
              "event <probability> <from hh:mm> <to hh:mm> <place> <stand|sit|lie> <minutes>");
      OccasionalEvent e;
      e.probability = p.number(1, 0, 1, "probability");
      e.from = p.clock(2, "from");
      e.to = p.clock(3, "to");
      e.place = p.name(4, "place");
      e.posture = p.posture(5);
      if (e.posture == Posture::kWalkAround) throw p.fail("an event needs stand, sit or lie");
      e.duration = p.number(6, 0.1, 240, "duration (minutes)") * 60;
      e.where = where;
      refer(e.place, where);
      scene.routine.events.push_back(std::move(e));
    } else {
      throw p.fail(fmt::format(
          "unknown statement '{}' (expected size, ceiling, night, room, doorway, front_door, "
          "furniture, place, beacon, forbidden, caregiver, dock, patrol, routine or event)",
          printable(k)));
    }
  }
  const SourceLocation end{file, std::max(line_count(text), 1), 0};
  if (!have_size) throw Error(ErrorCategory::kParse, end, "expected 'size <width> <depth>'");
  if (a.rooms.empty()) throw Error(ErrorCategory::kValidation, end, "the apartment has no room");
  if (a.beacons.size() < 3)
    throw Error(ErrorCategory::kValidation, end, "at least 3 beacons are needed for positioning");
  if (scene.routine.activities.empty())
    throw Error(ErrorCategory::kValidation, end, "the routine has no activity");
  if (a.patrol.empty()) throw Error(ErrorCategory::kValidation, end, "expected a 'patrol' line");
  for (std::size_t i = 0; i < place_refs.size(); ++i) {
    if (!a.find_place(place_refs[i])) {
      throw Error(ErrorCategory::kValidation, place_refs_where[i],
                  fmt::format("unknown place '{}' (define it with 'place')", place_refs[i]));
    }
  }
  if (!a.find_place(a.caregiver_place) || !a.find_place(a.dock_place)) {
    throw Error(ErrorCategory::kValidation, end,
                fmt::format("the places '{}' (caregiver) and '{}' (dock) must exist",
                            a.caregiver_place, a.dock_place));
  }
  for (std::size_t i = 0; i < a.places.size(); ++i) {
    if (a.room_at(a.places[i].at) < 0) {
      throw Error(ErrorCategory::kValidation, place_where[i],
                  fmt::format("place '{}' is in no room", a.places[i].name));
    }
  }
  if (a.resident_places().empty())
    throw Error(ErrorCategory::kValidation, end, "the resident has no place (all are 'robot')");
  for (const auto& act : scene.routine.activities) {
    if (!act.place.empty() && a.find_place(act.place)->robot_only)
      throw Error(ErrorCategory::kValidation, act.where,
                  fmt::format("place '{}' is a robot's place", act.place));
  }
  return scene;
}

Scene load_scene(const std::filesystem::path& file) {
  const std::string text = read_file(file, kMaxSceneBytes);
  return parse_scene(text, file.string());
}

}  // namespace ethoarena::homecare
