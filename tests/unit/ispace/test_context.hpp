#pragma once
// A ComponentContext for driving a component class in the test's own process: a real DDS
// participant on a private loopback domain, parameters the test sets, and the hooks called by the
// test instead of the runtime's lifecycle.
#include <chrono>
#include <stdexcept>
#include <string>

#include "ethoarena/runtime/component.hpp"

namespace ethoarena::ispace_test {

/// Loopback only, never leaves the machine.
inline std::string loopback_config() {
  return R"(<CycloneDDS><Domain Id="any"><General><Interfaces><NetworkInterface name="lo" multicast="true"/>)"
         R"(</Interfaces></General></Domain></CycloneDDS>)";
}

class TestContext final : public runtime::ComponentContext {
 public:
  TestContext(int domain, std::string name)
      : participant_(runtime::DomainOptions{.domain_id = domain, .config = loopback_config()}),
        name_(std::move(name)) {}

  /// Declares the component's parameters; set them with params().set(...) before configure().
  void declare(runtime::Component& component) { component.declare(params_); }
  [[nodiscard]] runtime::Parameters& mutable_params() { return params_; }

  [[nodiscard]] const runtime::Participant& participant() const override { return participant_; }
  [[nodiscard]] const std::string& name() const override { return name_; }
  [[nodiscard]] const std::string& ns() const override { return ns_; }
  [[nodiscard]] const std::string& qualified_name() const override { return name_; }
  [[nodiscard]] const runtime::Parameters& params() const override { return params_; }
  [[nodiscard]] runtime::ClockMode clock_mode() const override {
    return runtime::ClockMode::kRealtime;
  }
  [[nodiscard]] double rate_hz() const override { return 20.0; }
  [[nodiscard]] std::chrono::nanoseconds now() const override {
    return std::chrono::steady_clock::now() - start_;
  }
  void on_data(dds_entity_t /*reader*/, std::function<void()> /*fn*/) override {
    throw std::logic_error("TestContext: on_data is not supported; call on_execute");
  }
  void request_stop(int exit_code) override { stop_requested_ = exit_code; }
  void set_exit_code(int exit_code) override { stop_requested_ = exit_code; }
  void report_error(const std::string& message) override { throw std::runtime_error(message); }

  /// One realtime tick, numbered from 1.
  runtime::Tick tick() {
    ++seq_;
    return {.seq = seq_, .sim_time = now(), .dt = std::chrono::milliseconds(50)};
  }

  std::optional<int> stop_requested_;

 private:
  runtime::Participant participant_;
  std::string name_;
  std::string ns_;
  runtime::Parameters params_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::uint64_t seq_ = 0;
};

}  // namespace ethoarena::ispace_test
