#include "ethoarena/pong/pong_component.hpp"

#include <fstream>
#include <optional>

#include "ethoarena/demo_dds/topics.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/writer.hpp"

namespace ethoarena::pong {
namespace {
using namespace ethoarena::runtime;
using demo_dds::DemoState;
using demo_dds::Ping;

class Pong final : public Component {
 public:
  void declare(Parameters& p) override {
    p.declare("tick_log", "",
              "Append 'seq sim_time_ns' per executed tick to this file (lock-step tests)");
  }
  void on_configure(ComponentContext& ctx) override {
    ping_topic_.emplace(ctx.participant(), ctx.resolve(demo_dds::topics::ping.name), demo_dds::topics::ping.qos);
    pong_topic_.emplace(ctx.participant(), ctx.resolve(demo_dds::topics::pong.name), demo_dds::topics::pong.qos);
    writer_.emplace(*pong_topic_);
    if (const auto& path = ctx.params().get_string("tick_log"); !path.empty())
      tick_log_.emplace(path, std::ios::app);
    reader_.emplace(*ping_topic_, ReaderListeners{.on_data_available = [this, &ctx] {
      try {
        reader_->for_each_loaned([this](const Ping& ping, const dds_sample_info_t& info) {
          if (info.valid_data) writer_->write(ping);
        });
      } catch (const std::exception& e) {
        ctx.report_error(e.what());
      }
    }});
  }
  void on_execute(ComponentContext& /*ctx*/, const Tick& tick) override {
    if (tick_log_) *tick_log_ << tick.seq << ' ' << tick.sim_time.count() << std::endl;
  }

 private:
  std::optional<Topic<Ping>> ping_topic_;
  std::optional<Topic<Ping>> pong_topic_;
  std::optional<Writer<Ping>> writer_;
  std::optional<std::ofstream> tick_log_;
  std::optional<Reader<Ping>> reader_;  // last: its listener uses the writer
};
}  // namespace

std::unique_ptr<runtime::Component> make_pong_component() {
  return std::make_unique<Pong>();
}

runtime::ComponentInfo pong_info() {
  return {.name = "pong", .description = "ethoarena demo: echoes pings (see components/pong)"};
}

}  // namespace ethoarena::pong
