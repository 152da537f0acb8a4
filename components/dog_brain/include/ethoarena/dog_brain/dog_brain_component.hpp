#pragma once
/// @file
/// ethoarena-dog-brain: core/sst's DogModel as a process. For every decision view the arena
/// publishes it runs one automaton step and answers with a DogCommand (tagged with the tick), the
/// automaton's state vector (DogState) and, on start and on every profile change, DogInfo (profile
/// and the 12 secondary parameters). A DogProfile sample changes the dog type live.

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "ethoarena/runtime/component.hpp"
#include "ethoarena/sst/dog_model.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::dog_brain {

class DogBrainComponent final : public runtime::Component {
 public:
  DogBrainComponent();
  ~DogBrainComponent() override;
  DogBrainComponent(const DogBrainComponent&) = delete;
  DogBrainComponent& operator=(const DogBrainComponent&) = delete;

  void declare(runtime::Parameters& p) override;
  void on_configure(runtime::ComponentContext& ctx) override;
  void on_execute(runtime::ComponentContext& ctx, const runtime::Tick& tick) override;
  /// Real time: logs the view hop's one-way DDS latency (median, p99).
  void on_shutdown(runtime::ComponentContext& ctx) override;

  [[nodiscard]] std::uint64_t decisions() const noexcept { return decisions_; }

 private:
  struct Topics;
  void handle_update(const sst_dds::WorldUpdate& update);
  void take_profile_changes(runtime::ComponentContext& ctx);
  void publish_info();

  std::string id_;
  double dt_ = 0.1;
  std::unique_ptr<Topics> topics_;
  std::unique_ptr<sst::DogModel> model_;
  std::uint64_t decisions_ = 0;
  bool finished_ = false;
  std::vector<double> view_hop_us_;  // real time: each decision view's DDS one-way latency
  /// Held by the real-time callbacks (Cyclone's receive threads): the model is stepped and
  /// given new profiles under it.
  std::mutex model_mutex_;
};

}  // namespace ethoarena::dog_brain
