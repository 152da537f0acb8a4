#include "ethoarena/friq/hyperparameters.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <limits>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"

namespace ethoarena::friq {

namespace {

[[noreturn]] void bad(std::string_view key, std::string_view value, std::string_view expected) {
  throw Error(ErrorCategory::kValidation,
              fmt::format("hyperparameter {}: '{}' is not {}", key, value.substr(0, 64), expected));
}

double number(std::string_view key, std::string_view value) {
  double v = 0;
  const auto* end = value.data() + value.size();
  const auto [ptr, ec] = std::from_chars(value.data(), end, v);
  if (ec != std::errc{} || ptr != end || !std::isfinite(v)) bad(key, value, "a finite number");
  return v;
}

double in_range(std::string_view key, std::string_view value, double lo, double hi) {
  const double v = number(key, value);
  if (v < lo || v > hi) bad(key, value, fmt::format("a number in [{}, {}]", lo, hi));
  return v;
}

std::size_t count(std::string_view key, std::string_view value, std::size_t max) {
  std::size_t v = 0;
  const auto* end = value.data() + value.size();
  const auto [ptr, ec] = std::from_chars(value.data(), end, v);
  if (ec != std::errc{} || ptr != end || v == 0 || v > max)
    bad(key, value, fmt::format("a whole number in [1, {}]", max));
  return v;
}

bool boolean(std::string_view key, std::string_view value) {
  if (value == "true" || value == "1" || value == "yes") return true;
  if (value == "false" || value == "0" || value == "no") return false;
  bad(key, value, "true or false");
}

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

}  // namespace

const std::vector<std::string>& hyperparameter_names() {
  static const std::vector<std::string> names{"alpha",
                                              "gamma",
                                              "epsilon",
                                              "epsilon_decay",
                                              "epsilon_min",
                                              "pos_boundary",
                                              "neg_boundary",
                                              "final_tolerance",
                                              "reward_threshold",
                                              "max_steps",
                                              "max_episodes",
                                              "bootstrap_terminal",
                                              "seed",
                                              "weight_threshold",
                                              "update",
                                              "initial_q"};
  return names;
}

void set_hyperparameter(LearningParameters& p, LearnerOptions& o, std::string_view key,
                        std::string_view value) {
  constexpr double kBig = std::numeric_limits<double>::max();
  if (key == "alpha") {
    p.alpha = in_range(key, value, 0, 1);
  } else if (key == "gamma") {
    p.gamma = in_range(key, value, 0, 1);
  } else if (key == "epsilon") {
    o.epsilon = p.epsilon = in_range(key, value, 0, 1);
  } else if (key == "epsilon_decay") {
    p.epsilon_decay = in_range(key, value, 0, 1);
  } else if (key == "epsilon_min") {
    p.epsilon_min = in_range(key, value, 0, 1);
  } else if (key == "pos_boundary") {
    p.qdiff_pos_boundary = in_range(key, value, 0, kBig);
  } else if (key == "neg_boundary") {
    p.qdiff_neg_boundary = in_range(key, value, -kBig, 0);
  } else if (key == "final_tolerance") {
    p.qdiff_final_tolerance = in_range(key, value, 0, kBig);
  } else if (key == "reward_threshold") {
    p.reward_good_above = number(key, value);
  } else if (key == "max_steps") {
    p.max_steps = count(key, value, 100'000'000);
  } else if (key == "max_episodes") {
    p.max_episodes = count(key, value, 100'000'000);
    o.max_episodes.reset();
  } else if (key == "bootstrap_terminal") {
    p.bootstrap_terminal = boolean(key, value);
  } else if (key == "initial_q") {
    p.initial_q = number(key, value);
  } else if (key == "seed") {
    std::uint64_t v = 0;
    const auto* end = value.data() + value.size();
    const auto [ptr, ec] = std::from_chars(value.data(), end, v);
    if (ec != std::errc{} || ptr != end) bad(key, value, "an unsigned 64-bit integer");
    o.seed = v;
  } else if (key == "weight_threshold") {
    o.weight_threshold = in_range(key, value, 0, 1);
  } else if (key == "update") {
    if (value == "reference") {
      o.update = UpdateForm::kReference;
    } else if (value == "gradient") {
      o.update = UpdateForm::kGradient;
    } else {
      bad(key, value, "reference or gradient");
    }
  } else {
    std::string known;
    for (const auto& n : hyperparameter_names())
      known += (known.empty() ? "" : ", ") + n;
    throw Error(ErrorCategory::kValidation,
                fmt::format("unknown hyperparameter '{}' (known: {})", key.substr(0, 64), known));
  }
}

void parse_hyperparameters(std::string_view text, std::string_view file, LearningParameters& p,
                           LearnerOptions& o) {
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t line_start = pos;
    const auto nl = text.find('\n', pos);
    std::string_view line =
        text.substr(pos, nl == std::string_view::npos ? text.size() - pos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_no;
    const auto hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    const std::string_view body = trim(line);
    if (body.empty()) continue;
    const int col = static_cast<int>(body.data() - (text.data() + line_start)) + 1;
    const SourceLocation where{std::string(file), line_no, col};
    auto split = body.find_first_of(" \t=");
    if (split == std::string_view::npos) {
      throw Error(
          ErrorCategory::kParse, where,
          fmt::format("expected 'key value' or 'key = value', got '{}'", body.substr(0, 64)));
    }
    const std::string_view key = body.substr(0, split);
    std::string_view value = trim(body.substr(split));
    if (!value.empty() && value.front() == '=') value = trim(value.substr(1));
    if (value.empty()) {
      throw Error(ErrorCategory::kParse, where,
                  fmt::format("'{}' has no value", key.substr(0, 64)));
    }
    try {
      set_hyperparameter(p, o, key, value);
    } catch (const Error& e) {
      throw Error(e.category(), where, e.detail());
    }
  }
}

void load_hyperparameters(const std::filesystem::path& file, LearningParameters& p,
                          LearnerOptions& o) {
  const std::string text = read_file(file, 1U << 20);
  parse_hyperparameters(text, file.string(), p, o);
}

}  // namespace ethoarena::friq
