#pragma once
/// @file
/// The state trace of an automaton: every state variable after every step (dissertation Fig. 32).

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace ethoarena::automaton {

class Trace {
 public:
  Trace() = default;
  explicit Trace(std::vector<std::string> names) : names_(std::move(names)) {}

  void append(double time, std::span<const double> states) {
    times_.push_back(time);
    values_.insert(values_.end(), states.begin(), states.end());
  }
  void clear() {
    times_.clear();
    values_.clear();
  }
  [[nodiscard]] const std::vector<std::string>& names() const noexcept { return names_; }
  [[nodiscard]] std::size_t size() const noexcept { return times_.size(); }
  [[nodiscard]] double time(std::size_t step) const { return times_.at(step); }
  /// All states at one step, in `names()` order.
  [[nodiscard]] std::span<const double> at(std::size_t step) const {
    return std::span<const double>(values_).subspan(step * names_.size(), names_.size());
  }
  /// One state over all steps.
  [[nodiscard]] std::vector<double> series(std::size_t state) const {
    std::vector<double> out;
    out.reserve(times_.size());
    for (std::size_t i = 0; i < times_.size(); ++i)
      out.push_back(values_[i * names_.size() + state]);
    return out;
  }
  [[nodiscard]] const std::vector<double>& times() const noexcept { return times_; }

 private:
  std::vector<std::string> names_;
  std::vector<double> times_;
  std::vector<double> values_;
};

}  // namespace ethoarena::automaton
