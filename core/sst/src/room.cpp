#include "ethoarena/sst/room.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/key_value_text.hpp"
#include "ethoarena/common/staged_output.hpp"

namespace ethoarena::sst {
namespace {

constexpr std::array<std::string_view, 13> kKeys{
    "width",       "depth",          "wall",       "door_x",    "door_width",
    "owner_chair", "stranger_chair", "chair_size", "toy_start", "dog_start",
    "dog_radius",  "human_radius",   "toy_radius"};
constexpr std::array<std::string_view, 8> kRequired{"width",      "depth",       "door_x",
                                                    "door_width", "owner_chair", "stranger_chair",
                                                    "toy_start",  "dog_start"};

}  // namespace

Room Room::parse(std::string_view text, const std::string& file) {
  Room r;
  const std::vector<KeyValueEntry> entries = parse_key_values(text, file, kKeys, "room");
  for (const KeyValueEntry& e : entries) {
    const auto vec = [&] {
      const auto [x, y] = e.point(-kMaxSize, kMaxSize);
      return Vec2{x, y};
    };
    if (e.key == "width")
      r.width = e.number(kMinWidth, kMaxSize);
    else if (e.key == "depth")
      r.depth = e.number(kMinDepth, kMaxSize);
    else if (e.key == "wall")
      r.wall = e.number(0.05, 1.0);
    else if (e.key == "door_x")
      r.door_x = e.number(0.0, kMaxSize);
    else if (e.key == "door_width")
      r.door_width = e.number(0.6, kMaxSize);
    else if (e.key == "owner_chair")
      r.owner_chair = vec();
    else if (e.key == "stranger_chair")
      r.stranger_chair = vec();
    else if (e.key == "chair_size")
      r.chair_size = e.number(0.2, 2.0);
    else if (e.key == "toy_start")
      r.toy_start = vec();
    else if (e.key == "dog_start")
      r.dog_start = vec();
    else if (e.key == "dog_radius")
      r.dog_radius = e.number(0.05, 1.0);
    else if (e.key == "human_radius")
      r.human_radius = e.number(0.05, 1.0);
    else if (e.key == "toy_radius")
      r.toy_radius = e.number(0.01, 0.5);
  }
  for (const std::string_view required : kRequired) {
    const bool given = std::any_of(entries.begin(), entries.end(),
                                   [&](const KeyValueEntry& e) { return e.key == required; });
    if (!given) {
      throw Error(ErrorCategory::kParse, SourceLocation{file, 0, 0},
                  fmt::format("room needs '{}' (required: width, depth, door_x, door_width, "
                              "owner_chair, stranger_chair, toy_start, dog_start)",
                              required));
    }
  }
  r.validate(file);
  return r;
}

Room Room::load(const std::filesystem::path& file) {
  return parse(read_file(file, kMaxFileBytes), file.string());
}

void Room::validate(const std::string& file) const {
  const auto fail = [&](const std::string& what) {
    throw Error(ErrorCategory::kValidation, SourceLocation{file, 0, 0}, what);
  };
  if (!(width >= kMinWidth && width <= kMaxSize && depth >= kMinDepth && depth <= kMaxSize)) {
    fail(fmt::format("room {} x {} m: width must lie in [{}, {}] m and depth in [{}, {}] m", width,
                     depth, kMinWidth, kMaxSize, kMinDepth, kMaxSize));
  }
  if (!(door_x - door_width / 2 >= 0.0 && door_x + door_width / 2 <= width)) {
    fail(fmt::format("the door ({} m wide at x = {}) must lie within the top wall (0 to {} m)",
                     door_width, door_x, width));
  }
  const auto inside_by = [&](const Vec2& p, double margin) {
    return p.x() >= margin && p.x() <= width - margin && p.y() >= margin && p.y() <= depth - margin;
  };
  const std::array<std::pair<const char*, std::pair<Vec2, double>>, 4> things{{
      {"owner_chair", {owner_chair, chair_size / 2}},
      {"stranger_chair", {stranger_chair, chair_size / 2}},
      {"toy_start", {toy_start, toy_radius}},
      {"dog_start", {dog_start, dog_radius}},
  }};
  for (const auto& [name, where] : things) {
    if (!inside_by(where.first, where.second)) {
      fail(fmt::format("{} ({}, {}) must lie inside the {} x {} m room, {} m from the walls", name,
                       where.first.x(), where.first.y(), width, depth, where.second));
    }
  }
  if ((owner_chair - stranger_chair).norm() < chair_size) {
    fail("the owner's and the stranger's chairs overlap");
  }
}

}  // namespace ethoarena::sst
