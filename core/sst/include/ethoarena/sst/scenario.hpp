#pragma once
/// @file
/// A scenario: a readable text script of timed human actions and episode marks (docs/sst.md has the
/// full grammar). One statement per line, `#` starts a comment:
///
///     duration 14:00
///     episode 1 0:00 dog + owner
///     0:00  owner    appear owner_chair
///     0:00  owner    sit owner_chair
///     1:00  owner    invite_play
///     4:00  owner    leave
///     6:00  owner    enter
///     6:05  stranger walk_to 3.0,2.5
///
/// Times are seconds (`75`, `75.5`) or minutes:seconds (`1:15`); they never go backwards.
/// Actions: enter, leave, appear <place>, walk_to <target>, sit <chair>, invite_play,
/// throw_toy [target], pet, passive. Targets: door, centre, owner_chair, stranger_chair, toy, dog,
/// owner, stranger, or `x,y` in metres. Errors name the file and line.
///
/// Limits (docs/safety.md, "Input limits"): a scenario lasts more than 0 s and at most
/// ScenarioOptions::max_duration (one simulated day unless raised), has at least one `episode`
/// line, and its file is at most kMaxScenarioFileBytes. Words of a bad line are quoted escaped
/// (ethoarena/common/printable.hpp).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/sst/room.hpp"

namespace ethoarena::sst {

enum class ActionKind {
  kEnter,
  kLeave,
  kAppear,
  kWalkTo,
  kSit,
  kInvitePlay,
  kThrowToy,
  kPet,
  kPassive
};
[[nodiscard]] const char* to_string(ActionKind k) noexcept;

struct Target {
  enum class Kind { kPlace, kPerson, kDog, kToy };
  Kind kind = Kind::kPlace;
  Vec2 place = Vec2::Zero();   ///< for kPlace
  Role person = Role::kOwner;  ///< for kPerson
  std::string text;            ///< as written
};

struct Action {
  double time = 0.0;
  Role who = Role::kOwner;
  ActionKind kind = ActionKind::kPassive;
  std::optional<Target> target;
  SourceLocation where;
};

struct EpisodeMark {
  int number = 0;
  double start = 0.0;
  std::string label;
  SourceLocation where;
};

/// Largest scenario file Scenario::load reads.
inline constexpr std::uintmax_t kMaxScenarioFileBytes = 8u << 20;
/// Episode numbers are whole numbers 1..kMaxEpisodeNumber (the SST has 7).
inline constexpr int kMaxEpisodeNumber = 10000;

/// What a scenario must keep to.
struct ScenarioOptions {
  static constexpr double kDefaultMaxDuration = 86400.0;  ///< one simulated day [s]
  /// Longest `duration` accepted [s]; the user may raise it (`sst run --max-scenario-duration`).
  double max_duration = kDefaultMaxDuration;
  /// At least one `episode` line (off only for one-statement texts, e.g. an operator command).
  bool require_episodes = true;
};

class Scenario {
 public:
  /// Parses `text`; `file` names it in messages. Throws ethoarena::Error (kParse/kValidation,
  /// with file:line); kUsage if `options.max_duration` is not a positive number.
  [[nodiscard]] static Scenario parse(std::string_view text, const std::string& file,
                                      const Room& room = {}, const ScenarioOptions& options = {});
  /// Reads and parses `file` (kIo if unreadable, kValidation if over kMaxScenarioFileBytes).
  [[nodiscard]] static Scenario load(const std::filesystem::path& file, const Room& room = {},
                                     const ScenarioOptions& options = {});

  [[nodiscard]] const std::vector<Action>& actions() const noexcept { return actions_; }
  [[nodiscard]] const std::vector<EpisodeMark>& episodes() const noexcept { return episodes_; }
  [[nodiscard]] double duration() const noexcept { return duration_; }
  [[nodiscard]] const std::string& file() const noexcept { return file_; }
  /// Episode number (1-based) at time t; 0 before the first mark or when there are none.
  [[nodiscard]] int episode_at(double t) const noexcept;
  /// End time of episode index i (0-based) = next mark or duration.
  [[nodiscard]] double episode_end(std::size_t i) const noexcept;

 private:
  std::string file_;
  std::vector<Action> actions_;
  std::vector<EpisodeMark> episodes_;
  double duration_ = 0.0;
};

}  // namespace ethoarena::sst
