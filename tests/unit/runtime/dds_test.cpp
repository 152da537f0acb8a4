// In-process DDS tests: each test creates its own domain (dds_create_domain with a loopback config
// string) with its own id in the runtime range 1–49, so they run in parallel with anything else.
#include <gtest/gtest.h>

#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "ethoarena/common/error.hpp"
#include "ethoarena/demo_dds/topics.hpp"
#include "ethoarena/runtime/clock.hpp"
#include "ethoarena/runtime/component.hpp"
#include "ethoarena/runtime/heartbeat.hpp"
#include "ethoarena/runtime/introspection.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/writer.hpp"

namespace ethoarena::runtime {
namespace {
using namespace std::chrono_literals;
using demo_dds::DemoState;
using demo_dds::Ping;

// Loopback only, never leaves the machine. Local endpoints in one process match each other.
std::string LoopbackConfig() {
  return R"(<CycloneDDS><Domain Id="any"><General><Interfaces><NetworkInterface name="lo" multicast="true"/>)"
         R"(</Interfaces></General><Discovery><LeaseDuration>2s</LeaseDuration></Discovery></Domain></CycloneDDS>)";
}

Participant MakeParticipant(int domain) {
  return Participant(DomainOptions{.domain_id = domain, .config = LoopbackConfig()});
}

DemoState State(const char* id, std::uint64_t value) {
  DemoState s{};
  copy_bounded(s.id, id);
  s.value = value;
  copy_bounded(s.source, "test");
  return s;
}

template <class T>
std::vector<Sample<T>> TakeAtLeast(const Reader<T>& reader, std::size_t n,
                                   std::chrono::nanoseconds timeout) {
  std::vector<Sample<T>> all;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (all.size() < n) {
    for (auto& s : reader.take())
      all.push_back(std::move(s));
    const auto left = deadline - std::chrono::steady_clock::now();
    if (all.size() >= n || left <= 0ns) break;
    (void)reader.wait_for_data(left);
  }
  return all;
}

TEST(Dds, WriteThenTakeRoundTrip) {
  const Participant p = MakeParticipant(1);
  const Topic<DemoState> topic(p, "test/state", TopicKind::kState);
  const Writer<DemoState> writer(topic);
  const Reader<DemoState> reader(topic);
  writer.write(State("a", 42));
  const auto samples = TakeAtLeast(reader, 1, 5s);
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_TRUE(samples[0].valid());
  EXPECT_EQ(samples[0].event(), SampleEvent::kData);
  EXPECT_STREQ(samples[0]->id, "a");
  EXPECT_EQ(samples[0]->value, 42u);
}

TEST(Dds, DisposeIsSurfacedAsAnEventWithTheKey) {
  const Participant p = MakeParticipant(2);
  const Topic<DemoState> topic(p, "test/state", TopicKind::kState);
  const Writer<DemoState> writer(topic);
  const Reader<DemoState> reader(topic);
  writer.write(State("k", 1));
  ASSERT_EQ(TakeAtLeast(reader, 1, 5s).size(), 1u);
  writer.dispose(State("k", 0));
  const auto samples = TakeAtLeast(reader, 1, 5s);
  ASSERT_EQ(samples.size(), 1u);
  const auto& last = samples.back();
  EXPECT_FALSE(last.valid());
  EXPECT_EQ(last.event(), SampleEvent::kDisposed);
  EXPECT_STREQ(last->id, "k");
}

TEST(Dds, LoanedSamplesAreReturned) {
  const Participant p = MakeParticipant(3);
  const Topic<Ping> topic(p, "test/ping", TopicKind::kFrame);
  const Writer<Ping> writer(topic);
  const Reader<Ping> reader(topic, {}, [] {
    auto q = preset(TopicKind::kFrame);
    q.depth = 0;
    return q;
  }());
  unsigned char payload[3] = {1, 2, 3};
  for (std::uint64_t i = 1; i <= 200; ++i) {
    Ping ping{};
    ping.seq = i;
    ping.payload._buffer = payload;
    ping.payload._length = ping.payload._maximum = 3;
    writer.write(ping);
  }
  std::size_t seen = 0;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  // Far more loans than Cyclone's loan pool would allow without returning them.
  while (seen < 200 && std::chrono::steady_clock::now() < deadline) {
    seen += reader.for_each_loaned(
        [](const Ping& ping, const dds_sample_info_t&) { EXPECT_EQ(ping.payload._length, 3u); }, 1);
    if (seen < 200) (void)reader.wait_for_data(100ms);
  }
  EXPECT_EQ(seen, 200u);
}

TEST(Dds, TransientLocalLateReaderGetsLatestOfEveryKey) {
  const Participant p = MakeParticipant(4);
  const Topic<DemoState> topic(p, "test/state", TopicKind::kState);
  const Writer<DemoState> writer(topic);
  for (std::uint64_t v = 1; v <= 3; ++v) {
    writer.write(State("x", v));
    writer.write(State("y", 10 * v));
  }
  const Reader<DemoState> late(topic);
  const auto samples = TakeAtLeast(late, 2, 5s);
  std::map<std::string, std::uint64_t> latest;
  for (const auto& s : samples)
    latest[s->id] = s->value;
  EXPECT_EQ(latest, (std::map<std::string, std::uint64_t>{{"x", 3}, {"y", 30}}));
}

TEST(Dds, ErrorsNameTheOperationAndReturnCode) {
  const Participant p = MakeParticipant(5);
  try {
    // Heartbeat is keyed on 'name'; a topic of another type with the same name is inconsistent.
    const Topic<DemoState> a(p, "test/clash", TopicKind::kState);
    const Topic<Ping> b(p, "test/clash", TopicKind::kState);
    FAIL() << "expected a middleware error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kMiddleware);
    EXPECT_NE(std::string(e.what()).find("dds_create_topic(test/clash) failed"), std::string::npos)
        << e.what();
  }
}

TEST(Dds, DomainFromEnvironmentIsValidated) {
  ::setenv("ETHOARENA_DOMAIN", "abc", 1);
  EXPECT_THROW((void)domain_from_environment(), Error);
  ::setenv("ETHOARENA_DOMAIN", "17", 1);
  EXPECT_EQ(domain_from_environment(), 17);
  EXPECT_EQ(resolve_domain(3), 3);
  ::unsetenv("ETHOARENA_DOMAIN");
  EXPECT_EQ(domain_from_environment(), std::nullopt);
  EXPECT_THROW((void)resolve_domain(500), Error);
}

TEST(Dds, HeartbeatMonitorSeesPublisherAndFinalState) {
  const Participant p = MakeParticipant(6);
  HeartbeatMonitor monitor(p);
  {
    HeartbeatPublisher hb(p, "unit/component", "unit", 200ms);
    hb.publish(LifecycleState::kActive, 10, 9.5, "");
    ASSERT_TRUE(monitor.wait_until(
        [](const auto& peers) {
          return peers.size() == 1 && peers[0].liveness == Liveness::kAlive;
        },
        5s));
    hb.publish(LifecycleState::kFinalized, 10, 0, "bye");
    ASSERT_TRUE(monitor.wait_until(
        [](const auto& peers) {
          return peers.size() == 1 && peers[0].state == LifecycleState::kFinalized;
        },
        5s));
  }
  // The writer is gone: dead, and the last known state is kept.
  ASSERT_TRUE(monitor.wait_until(
      [](const auto& peers) { return peers[0].liveness == Liveness::kDead; }, 5s));
  const auto peer = monitor.peer("unit/component");
  ASSERT_TRUE(peer);
  EXPECT_EQ(peer->last_error, "bye");
  EXPECT_EQ(peer->state, LifecycleState::kFinalized);
}

TEST(Dds, LockstepMasterWaitsForEveryParticipant) {
  const Participant p = MakeParticipant(7);
  LockstepMaster master(p, 50ms);
  constexpr int kTicks = 20;
  auto client = [&p](const std::string& name,
                     std::vector<std::pair<std::uint64_t, std::int64_t>>* log) {
    LockstepClient c(p, name);
    while (auto t = c.wait_tick(10s)) {
      log->emplace_back(t->seq, t->sim_time.count());
      c.ack(*t);
      if (t->last) break;
    }
  };
  std::vector<std::pair<std::uint64_t, std::int64_t>> a, b;
  std::thread ta(client, "a", &a);
  std::thread tb(client, "b", &b);
  master.wait_for_participants({"a", "b"}, 10s);
  for (int i = 0; i < kTicks; ++i)
    (void)master.step(10s, i == kTicks - 1);
  ta.join();
  tb.join();
  std::vector<std::pair<std::uint64_t, std::int64_t>> expected;
  for (int i = 0; i < kTicks; ++i)
    expected.emplace_back(i + 1, i * 50'000'000LL);
  EXPECT_EQ(a, expected);
  EXPECT_EQ(b, expected);
  EXPECT_EQ(master.ticks_done(), static_cast<std::uint64_t>(kTicks));
}

// Reader::take hands DDS its buffers in batches and keeps only the ones DDS filled: every sample
// comes back exactly once, in order, with its sequence contents, whatever `max` asks for.
// Domain 226.
TEST(Dds, TakeReturnsEverySampleOnceAcrossBatches) {
  const Participant p = MakeParticipant(226);
  const Topic<Ping> topic(p, "test/ping", TopicKind::kFrame);
  const Writer<Ping> writer(topic);
  const Reader<Ping> reader(topic, {}, [] {
    auto q = preset(TopicKind::kFrame);
    q.depth = 0;  // keep all
    return q;
  }());
  unsigned char payload[3] = {7, 8, 9};
  constexpr std::uint64_t kCount = 21;  // more than two batches
  for (std::uint64_t i = 1; i <= kCount; ++i) {
    Ping ping{};
    ping.seq = i;
    ping.payload._buffer = payload;
    ping.payload._length = ping.payload._maximum = 3;
    writer.write(ping);
  }
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (reader.read(64).size() < kCount && std::chrono::steady_clock::now() < deadline)
    (void)reader.wait_for_data(100ms);
  std::vector<std::uint64_t> seqs;
  const auto check = [&](const std::vector<Sample<Ping>>& samples) {
    for (const auto& s : samples) {
      seqs.push_back(s->seq);
      ASSERT_EQ(s->payload._length, 3u);
      EXPECT_EQ(s->payload._buffer[2], 9);
    }
  };
  const auto first = reader.take(5);
  EXPECT_EQ(first.size(), 5u);
  check(first);
  const auto rest = reader.take(64);
  EXPECT_EQ(rest.size(), kCount - 5);
  check(rest);
  EXPECT_TRUE(reader.take(64).empty());
  std::vector<std::uint64_t> expected;
  for (std::uint64_t i = 1; i <= kCount; ++i)
    expected.push_back(i);
  EXPECT_EQ(seqs, expected);
}

// A lock-step client that learns of ticks from a topic of its own has no tick reader, so the
// master sends it nothing, yet it registers and every tick waits for its ack. Domain 227.
TEST(Dds, LockstepClientWithoutTickReaderIsWaitedForAndGetsNoTick) {
  const Participant p = MakeParticipant(227);
  LockstepMaster master(p, 10ms);
  LockstepClient quiet(p, "quiet", /*read_ticks=*/false);
  master.wait_for_participants({"quiet"}, 10s);
  EXPECT_EQ(master.tick_readers(), 0);
  ClockTick t{};
  t.seq = 1;
  const auto expected = master.publish(t);
  EXPECT_EQ(expected, std::set<std::string>{"quiet"});
  EXPECT_FALSE(quiet.poll());
  EXPECT_THROW(master.await_acks(1, expected, 300ms), Error);  // waited for: it has not acked
  quiet.ack(Tick{.seq = 1});
  EXPECT_NO_THROW(master.await_acks(1, expected, 10s));
  const LockstepClient reading(p, "reading");  // the default: a tick reader, matched at once
  EXPECT_EQ(master.tick_readers(), 1);
}

// Horizons and listeners behind (docs/runtime.md): an ack beyond the current tick lets the master
// run up to it without that participant; a listener with a window of 1 is waited for one tick
// late, and the last tick waits for all of it. Domain 110.
TEST(Dds, LockstepMasterSkipsAHorizonAndLetsAListenerLag) {
  const Participant p = MakeParticipant(110);
  LockstepMaster master(p, 10ms);
  master.allow_lag("listener", 1);
  LockstepClient device(p, "device", /*read_ticks=*/false);
  LockstepClient listener(p, "listener", /*read_ticks=*/false);
  master.wait_for_participants({"device", "listener"}, 10s);
  device.ack(3);  // "nothing from me up to tick 3"
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (master.horizon("device") != 3 && std::chrono::steady_clock::now() < deadline)
    (void)master.registered();
  EXPECT_EQ(master.horizon("device"), 3u);
  EXPECT_EQ(master.horizon("listener"), 0u);
  EXPECT_NO_THROW((void)master.step(10s));  // tick 1: the listener owes nothing yet
  listener.ack(1);
  EXPECT_NO_THROW((void)master.step(10s));  // tick 2: the listener's ack of 1 is enough
  try {
    (void)master.step(300ms);  // tick 3: the listener's ack of 2 is missing; the device's is not
    ADD_FAILURE() << "tick 3 passed without the listener's ack of tick 2";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("listener"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("device"), std::string::npos) << e.what();
  }
  device.ack(4);
  listener.ack(3);
  try {
    (void)master.step(300ms, /*last=*/true);  // the last tick waits for the listener's ack of it
    ADD_FAILURE() << "the last tick passed without the listener's ack of it";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("listener"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("device"), std::string::npos) << e.what();
  }
  listener.ack(4);
  EXPECT_NO_THROW(master.await_acks(4, {"device", "listener"}, 10s));
  EXPECT_EQ(master.horizon("listener"), 0u);  // acks of the tick itself are no horizon
  // Tick 5's ack before tick 5 is published (a client that saw the tick first): no horizon.
  listener.ack(5);
  EXPECT_NO_THROW(master.await_acks(5, {"listener"}, 10s));
  EXPECT_EQ(master.horizon("listener"), 0u);
}

TEST(Dds, LockstepMasterNamesMissingParticipants) {
  const Participant p = MakeParticipant(8);
  LockstepMaster master(p, 10ms);
  try {
    master.wait_for_participants({"ghost"}, 200ms);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ghost"), std::string::npos);
  }
}

TEST(Dds, GenericReaderPrintsKnownTypesAsJson) {
  const Participant p = MakeParticipant(9);
  const Participant other =
      MakeParticipant(9);  // endpoints of another participant, as a tool sees them
  const Topic<DemoState> topic(other, "test/generic", TopicKind::kState);
  const Writer<DemoState> writer(topic);
  writer.write(State("g", 7));
  TypeRegistry types = with_runtime_types();
  demo_dds::add_demo_types(types);
  GenericReader reader(p, "test/generic", types, 5s);
  EXPECT_TRUE(reader.known_type());
  EXPECT_EQ(reader.type_name(), "ethoarena::demo::DemoState");
  std::vector<GenericSample> got;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (got.empty() && std::chrono::steady_clock::now() < deadline) {
    got = reader.take();
    if (got.empty()) (void)reader.wait_for_data(100ms);
  }
  ASSERT_EQ(got.size(), 1u);
  ASSERT_TRUE(got[0].json);
  EXPECT_EQ((*got[0].json)["value"], 7);
}

// The unknown-type path (type information from discovery) needs a writer in another process:
// tests/integration/runtime (TopicEchoRawShowsCdr).

TEST(Dds, DiscoveryListsTopicsOfOtherParticipants) {
  const Participant p = MakeParticipant(11);
  const Participant other = MakeParticipant(11);
  const Topic<Ping> topic(other, "test/listed", TopicKind::kFrame);
  const Writer<Ping> writer(topic);
  const auto endpoints = discover_endpoints(p, 5s, [](const std::vector<EndpointInfo>& e) {
    return std::any_of(e.begin(), e.end(),
                       [](const EndpointInfo& x) { return x.topic == "test/listed"; });
  });
  const auto topics = summarize(endpoints);
  const auto it = std::find_if(topics.begin(), topics.end(),
                               [](const TopicSummary& t) { return t.topic == "test/listed"; });
  ASSERT_NE(it, topics.end());
  EXPECT_EQ(it->type, "ethoarena::demo::Ping");
  EXPECT_EQ(it->writers, 1);
}

TEST(TypeRegistry, HexDumpGroupsWordsAndTruncates) {
  const unsigned char bytes[6] = {0, 1, 0xab, 0xff, 0x10, 0x20};
  EXPECT_EQ(hex_dump(bytes, 6), "0001abff 1020");
  EXPECT_EQ(hex_dump(bytes, 6, 4), "0001abff … (+2 bytes)");
}

// Answers as acks (the SST's dog brain and devices): a component that calls lockstep_answered()
// sends no ack datagram while its master, counting its answers (acknowledge), issues the next tick
// first; a master that does not count answers still gets every ack, deferred; a `last` tick is
// acked at once. A real component runner (in this process, its own participant) and a real master.
// Domain 220.
// Runs `component` as `name` with --clock lockstep on `domain` in a thread of this process (the
// component runner of every ethoarena component); its exit code lands in `exit_code`.
std::thread RunLockstepComponent(Component& component, const std::string& name, int domain,
                                 int& exit_code) {
  return std::thread([&component, name, domain, &exit_code] {
    std::vector<std::string> args = {
        name, "--name", name, "--clock", "lockstep", "--domain", std::to_string(domain), "-q"};
    std::vector<char*> argv;
    for (auto& a : args)
      argv.push_back(a.data());
    exit_code = run_component(component, static_cast<int>(argv.size()), argv.data(), {name});
  });
}

// A keep-all reader of the acks: every ack datagram sent.
Reader<ClockAck> AllAcks(const Topic<ClockAck>& topic) {
  return Reader<ClockAck>(topic, {}, [] {
    auto q = topics::clock_ack.qos;
    q.depth = 0;
    return q;
  }());
}

// The seqs `acks` got, once `last` is among them (or after 2 s).
std::set<std::uint64_t> AckedSeqs(const Reader<ClockAck>& acks, std::uint64_t last) {
  std::set<std::uint64_t> acked;
  const auto deadline = std::chrono::steady_clock::now() + 2s;
  while (acked.count(last) == 0 && std::chrono::steady_clock::now() < deadline) {
    for (const auto& s : acks.take(64)) {
      if (s.valid()) acked.insert(s->seq);
    }
    (void)acks.wait_for_data(100ms);
  }
  return acked;
}

class Answerer final : public Component {
 public:
  void on_configure(ComponentContext& ctx) override {
    topic_.emplace(ctx.participant(), "test/answer", TopicKind::kFrame);
    writer_.emplace(*topic_);
  }
  void on_execute(ComponentContext& ctx, const Tick& tick) override {
    Ping answer{};
    answer.seq = tick.seq;
    writer_->write(answer);
    ctx.lockstep_answered();
  }

 private:
  std::optional<Topic<Ping>> topic_;
  std::optional<Writer<Ping>> writer_;
};

TEST(Dds, LockstepAnswerCountsAsTheAckAndTheAckDatagramIsDeferred) {
  const Participant p = MakeParticipant(220);
  LockstepMaster master(p, 10ms);
  const Topic<Ping> answers_topic(p, "test/answer", TopicKind::kFrame);
  const Reader<Ping> answers(answers_topic);
  master.wake_on(answers.handle());
  const Topic<ClockAck> ack_topic(p, topics::clock_ack);
  const Reader<ClockAck> acks = AllAcks(ack_topic);
  Answerer component;
  int exit_code = -1;
  std::thread runner = RunLockstepComponent(component, "answerer", 220, exit_code);
  master.wait_for_participants({"answerer"}, 10s);
  EXPECT_FALSE(master.registered().count("ghost"));
  master.acknowledge("ghost", 1);  // an answer from a participant that never registered
  EXPECT_FALSE(master.registered().count("ghost"));
  const auto take_answers = [&] {
    for (const auto& s : answers.take(16)) {
      if (s.valid()) master.acknowledge("answerer", s->seq);
    }
  };
  constexpr std::uint64_t kCounted = 20;
  for (std::uint64_t i = 1; i <= kCounted; ++i)
    EXPECT_NO_THROW((void)master.step(10s, false, take_answers));
  // A master that does not count answers: the deferred ack of tick kCounted + 1 releases it.
  ClockTick t{};
  t.seq = kCounted + 1;
  auto expected = master.publish(t);
  EXPECT_EQ(expected, std::set<std::string>{"answerer"});
  EXPECT_NO_THROW(master.await_acks(t.seq, expected, 10s));
  t.seq = kCounted + 2;
  t.last = true;
  expected = master.publish(t);
  EXPECT_NO_THROW(master.await_acks(t.seq, expected, 10s));
  runner.join();
  EXPECT_EQ(exit_code, 0);  // its last tick ended the run
  const std::set<std::uint64_t> acked = AckedSeqs(acks, kCounted + 2);
  EXPECT_TRUE(acked.count(0));             // registration
  EXPECT_TRUE(acked.count(kCounted + 1));  // deferred, not dropped
  EXPECT_TRUE(acked.count(kCounted + 2));  // last: at once
  // The counted ticks went on their answers: at most a few (a loaded machine that took longer
  // than the deferral between two ticks) were acked by datagram as well.
  std::size_t counted_acks = 0;
  for (std::uint64_t i = 1; i <= kCounted; ++i)
    counted_acks += acked.count(i);
  EXPECT_LE(counted_acks, kCounted / 2);
}

// lockstep_horizon: a component that says at tick 2 "nothing from me up to tick 6" sends one ack of
// 6 and no ack for ticks 3 to 6, and the master runs them without waiting for it. Domain 111.
class HorizonGiver final : public Component {
 public:
  void on_execute(ComponentContext& ctx, const Tick& tick) override {
    if (tick.seq == 2) ctx.lockstep_horizon(6);
  }
};

TEST(Dds, LockstepHorizonIsOneAckAndNoneForTheTicksInsideIt) {
  const Participant p = MakeParticipant(111);
  LockstepMaster master(p, 10ms);
  const Topic<ClockAck> ack_topic(p, topics::clock_ack);
  const Reader<ClockAck> acks = AllAcks(ack_topic);
  HorizonGiver component;
  int exit_code = -1;
  std::thread runner = RunLockstepComponent(component, "giver", 111, exit_code);
  master.wait_for_participants({"giver"}, 10s);
  for (std::uint64_t i = 1; i <= 8; ++i)
    EXPECT_NO_THROW((void)master.step(10s, i == 8));
  runner.join();
  EXPECT_EQ(exit_code, 0);
  EXPECT_EQ(master.horizon("giver"), 6u);
  const std::set<std::uint64_t> acked = AckedSeqs(acks, 8);
  EXPECT_EQ(acked, (std::set<std::uint64_t>{0, 1, 6, 7, 8}));
}

// lockstep_on_receive_thread: a component whose ticks come from a topic of its own executes them
// on Cyclone's receive thread, in order, each acked; an exception there is handled on the main
// thread as any other (the component fails with the error's exit code). Domain 222.
class ReceiveThreadTicker final : public Component {
 public:
  void on_configure(ComponentContext& ctx) override {
    topic_.emplace(ctx.participant(), "test/ticks", TopicKind::kFrame);
    reader_.emplace(*topic_);
    ctx.lockstep_ticks_from(reader_->handle(), [this]() -> std::optional<Tick> {
      std::optional<Tick> newest;
      for (const auto& s : reader_->read(4)) {
        if (s.valid() && (!newest || s->seq > newest->seq)) newest = Tick{.seq = s->seq};
      }
      return newest;
    });
    ctx.lockstep_on_receive_thread();
    main_thread = std::this_thread::get_id();
  }
  void on_execute(ComponentContext& /*ctx*/, const Tick& tick) override {
    (void)reader_->take(4);
    const std::lock_guard lock(mutex);
    executed.push_back(tick.seq);
    if (std::this_thread::get_id() == main_thread) ++on_main_thread;
    if (tick.seq == fail_at) throw Error(ErrorCategory::kParse, "tick fails");
  }
  std::mutex mutex;
  std::vector<std::uint64_t> executed;
  int on_main_thread = 0;
  std::thread::id main_thread;
  std::uint64_t fail_at = 0;

 private:
  std::optional<Topic<Ping>> topic_;
  std::optional<Reader<Ping>> reader_;
};

TEST(Dds, LockstepTicksRunOnTheReceiveThreadAndTheirErrorsOnTheMainThread) {
  const Participant p = MakeParticipant(222);
  LockstepMaster master(p, 10ms);
  const Topic<Ping> ticks_topic(p, "test/ticks", TopicKind::kFrame);
  const Writer<Ping> ticks(ticks_topic);
  ReceiveThreadTicker component;
  component.fail_at = 6;
  int exit_code = -1;
  std::thread runner = RunLockstepComponent(component, "ticker", 222, exit_code);
  master.wait_for_participants({"ticker"}, 10s);
  // The component's reader (created before it registered) is matched in this process at once.
  const auto matched_by = std::chrono::steady_clock::now() + 10s;
  while (ticks.matched() < 1 && std::chrono::steady_clock::now() < matched_by)
    std::this_thread::sleep_for(1ms);
  ASSERT_EQ(ticks.matched(), 1);
  for (std::uint64_t seq = 1; seq <= 5; ++seq) {
    Ping tick{};
    tick.seq = seq;
    ClockTick t{};
    t.seq = seq;
    const auto expected = master.publish(t);
    ticks.write(tick);
    EXPECT_NO_THROW(master.await_acks(seq, expected, 10s)) << seq;
  }
  Ping failing{};
  failing.seq = 6;
  ticks.write(failing);
  runner.join();
  EXPECT_EQ(exit_code, 65);  // the parse error's code, from the main thread's handling
  const std::lock_guard lock(component.mutex);
  EXPECT_EQ(component.executed, (std::vector<std::uint64_t>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(component.on_main_thread, 0);
}

}  // namespace
}  // namespace ethoarena::runtime
