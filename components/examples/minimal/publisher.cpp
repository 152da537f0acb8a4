// hello-publisher: publishes a Greeting every execute step (--rate, default 2 Hz).
#include <fmt/format.h>

#include <optional>

#include "ethoarena/runtime/component.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "hello_topic.hpp"

using namespace ethoarena::runtime;

class Publisher final : public Component {
 public:
  void declare(Parameters& p) override { p.declare("text", "hello, arena", "what to say"); }
  void on_configure(ComponentContext& ctx) override {
    text_ = ctx.params().get_string("text");
    writer_.emplace(ctx.participant(), hello::greeting);
  }
  void on_execute(ComponentContext& /*ctx*/, const Tick& /*tick*/) override {
    hello_Greeting g{};
    g.count = ++count_;
    copy_bounded(g.text, text_);
    writer_->write(g);
    fmt::print("sent #{} '{}'\n", g.count, text_);
  }

 private:
  std::string text_;
  std::uint64_t count_ = 0;
  std::optional<Writer<hello_Greeting>> writer_;
};

int main(int argc, char** argv) {
  Publisher publisher;
  return run_component(publisher, argc, argv,
                       {.name = "hello_publisher", .description = "minimal publisher", .rate_hz = 2});
}
