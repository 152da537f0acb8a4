// hello-subscriber: prints every Greeting as it arrives (a listener, no polling).
#include <fmt/format.h>

#include <optional>

#include "ethoarena/runtime/component.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "hello_topic.hpp"

using namespace ethoarena::runtime;

class Subscriber final : public Component {
 public:
  void on_configure(ComponentContext& ctx) override {
    reader_.emplace(ctx.participant(), hello::greeting,
                    ReaderListeners{.on_data_available = [this] { print(); }});
  }

 private:
  void print() {
    for (const auto& sample : reader_->take()) {
      if (sample.info().valid_data)
        fmt::print("heard #{} '{}'\n", sample.data().count, sample.data().text);
    }
    std::fflush(stdout);
  }
  std::optional<Reader<hello_Greeting>> reader_;
};

int main(int argc, char** argv) {
  Subscriber subscriber;
  return run_component(subscriber, argc, argv,
                       {.name = "hello_subscriber", .description = "minimal subscriber"});
}
