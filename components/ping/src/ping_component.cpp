#include "ethoarena/ping/ping_component.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <optional>
#include <vector>

#include "ethoarena/demo_dds/topics.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/writer.hpp"

namespace ethoarena::ping {
namespace {
using namespace ethoarena::runtime;
using demo_dds::DemoState;
using demo_dds::Ping;
using SteadyClock = std::chrono::steady_clock;

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(SteadyClock::now().time_since_epoch())
      .count();
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

class PingComponent final : public Component {
 public:
  void declare(Parameters& p) override {
    p.declare("count", 200, "Answers to collect, then exit (0 = run until stopped)");
    p.declare("warmup", 10, "Answers discarded before measuring");
    p.declare("payload", 0, "Extra payload bytes per ping");
    p.declare("back_to_back", false,
              "Send the next ping when the pong arrives (ignores --rate pacing)");
    p.declare("json", false, "Print the result as one JSON line on stdout");
    p.declare("state_keys", 0, "Publish this many keys on ethoarena/demo/state at activation");
    p.declare("state_updates", 1, "Values written per state key (the last one is `state_updates`)");
    p.declare("tick_log", "",
              "Append 'seq sim_time_ns' per executed tick to this file (lock-step tests)");
  }

  void on_configure(ComponentContext& ctx) override {
    const auto& p = ctx.params();
    count_ = p.get_int("count");
    warmup_ = p.get_int("warmup");
    back_to_back_ = p.get_bool("back_to_back");
    json_ = p.get_bool("json");
    payload_.assign(static_cast<std::size_t>(std::max<std::int64_t>(0, p.get_int("payload"))),
                    0x5a);
    if (const auto& path = p.get_string("tick_log"); !path.empty())
      tick_log_.emplace(path, std::ios::app);
    ping_topic_.emplace(ctx.participant(), ctx.resolve(demo_dds::topics::ping.name), demo_dds::topics::ping.qos);
    pong_topic_.emplace(ctx.participant(), ctx.resolve(demo_dds::topics::pong.name), demo_dds::topics::pong.qos);
    state_topic_.emplace(ctx.participant(), ctx.resolve(demo_dds::topics::state.name), demo_dds::topics::state.qos);
    writer_.emplace(*ping_topic_);
    state_writer_.emplace(*state_topic_);
    ctx_ = &ctx;
    reader_.emplace(*pong_topic_, ReaderListeners{.on_data_available = [this] { on_pong(); }});
  }

  void on_activate(ComponentContext& ctx) override {
    const auto keys = ctx.params().get_int("state_keys");
    const auto updates = ctx.params().get_int("state_updates");
    for (std::int64_t k = 0; k < keys; ++k) {
      for (std::int64_t v = 1; v <= updates; ++v) {
        DemoState s{};
        copy_bounded(s.id, fmt::format("key{}", k));
        s.value = static_cast<std::uint64_t>(v);
        copy_bounded(s.source, ctx.qualified_name());
        state_writer_->write(s);
      }
    }
  }

  void on_execute(ComponentContext& /*ctx*/, const Tick& tick) override {
    if (tick_log_) *tick_log_ << tick.seq << ' ' << tick.sim_time.count() << std::endl;
    if (!started_) {
      // Reliable but volatile: pings sent before pong matched are lost, so wait for both
      // directions.
      if (writer_->matched() < 1 || reader_->matched() < 1) return;
      started_ = true;
      last_send_ = SteadyClock::now();
      send();
      return;
    }
    if (!back_to_back_) {
      send();
    } else if (SteadyClock::now() - last_answer() > std::chrono::seconds(1)) {
      send();  // a ping or pong got lost before the match was complete both ways: restart the chain
    }
  }

  void on_shutdown(ComponentContext& ctx) override {
    std::vector<double> us;
    {
      const std::lock_guard lock(mutex_);
      us = latencies_us_;
    }
    const double median = percentile(us, 0.5);
    const double p99 = percentile(us, 0.99);
    const std::string mode = back_to_back_ ? "back-to-back" : fmt::format("{} Hz", ctx.rate_hz());
    if (json_) {
      std::printf(
          "{\"mode\":\"%s\",\"samples\":%zu,\"payload\":%zu,\"median_us\":%.2f,\"p99_us\":%.2f}\n",
          mode.c_str(), us.size(), payload_.size(), median, p99);
    } else {
      std::printf(
          "ping: %zu samples (%s, payload %zu B): one-way latency median %.1f us, p99 %.1f us\n",
          us.size(), mode.c_str(), payload_.size(), median, p99);
    }
    std::fflush(stdout);
    if (count_ > 0 && static_cast<std::int64_t>(us.size()) < count_) ctx.set_exit_code(1);
  }

 private:
  SteadyClock::time_point last_answer() {
    const std::lock_guard lock(mutex_);
    return std::max(last_send_, last_pong_);
  }

  void send() {
    Ping ping{};
    ping.seq = ++sent_;
    ping.payload._buffer = payload_.data();
    ping.payload._length = static_cast<std::uint32_t>(payload_.size());
    ping.payload._maximum = ping.payload._length;
    ping.payload._release = false;
    ping.sent_ns = steady_ns();
    writer_->write(ping);
  }

  // Listener: runs on a Cyclone thread.
  void on_pong() {
    try {
      bool done = false;
      bool again = false;
      reader_->for_each_loaned([&](const Ping& pong, const dds_sample_info_t& info) {
        if (!info.valid_data) return;
        const double one_way_us = static_cast<double>(steady_ns() - pong.sent_ns) / 2e3;
        const std::lock_guard lock(mutex_);
        last_pong_ = SteadyClock::now();
        if (++answers_ > warmup_) latencies_us_.push_back(one_way_us);
        done = count_ > 0 && static_cast<std::int64_t>(latencies_us_.size()) >= count_;
        again = back_to_back_ && !done;
      });
      if (done) {
        ctx_->request_stop(0);
      } else if (again) {
        send();
      }
    } catch (const std::exception& e) {
      ctx_->report_error(e.what());
    }
  }

  std::int64_t count_ = 0;
  std::int64_t warmup_ = 0;
  bool back_to_back_ = false;
  bool json_ = false;
  bool started_ = false;
  std::vector<unsigned char> payload_;
  std::atomic<std::uint64_t> sent_{0};
  ComponentContext* ctx_ = nullptr;  // non-owning; valid from on_configure until the run ends
  std::mutex mutex_;
  std::vector<double> latencies_us_;
  std::int64_t answers_ = 0;
  SteadyClock::time_point last_send_{};
  SteadyClock::time_point last_pong_{};
  std::optional<std::ofstream> tick_log_;
  std::optional<Topic<Ping>> ping_topic_;
  std::optional<Topic<Ping>> pong_topic_;
  std::optional<Topic<DemoState>> state_topic_;
  std::optional<Writer<Ping>> writer_;
  std::optional<Writer<DemoState>> state_writer_;
  std::optional<Reader<Ping>> reader_;  // last: its listener uses the members above
};
}  // namespace

std::unique_ptr<runtime::Component> make_ping_component() {
  return std::make_unique<PingComponent>();
}

runtime::ComponentInfo ping_info() {
  return {.name = "ping", .description = "ethoarena demo: measures one-way latency to ethoarena-pong", .rate_hz = 20};
}

}  // namespace ethoarena::ping
