#include "ethoarena/runtime/clock.hpp"

#include <fmt/format.h>

#include "ethoarena/common/error.hpp"

namespace ethoarena::runtime {
namespace {
// Ticks and acks: reliable, one outstanding value per writer/participant, transient-local so a
// participant that matches late still gets the current tick and the master still sees a
// registration.
Tick to_tick(const ClockTick& t) {
  return Tick{t.seq, std::chrono::nanoseconds(t.sim_time_ns), std::chrono::nanoseconds(t.dt_ns),
              t.last};
}

std::string join_missing(const std::set<std::string>& missing) {
  return fmt::format("{}", fmt::join(missing, ", "));
}
}  // namespace

std::string_view to_string(ClockMode mode) noexcept {
  return mode == ClockMode::kRealtime ? "realtime" : "lockstep";
}

ClockMode clock_mode_from_string(std::string_view text) {
  if (text == "realtime") return ClockMode::kRealtime;
  if (text == "lockstep") return ClockMode::kLockstep;
  throw Error(ErrorCategory::kUsage,
              fmt::format("unknown clock mode '{}' (expected realtime or lockstep)", text));
}

LockstepMaster::LockstepMaster(const Participant& participant, std::chrono::nanoseconds dt,
                               std::chrono::nanoseconds start_time)
    : tick_topic_(participant, topics::clock_tick),
      ack_topic_(participant, topics::clock_ack),
      tick_writer_(tick_topic_),
      ack_reader_(ack_topic_),
      waiter_(ack_reader_.handle()),
      dt_(dt),
      sim_time_(start_time),
      heartbeats_(participant) {}

void LockstepMaster::drain() {
  for (;;) {
    auto samples = ack_reader_.take(64);
    if (samples.empty()) return;
    for (const auto& s : samples) {
      const std::string name = s->participant;
      if (!s.valid()) {
        acked_.erase(name);  // the participant left: do not wait for it any more
        horizon_.erase(name);
        continue;
      }
      auto& last = acked_[name];
      last = std::max(last, s->seq);
      // Beyond the tick being waited for and the next one: a horizon (see horizon()). The next
      // one's ack is a plain ack that came early: a client that takes its ticks from a sample
      // of the owner's (lockstep_ticks_from) may see tick n + 1 before the master publishes it.
      if (s->seq > seq_ + 1) {
        auto& h = horizon_[name];
        h = std::max(h, s->seq);
      }
    }
  }
}

std::set<std::string> LockstepMaster::dead() {
  // Heartbeat verdicts change on a scale of heartbeat periods: look at most every 50 ms, so a
  // fast lock-step loop does not pay for it on every tick.
  const auto now = std::chrono::steady_clock::now();
  if (now - dead_checked_ >= std::chrono::milliseconds(50)) {
    dead_checked_ = now;
    dead_.clear();
    for (const auto& peer : heartbeats_.snapshot()) {
      if (peer.liveness == Liveness::kDead) dead_.insert(peer.name);
    }
  }
  return dead_;
}

std::set<std::string> LockstepMaster::registered() {
  drain();
  const auto gone = dead();
  std::set<std::string> out;
  for (const auto& [name, seq] : acked_) {
    if (gone.count(name) == 0) out.insert(name);
  }
  return out;
}

void LockstepMaster::wait_for_participants(const std::vector<std::string>& names,
                                           std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto have = registered();
    std::set<std::string> missing;
    for (const auto& n : names) {
      if (have.count(n) == 0) missing.insert(n);
    }
    if (missing.empty()) return;
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) {
      throw Error(ErrorCategory::kMiddleware,
                  fmt::format("lockstep: participants did not register in time: {}",
                              join_missing(missing)));
    }
    (void)ack_reader_.wait_for_data(left);
  }
}

void LockstepMaster::wait_for_participant_count(std::size_t count,
                                                std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const auto have = registered();
    if (have.size() >= count) return;
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) {
      throw Error(ErrorCategory::kMiddleware,
                  fmt::format("lockstep: only {} of {} participants registered in time",
                              have.size(), count));
    }
    (void)ack_reader_.wait_for_data(left);
  }
}

void LockstepMaster::acknowledge(const std::string& name, std::uint64_t seq) {
  drain();  // a registration (or a leave) that came before the answer counts first
  const auto it = acked_.find(name);
  if (it != acked_.end()) it->second = std::max(it->second, seq);
}

void LockstepMaster::wake_on(dds_entity_t reader) {
  waiter_.add(reader);
}

std::uint64_t LockstepMaster::horizon(const std::string& name) const {
  const auto it = horizon_.find(name);
  return it == horizon_.end() ? 0 : it->second;
}

void LockstepMaster::allow_lag(const std::string& name, std::uint64_t window) {
  lag_[name] = window;
}

Tick LockstepMaster::step(std::chrono::nanoseconds timeout, bool last,
                          const std::function<void()>& take_answers) {
  ClockTick t{};
  t.seq = seq_ + 1;
  t.sim_time_ns = sim_time_.count();
  t.dt_ns = dt_.count();
  t.last = last;
  const auto expected = publish(t);
  await(t.seq, expected, timeout, take_answers, /*lagged=*/!last);
  const Tick done = to_tick(t);
  sim_time_ += dt_;
  return done;
}

std::set<std::string> LockstepMaster::publish(const ClockTick& tick,
                                              std::optional<dds_time_t> source_time) {
  const std::set<std::string> expected = registered();  // drains; leaves out dead participants
  seq_ = tick.seq;
  if (source_time)
    tick_writer_.write(tick, *source_time);
  else
    tick_writer_.write(tick);
  return expected;
}

void LockstepMaster::await_acks(std::uint64_t seq, const std::set<std::string>& expected,
                                std::chrono::nanoseconds timeout,
                                const std::function<void()>& take_answers) {
  await(seq, expected, timeout, take_answers, /*lagged=*/false);
}

void LockstepMaster::await(std::uint64_t seq, const std::set<std::string>& expected,
                           std::chrono::nanoseconds timeout,
                           const std::function<void()>& take_answers, bool lagged) {
  const auto needed = [&](const std::string& name) {
    if (!lagged) return seq;
    const auto it = lag_.find(name);
    return it == lag_.end() ? seq : seq - std::min(seq, it->second);
  };
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (bool first = true;; first = false) {
    drain();
    if (take_answers) take_answers();
    std::set<std::string> missing;
    for (const auto& n : expected) {
      const auto it = acked_.find(n);
      if (it != acked_.end() && it->second < needed(n)) missing.insert(n);
    }
    // Heartbeats only matter while someone is late (the common case costs nothing).
    if (!missing.empty() && !first) {
      for (const auto& n : dead())
        missing.erase(n);
    }
    if (missing.empty()) return;
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero()) {
      throw Error(ErrorCategory::kMiddleware,
                  fmt::format("lockstep: tick {} not acknowledged in time by: {}", seq,
                              join_missing(missing)));
    }
    // Re-check the heartbeats of the late ones at least every 100 ms.
    (void)waiter_.wait(std::min<std::chrono::nanoseconds>(left, std::chrono::milliseconds(100)));
  }
}

LockstepClient::LockstepClient(const Participant& participant, std::string name, bool read_ticks)
    : name_(std::move(name)),
      tick_topic_(participant, topics::clock_tick),
      ack_topic_(participant, topics::clock_ack),
      ack_writer_(ack_topic_) {
  if (read_ticks) tick_reader_.emplace(tick_topic_);
  ack(Tick{});  // seq 0: registration
}

std::optional<Tick> LockstepClient::poll() {
  std::optional<Tick> next;
  if (!tick_reader_) return next;
  for (const auto& s : tick_reader_->take(16)) {
    if (!s.valid() || s->seq <= last_seen_) continue;
    if (!next || s->seq > next->seq) next = to_tick(s.data());
  }
  if (next) last_seen_ = next->seq;
  return next;
}

std::optional<Tick> LockstepClient::wait_tick(std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (auto t = poll()) return t;
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds::zero() || !tick_reader_) return std::nullopt;
    (void)tick_reader_->wait_for_data(left);
  }
}

void LockstepClient::ack(const Tick& tick) {
  ack(tick.seq);
}

void LockstepClient::ack(std::uint64_t seq) {
  ClockAck a{};
  copy_bounded(a.participant, name_);
  a.seq = seq;
  ack_writer_.write(a);
}

}  // namespace ethoarena::runtime
