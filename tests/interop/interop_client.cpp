// An independent DDS user of the arena, written against eProsima Fast DDS only (no ethoarena code,
// no Cyclone headers): it starts a distributed lock-step SST run (the command after `--`), joins it
// as one more lock-step participant ("interop", acking every tick over Fast DDS), subscribes to
// every topic of the run and checks the values, and at tick kCommandTick sends the owner's
// cyberdevice an operator command ("walk_to 4.5,1.5") whose effect it then sees on the device state
// and the world. Exit 0 when every check held, 1 otherwise (each failure is printed), 2 on usage
// errors.
//
//   interop_client --domain 170 [--timeout 60] -- ethoarena launch tests/interop/sst_interop.yaml …

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "cdr_topic_type.hpp"
#include "checks.hpp"
#include "ethoarena_types.hpp"
#include "fastdds_qos.hpp"
#include "ros2_types.hpp"

extern char** environ;

namespace {

namespace dds = eprosima::fastdds::dds;
using namespace interop;

constexpr std::uint64_t kCommandTick = 56;  // t = 5.6 s: the owner sits in her chair (1.0, 0.9)
constexpr double kTargetX = 4.5;
constexpr const char* kCommand = "walk_to 4.5,1.5";
/// Readers of ethoarena/sst/device/operator in sst_interop.yaml's run: the owner's and the
/// stranger's cyberdevices, and this client's own (which sees the bridge forward).
constexpr int kCommandReaders = 3;
constexpr std::uint64_t kRosCommandTick = 150;  // t = 15 s: the stranger is in the room until 0:16
constexpr const char* kRosCommand = "walk_to 0.8,4.0";
const std::set<std::string> kDevices{"dog", "owner", "stranger", "toy"};

/// A Fast DDS participant on 127.0.0.1 only (UDPv4, multicast discovery on lo as
/// deploy/cyclonedds/loopback.xml gives Cyclone), with typed readers and writers.
class Client {
 public:
  explicit Client(int domain) {
    dds::DomainParticipantQos pq;
    pq.name("interop");
    pq.transport().use_builtin_transports = false;
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    pq.transport().user_transports.push_back(udp);
    participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
        domain, pq, &participant_listener_, dds::StatusMask::none());
    if (participant_ == nullptr) throw std::runtime_error("cannot create the Fast DDS participant");
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  }
  ~Client() {
    participant_->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  /// Subscribes to `topic` with our preset `qos`; `on_sample` runs (under the client's mutex) for
  /// every valid sample.
  template <class T>
  void subscribe(const std::string& topic, const Preset& qos,
                 std::function<void(const T&)> on_sample, std::uint32_t max_size = 64 * 1024) {
    dds::Topic* t = topic_for<T>(topic, max_size);
    auto listener = std::make_unique<Listener<T>>(mutex_, std::move(on_sample));
    dds::DataReader* r = subscriber_->create_datareader(t, reader_qos(qos), listener.get());
    if (r == nullptr) throw std::runtime_error("cannot create a reader of " + topic);
    listeners_.push_back(std::move(listener));
  }

  template <class T>
  dds::DataWriter* writer(const std::string& topic, const Preset& qos) {
    auto listener = std::make_unique<WriterListener>(*this);
    dds::DataWriter* w = publisher_->create_datawriter(topic_for<T>(topic, 64 * 1024),
                                                       writer_qos(qos), listener.get());
    if (w == nullptr) throw std::runtime_error("cannot create a writer of " + topic);
    writer_listeners_.push_back(std::move(listener));
    return w;
  }

  /// Readers matched with writer w (ours included: Fast DDS matches within the participant too).
  int matched(const dds::DataWriter* w) {
    const std::lock_guard lock(mutex_);
    const auto it = matched_.find(w);
    return it == matched_.end() ? 0 : it->second;
  }
  /// Notified (under mutex()) whenever a writer's match count changes.
  std::condition_variable_any& match_changed() { return match_changed_; }

  std::recursive_mutex& mutex() { return mutex_; }
  /// Samples that arrived but did not decode, over all topics.
  int decode_failures() const {
    int n = 0;
    for (const auto& f : failure_counters_)
      n += f();
    return n;
  }

 private:
  struct WriterListener final : dds::DataWriterListener {
    explicit WriterListener(Client& c) : client(c) {}
    void on_publication_matched(dds::DataWriter* writer,
                                const dds::PublicationMatchedStatus& status) override {
      const std::lock_guard lock(client.mutex_);
      client.matched_[writer] = status.current_count;
      client.match_changed_.notify_all();
    }
    Client& client;
  };
  struct ListenerBase : dds::DataReaderListener {
    virtual ~ListenerBase() = default;
  };
  template <class T>
  struct Listener final : ListenerBase {
    Listener(std::recursive_mutex& m, std::function<void(const T&)> f)
        : mutex(m), on_sample(std::move(f)) {}
    void on_subscription_matched(dds::DataReader* reader,
                                 const dds::SubscriptionMatchedStatus& status) override {
      if (std::getenv("INTEROP_VERBOSE") != nullptr)
        std::printf("interop: reader %s matched %d\n",
                    reader->get_topicdescription()->get_name().c_str(), status.current_count);
    }
    void on_data_available(dds::DataReader* reader) override {
      T sample;
      dds::SampleInfo info;
      while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        const std::lock_guard lock(mutex);
        on_sample(sample);
      }
    }
    std::recursive_mutex& mutex;
    std::function<void(const T&)> on_sample;
  };

  template <class T>
  dds::Topic* topic_for(const std::string& name, std::uint32_t max_size) {
    if (auto it = topics_.find(name); it != topics_.end()) return it->second;
    auto* type = new CdrTopicType<T>(max_size);  // owned by the TypeSupport
    failure_counters_.emplace_back([type] { return type->decode_failures; });
    dds::TypeSupport support(type);
    if (participant_->find_type(T::kTypeName).empty()) support.register_type(participant_);
    dds::Topic* t = participant_->create_topic(name, T::kTypeName, dds::TOPIC_QOS_DEFAULT);
    if (t == nullptr) throw std::runtime_error("cannot create topic " + name);
    topics_[name] = t;
    return t;
  }

  /// Prints discovery events with INTEROP_VERBOSE set (for diagnosing a run that does not meet).
  struct ParticipantListener final : dds::DomainParticipantListener {
    void on_participant_discovery(
        dds::DomainParticipant*,
        eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
      if (std::getenv("INTEROP_VERBOSE") != nullptr)
        std::printf("interop: participant %s: status %d\n", info.info.m_participantName.c_str(),
                    static_cast<int>(info.status));
    }
  };
  ParticipantListener participant_listener_;
  dds::DomainParticipant* participant_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  std::map<std::string, dds::Topic*> topics_;
  std::vector<std::unique_ptr<ListenerBase>> listeners_;
  std::vector<std::unique_ptr<WriterListener>> writer_listeners_;
  std::map<const dds::DataWriter*, int> matched_;
  std::condition_variable_any match_changed_;
  std::vector<std::function<int()>> failure_counters_;
  std::recursive_mutex
      mutex_;  // recursive: a write from a listener may deliver to our own reader at once
};

/// The child process running the SST (`ethoarena launch …`), watched through a pidfd.
class Run {
 public:
  explicit Run(std::vector<std::string> argv) {
    std::vector<char*> args;
    for (auto& a : argv)
      args.push_back(a.data());
    args.push_back(nullptr);
    if (posix_spawnp(&pid_, args[0], nullptr, nullptr, args.data(), environ) != 0)
      throw std::runtime_error("cannot start " + argv[0]);
    pidfd_ = static_cast<int>(syscall(SYS_pidfd_open, pid_, 0));
  }
  ~Run() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);  // the launcher stops every component it started
      int status = 0;
      waitpid(pid_, &status, 0);
    }
    if (pidfd_ >= 0) close(pidfd_);
  }
  Run(const Run&) = delete;
  Run& operator=(const Run&) = delete;

  /// True once the process has ended (its pidfd is readable); does not reap it.
  bool exited() const {
    pollfd p{pidfd_, POLLIN, 0};
    return pidfd_ < 0 || poll(&p, 1, 0) == 1;
  }
  /// The exit code, or -1 when it did not end within `timeout` (then it is stopped).
  int wait(std::chrono::milliseconds timeout) {
    pollfd p{pidfd_, POLLIN, 0};
    if (pidfd_ < 0 || poll(&p, 1, static_cast<int>(timeout.count())) != 1) return -1;
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

 private:
  pid_t pid_ = -1;
  int pidfd_ = -1;
};

int run(int domain, std::chrono::seconds timeout, std::vector<std::string> command) {
  // Everything the listeners touch lives longer than the client (whose threads call them).
  Checks checks;
  const Room room;  // core/sst's Room: 6 m × 5 m, plan coordinates from the lower left corner
  std::uint64_t last_tick = 0;
  std::int64_t last_sim_ns = -1;
  bool command_sent = false;
  double command_time = -1;
  double owner_x_before = -1;  // decision views between t = 1 s and the command
  double owner_x_max_after = -1;
  std::size_t state_names = 0;
  bool saw_command_effect = false;
  bool summary_ok = false;
  std::deque<ea::ClockTick> ticks;  // from the listener to the main thread, which acks them
  std::condition_variable_any wake;
  bool ros_command_forwarded = false;
  bool saw_ros_command_effect = false;
  double ros_clock = -1;
  bool ros_clock_ok = true;
  Client client(domain);

  // ---- lock-step: register as "interop" and ack every tick --------------------------------------
  auto* ack_writer = client.writer<ea::ClockAck>("ethoarena/clock/ack", presets::kParameter);
  auto* command_writer = client.writer<ea::OperatorCommand>("ethoarena/sst/device/operator",
                                                            presets::kOperatorCommand);
  {
    ea::ClockAck reg{"interop", 0};
    checks.expect(ack_writer->write(&reg), "registration ack written");
  }
  client.subscribe<ea::ClockTick>("ethoarena/clock/tick", presets::kParameter,
                                  [&](const ea::ClockTick& t) {
                                    checks.count("ethoarena/clock/tick");
                                    ticks.push_back(t);
                                    wake.notify_all();
                                  });
  client.subscribe<ea::ClockAck>("ethoarena/clock/ack", presets::kParameter,
                                 [&](const ea::ClockAck& a) {
                                   checks.count("ethoarena/clock/ack");
                                   checks.expect(!a.participant.empty(), "ack: participant named");
                                 });
  client.subscribe<ea::Heartbeat>(
      "ethoarena/heartbeat", presets::kHeartbeat, [&](const ea::Heartbeat& h) {
        checks.count("ethoarena/heartbeat");
        checks.expect(!h.name.empty() && h.pid > 0 && h.period_s > 0 && h.state <= 5,
                      "heartbeat: name, pid, period, lifecycle state");
      });

  // ---- the arena --------------------------------------------------------------------------------
  client.subscribe<ea::WorldUpdate>(
      "ethoarena/sst/world", presets::kWorld, [&](const ea::WorldUpdate& u) {
        checks.count("ethoarena/sst/world");
        checks.expect(u.phase <= ea::Phase::kFinal && u.episode >= 0 && u.episode <= 7,
                      "world: phase and episode");
        for (const ea::View* v :
             {u.has_after ? &u.after : nullptr, u.has_decision ? &u.decision : nullptr}) {
          if (v == nullptr) continue;
          checks.expect(room.inside(v->dog.body.x, v->dog.body.y), "world: the dog is in the room");
          checks.expect(v->dog.tail_length >= 0 && v->dog.tail_length <= 1,
                        "world: tail length in [0, 1]");
          for (const ea::HumanBody* h : {&v->owner, &v->stranger}) {
            if (h->in_room)
              checks.expect(room.inside(h->body.x, h->body.y),
                            "world: people in the room inside it");
          }
        }
        if (u.has_decision && u.decision.owner.in_room) {
          const double t = u.decision.time, x = u.decision.owner.body.x;
          if (command_time < 0 && t >= 1.0) owner_x_before = std::max(owner_x_before, x);
          if (command_time >= 0 && t > command_time && t < 10.0)
            owner_x_max_after = std::max(owner_x_max_after, x);
        }
      });
  client.subscribe<ea::DevicePose>(
      "ethoarena/sst/pose", presets::kState, [&](const ea::DevicePose& p) {
        checks.count("ethoarena/sst/pose");
        checks.count("ethoarena/sst/pose id=" + p.id);
        checks.expect(p.kind <= 2, "pose: kind 0..2");
        checks.expect(!p.in_room || room.inside(p.x, p.y),
                      "pose: a device in the room is inside it");
        checks.expect(std::isfinite(p.heading) && std::isfinite(p.vx) && std::isfinite(p.vy),
                      "pose: finite");
      });
  client.subscribe<ea::Frame>(
      "ethoarena/sst/frame", presets::kFrame,
      [&](const ea::Frame& f) {
        checks.count("ethoarena/sst/frame");
        checks.expect(f.encoding == "jpeg" && f.width > 0 && f.height > 0 && f.data.size() > 2 &&
                          f.data[0] == 0xFF && f.data[1] == 0xD8,
                      "frame: a JPEG");
      },
      8 * 1024 * 1024);

  // ---- the dog brain ----------------------------------------------------------------------------
  client.subscribe<ea::DogCommand>(
      "ethoarena/sst/dog/command", presets::kDogCommand, [&](const ea::DogCommand& c) {
        checks.count("ethoarena/sst/dog/command");
        checks.expect(c.id == "dog" && c.toy <= 2 && std::isfinite(c.vx) && std::isfinite(c.vy) &&
                          c.tail_length >= 0 && c.tail_length <= 1,
                      "dog command: id, toy action, finite, tail length");
      });
  client.subscribe<ea::DogInfo>(
      "ethoarena/sst/dog/info", presets::kParameter, [&](const ea::DogInfo& i) {
        checks.count("ethoarena/sst/dog/info");
        checks.expect(
            in01(i.anxiety) && in01(i.acceptance) && in01(i.attachment) && !i.state_names.empty(),
            "dog info: profile in [0, 1], state names");
        state_names = i.state_names.size();
      });
  client.subscribe<ea::DogState>("ethoarena/sst/dog/state", presets::kState,
                                 [&](const ea::DogState& s) {
                                   checks.count("ethoarena/sst/dog/state");
                                   bool ok = !s.states.empty();
                                   for (double v : s.states)
                                     ok = ok && in01(v);
                                   checks.expect(ok, "dog state: every state variable in [0, 1]");
                                   checks.expect(state_names == 0 || s.states.size() == state_names,
                                                 "dog state: one value per DogInfo state name");
                                 });

  // ---- cyberdevices -----------------------------------------------------------------------------
  client.subscribe<ea::DeviceIntent>(
      "ethoarena/sst/device/intent", presets::kDeviceIntent, [&](const ea::DeviceIntent& i) {
        checks.count("ethoarena/sst/device/intent");
        checks.expect(i.role <= 2, "intent: role");
        for (const auto& a : i.actions)
          checks.expect(a.who <= 1 && std::isfinite(a.time), "intent: action who/time");
      });
  client.subscribe<ea::DeviceState>(
      "ethoarena/sst/device/state", presets::kState, [&](const ea::DeviceState& s) {
        checks.count("ethoarena/sst/device/state");
        checks.expect(s.mode == "script" || s.mode == "operator", "device state: mode");
        if (s.id == "owner" && s.current_action == kCommand) saw_command_effect = true;
        if (s.id == "stranger" && s.current_action == kRosCommand) saw_ros_command_effect = true;
      });

  // ---- the observer -----------------------------------------------------------------------------
  client.subscribe<ea::ObserverEvent>(
      "ethoarena/sst/observer/event", presets::kState, [&](const ea::ObserverEvent& e) {
        checks.count("ethoarena/sst/observer/event");
        static const std::set<std::string> kinds{"playing", "door", "exploring", "passive",
                                                 "circling"};
        checks.expect(e.episode >= 0 && e.episode <= 7 && kinds.count(e.behaviour) == 1,
                      "observer event: episode and behaviour");
      });
  client.subscribe<ea::ObserverSummary>(
      "ethoarena/sst/observer/summary", presets::kParameter,
      [&](const ea::ObserverSummary& s) {
        checks.count("ethoarena/sst/observer/summary");
        summary_ok =
            s.steps > 0 && s.duration > 0 && !s.report_json.empty() && s.report_json.front() == '{';
      },
      1024 * 1024);

  // ---- the ROS 2 face (ethoarena-ros2-bridge): ROS 2 names, standard shapes, ROS 2's CDR --------
  client.subscribe<ea::OperatorCommand>("ethoarena/sst/device/operator", presets::kOperatorCommand,
                                        [&](const ea::OperatorCommand& c) {
                                          if (c.id == "stranger" && c.command == kRosCommand)
                                            ros_command_forwarded = true;
                                          wake.notify_all();
                                        });
  auto* ros_command_writer = client.writer<ros2::OperatorCommand>(
      "rt/ethoarena/sst/device/operator", presets::kRosDefault);
  client.subscribe<ros2::Clock>("rt/clock", presets::kRosDefault, [&](const ros2::Clock& c) {
    checks.count("rt/clock");
    ros_clock_ok = ros_clock_ok && c.clock.seconds() > ros_clock;
    ros_clock = c.clock.seconds();
  });
  for (const std::string& id : kDevices) {
    client.subscribe<ros2::PoseStamped>(
        "rt/ethoarena/sst/pose/" + id, presets::kRosDefault, [&, id](const ros2::PoseStamped& p) {
          checks.count("rt/ethoarena/sst/pose/" + id);
          const auto& q = p.orientation;
          checks.expect(p.header.frame_id == "room" && p.position.z == 0.0 &&
                            std::abs(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w - 1.0) < 1e-9,
                        "ROS pose: frame room, z 0, unit quaternion");
          if (id == "dog")
            checks.expect(room.inside(p.position.x, p.position.y),
                          "ROS pose: the dog is in the room");
        });
  }
  client.subscribe<ros2::TFMessage>("rt/tf", presets::kRosTf, [&](const ros2::TFMessage& m) {
    checks.count("rt/tf");
    checks.expect(!m.transforms.empty(), "tf: transforms");
    for (const auto& t : m.transforms)
      checks.expect(t.header.frame_id == "room" && kDevices.count(t.child_frame_id) == 1,
                    "tf: room -> device frames");
  });
  client.subscribe<ros2::CompressedImage>(
      "rt/ethoarena/sst/frame/compressed", presets::kRosDefault,
      [&](const ros2::CompressedImage& c) {
        checks.count("rt/ethoarena/sst/frame/compressed");
        checks.expect(
            c.format == "jpeg" && c.data.size() > 2 && c.data[0] == 0xFF && c.data[1] == 0xD8,
            "ROS compressed image: JPEG");
      },
      8 * 1024 * 1024);
  client.subscribe<ros2::Image>(
      "rt/ethoarena/sst/frame", presets::kRosDefault,
      [&](const ros2::Image& i) {
        checks.count("rt/ethoarena/sst/frame");
        checks.expect(i.encoding == "rgb8" && i.width == 320 && i.height == 240 &&
                          i.step == i.width * 3 &&
                          i.data.size() == std::size_t{i.step} * i.height && i.is_bigendian == 0,
                      "ROS image: rgb8 320x240, step and size");
      },
      8 * 1024 * 1024);
  client.subscribe<ros2::DogState>("rt/ethoarena/sst/dog/state", presets::kRosDefault,
                                   [&](const ros2::DogState& d) {
                                     checks.count("rt/ethoarena/sst/dog/state");
                                     bool ok = d.id == "dog" && !d.states.empty();
                                     for (double v : d.states)
                                       ok = ok && in01(v);
                                     checks.expect(ok, "ROS dog state: states in [0, 1]");
                                   });
  client.subscribe<ros2::DogInfo>(
      "rt/ethoarena/sst/dog/info", presets::kRosLatched, [&](const ros2::DogInfo& d) {
        checks.count("rt/ethoarena/sst/dog/info");
        checks.expect(in01(d.anxiety) && !d.state_names.empty() && !d.secondary.empty(),
                      "ROS dog info: profile, names, parameters");
      });
  client.subscribe<ros2::ObserverEvent>(
      "rt/ethoarena/sst/observer/event", presets::kRosDefault, [&](const ros2::ObserverEvent& e) {
        checks.count("rt/ethoarena/sst/observer/event");
        checks.expect(e.episode >= 0 && e.episode <= 7 && !e.behaviour.empty(),
                      "ROS observer event: episode, behaviour");
      });
  client.subscribe<ros2::ObserverSummary>(
      "rt/ethoarena/sst/observer/summary", presets::kRosLatched,
      [&](const ros2::ObserverSummary& o) {
        checks.count("rt/ethoarena/sst/observer/summary");
        checks.expect(o.steps > 0 && !o.report_json.empty(), "ROS observer summary");
      },
      1024 * 1024);

  // ---- the run: ack every tick (commands first) until the run ends ------------------------------
  Run sst(std::move(command));
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  {
    std::unique_lock lock(client.mutex());
    while (!sst.exited() && std::chrono::steady_clock::now() < deadline) {
      // Bounded wait: the pidfd is checked at least every 50 ms.
      wake.wait_for(lock, std::chrono::milliseconds(50), [&] { return !ticks.empty(); });
      while (!ticks.empty()) {
        const ea::ClockTick t = ticks.front();
        ticks.pop_front();
        if (t.seq <= last_tick) continue;  // a latched repeat
        checks.expect(last_tick == 0 || t.seq == last_tick + 1, "clock: ticks follow each other");
        checks.expect(t.sim_time_ns > last_sim_ns && t.dt_ns > 0, "clock: simulated time advances");
        last_tick = t.seq;
        last_sim_ns = t.sim_time_ns;
        // Writes happen without our mutex: Fast DDS may deliver to our own readers in the same
        // call, and its listener threads take our mutex while holding their reader's lock.
        if (t.seq == kCommandTick) {  // Fast DDS -> the owner's cyberdevice
          // The command topic is volatile: a sample written before a reader matched is not
          // that reader's. Discovery across the two implementations usually completes before
          // the first tick, but a lost discovery datagram is repaired only at Fast DDS's next
          // heartbeat (seconds): hold this tick (the run waits for our ack) until the owner's
          // and the stranger's devices (and our own reader) have matched.
          checks.expect(client.match_changed().wait_for(
                            lock, std::chrono::seconds(20),
                            [&] { return client.matched(command_writer) >= kCommandReaders; }),
                        "the devices' readers match the operator command writer");
          ea::OperatorCommand c{"owner", 1, kCommand};
          command_time = static_cast<double>(t.sim_time_ns) * 1e-9;
          lock.unlock();
          command_sent = command_writer->write(&c);
          lock.lock();
          checks.expect(command_sent, "operator command written");
        }
        if (t.seq == kRosCommandTick) {  // ROS 2 -> bridge -> the stranger's cyberdevice
          checks.expect(client.match_changed().wait_for(
                            lock, std::chrono::seconds(20),
                            [&] { return client.matched(ros_command_writer) >= 1; }),
                        "the bridge's reader matches the ROS 2 operator command writer");
          ros2::OperatorCommand c{"stranger", 1, kRosCommand};
          lock.unlock();
          const bool written = ros_command_writer->write(&c);
          lock.lock();
          checks.expect(written, "ROS operator command written");
          // Hold the tick until the bridge has forwarded it (it is no lock-step participant).
          checks.expect(
              wake.wait_for(lock, std::chrono::seconds(5), [&] { return ros_command_forwarded; }),
              "the bridge forwards the ROS 2 operator command");
        }
        ea::ClockAck ack{"interop", t.seq};
        lock.unlock();
        const bool acked = ack_writer->write(&ack);
        lock.lock();
        checks.expect(acked, "tick acked");
      }
    }
  }
  const int rc = sst.wait(std::chrono::milliseconds(0));
  const std::lock_guard lock(client.mutex());
  checks.expect(rc == 0, "the SST run exits 0 (got " + std::to_string(rc) + ")");
  for (const char* topic :
       {"ethoarena/clock/tick", "ethoarena/clock/ack", "ethoarena/heartbeat", "ethoarena/sst/world",
        "ethoarena/sst/pose", "ethoarena/sst/pose id=dog", "ethoarena/sst/pose id=owner",
        "ethoarena/sst/pose id=toy", "ethoarena/sst/frame", "ethoarena/sst/dog/command",
        "ethoarena/sst/dog/info", "ethoarena/sst/dog/state", "ethoarena/sst/device/intent",
        "ethoarena/sst/device/state", "ethoarena/sst/observer/event",
        "ethoarena/sst/observer/summary"})
    checks.expect_received(topic);
  for (const char* topic :
       {"rt/clock", "rt/tf", "rt/ethoarena/sst/pose/dog", "rt/ethoarena/sst/pose/owner",
        "rt/ethoarena/sst/pose/stranger", "rt/ethoarena/sst/pose/toy",
        "rt/ethoarena/sst/frame/compressed", "rt/ethoarena/sst/frame", "rt/ethoarena/sst/dog/state",
        "rt/ethoarena/sst/dog/info", "rt/ethoarena/sst/observer/event",
        "rt/ethoarena/sst/observer/summary"})
    checks.expect_received(topic);
  checks.expect(ros_clock_ok && ros_clock > 60.0, "/clock advances to the end of the run");
  checks.expect(saw_ros_command_effect, std::string("stranger device state reports the ROS 2 "
                                                    "operator command '") +
                                            kRosCommand + "'");
  checks.expect(last_tick > kRosCommandTick, "the run went past the command ticks");
  checks.expect(summary_ok, "observer summary: steps, duration, report JSON");
  checks.expect(client.decode_failures() == 0, "every sample decoded");
  // Fast DDS -> Cyclone: the operator command changed what the owner does.
  checks.expect(saw_command_effect,
                std::string("owner device state reports the operator command '") + kCommand + "'");
  checks.expect(
      owner_x_before > 0 && owner_x_before < 1.6,
      "before the command the owner is at her chair (x " + std::to_string(owner_x_before) + ")");
  checks.expect(owner_x_max_after > kTargetX - 1.5,
                "after the command the owner walks towards x = 4.5 (reached x " +
                    std::to_string(owner_x_max_after) + ")");
  std::printf("interop: owner x at her chair %.2f, after '%s' at t = %.1f s up to %.2f\n",
              owner_x_before, kCommand, command_time, owner_x_max_after);
  return checks.report();
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  int domain = -1;
  int timeout_s = 60;
  std::vector<std::string> command;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--domain" && i + 1 < argc) {
      domain = std::atoi(argv[++i]);
    } else if (a == "--timeout" && i + 1 < argc) {
      timeout_s = std::atoi(argv[++i]);
    } else if (a == "--") {
      command.assign(argv + i + 1, argv + argc);
      break;
    } else {
      std::fprintf(stderr, "usage: %s --domain N [--timeout S] -- COMMAND…\n", argv[0]);
      return 2;
    }
  }
  if (domain < 0 || domain > 232 || command.empty() || timeout_s <= 0) {
    std::fprintf(stderr, "usage: %s --domain N [--timeout S] -- COMMAND…\n", argv[0]);
    return 2;
  }
  try {
    return run(domain, std::chrono::seconds(timeout_s), std::move(command));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "interop_client: %s\n", e.what());
    return 1;
  }
}
