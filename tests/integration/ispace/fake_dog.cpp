// A stand-in for the dog brain in the Intelligent Space tests: publishes one DogCommand per cycle
// with the velocity and toy action given as parameters, until it is stopped (or killed, which is
// the point).
#include "ethoarena/runtime/component.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace {

using namespace ethoarena;

class FakeDog final : public runtime::Component {
  void declare(runtime::Parameters& p) override {
    p.declare("id", "dog");
    p.declare("vx", 0.0);
    p.declare("vy", 0.0);
    p.declare("gaze", 0.0);
    p.declare("toy", 0, "0 none, 1 pick, 2 drop");
  }
  void on_configure(runtime::ComponentContext& ctx) override {
    topic_.emplace(ctx.participant(), sst_dds::topics::dog_command);
    writer_.emplace(*topic_);
    const auto& p = ctx.params();
    runtime::copy_bounded(command_.id, p.get_string("id"));
    command_.vx = p.get_double("vx");
    command_.vy = p.get_double("vy");
    command_.gaze = p.get_double("gaze");
    command_.tail_rate = 2.0;
    command_.tail_length = 0.8;
    command_.toy = static_cast<std::uint8_t>(p.get_int("toy"));
  }
  void on_execute(runtime::ComponentContext& /*ctx*/, const runtime::Tick& tick) override {
    command_.step = tick.seq;
    writer_->write(command_);
  }
  std::optional<runtime::Topic<sst_dds::DogCommand>> topic_;
  std::optional<runtime::Writer<sst_dds::DogCommand>> writer_;
  sst_dds::DogCommand command_{};
};

}  // namespace

int main(int argc, char** argv) {
  FakeDog dog;
  return runtime::run_component(dog, argc, argv, {.name = "fake_dog", .rate_hz = 20});
}
