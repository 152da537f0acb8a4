// Test fixture (tests/system/faults): a component whose main thread blocks in one long call, as the
// arena does while it waits for a slow peer. `block_s` > 0: the first on_execute blocks that long,
// then the component stops (exit 0). `block_s` = 0: it runs until it is stopped.
#include <chrono>
#include <thread>

#include "ethoarena/runtime/component.hpp"

namespace {
using namespace ethoarena::runtime;

class Blocker final : public Component {
 public:
  void declare(Parameters& p) override {
    p.declare("block_s", 0.0, "seconds the first execution blocks the main thread (0: never)");
  }
  void on_configure(ComponentContext& ctx) override {
    block_s_ = ctx.params().get_double("block_s");
  }
  void on_execute(ComponentContext& ctx, const Tick& /*tick*/) override {
    if (block_s_ <= 0) return;
    ctx.log("blocking the main thread");
    std::this_thread::sleep_for(std::chrono::duration<double>(block_s_));
    ctx.log("unblocked");
    ctx.request_stop(0);
  }

 private:
  double block_s_ = 0;
};
}  // namespace

int main(int argc, char** argv) {
  Blocker blocker;
  return run_component(
      blocker, argc, argv,
      {.name = "blocker", .description = "test fixture: blocks its main thread", .rate_hz = 20.0});
}
