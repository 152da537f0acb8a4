#include "ethoarena/console/console_component.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>

#include "ethoarena/common/error.hpp"
#include "ethoarena/console/homecare_scene.hpp"
#include "ethoarena/recording/recorder.hpp"
#include "ethoarena/runtime/heartbeat.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst/profile.hpp"
#include "ethoarena/sst/scene_inputs.hpp"

namespace ethoarena::console {
namespace fs = std::filesystem;
namespace {

using nlohmann::json;
using runtime::Reader;
using runtime::Topic;
using runtime::Writer;
using Clock = std::chrono::steady_clock;

/// The topics of a movement recording: what a replay needs to show the run again.
std::vector<std::string> recorded_topics() {
  return {sst_dds::topics::world.name,        sst_dds::topics::pose.name,
          sst_dds::topics::dog_state.name,    sst_dds::topics::dog_info.name,
          sst_dds::topics::device_state.name, sst_dds::topics::observer_event.name};
}

std::int64_t wall_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string dump(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string ack(const char* cmd, std::string text) {
  return dump({{"type", "ack"}, {"cmd", cmd}, {"message", std::move(text)}});
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

bool plain_name(const std::string& s) {
  return !s.empty() && s.size() < 100 && s.front() != '.' &&
         std::all_of(s.begin(), s.end(), [](char c) {
           return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
         });
}

}  // namespace

struct ConsoleComponent::Topics {
  explicit Topics(const runtime::Participant& p)
      : world(p, sst_dds::topics::world),
        dog_state(p, sst_dds::topics::dog_state),
        dog_info(p, sst_dds::topics::dog_info),
        dog_profile(p, sst_dds::topics::dog_profile),
        device_state(p, sst_dds::topics::device_state),
        pose(p, sst_dds::topics::pose),
        op(p, sst_dds::topics::operator_command),
        observer_event(p, sst_dds::topics::observer_event),
        summary(p, sst_dds::topics::observer_summary),
        frame(p, sst_dds::topics::frame),
        clock(p, sst_dds::topics::clock_control),
        world_reader(world),
        dog_state_reader(dog_state),
        dog_info_reader(dog_info),
        device_state_reader(device_state),
        pose_reader(pose, {}, runtime::with_depth(sst_dds::topics::pose.qos, 8)),
        // The observer codes every step; a deeper history keeps the running seconds exact when
        // the console is briefly busy.
        observer_reader(observer_event, {},
                        runtime::with_depth(sst_dds::topics::observer_event.qos, 64)),
        summary_reader(summary),
        frame_reader(frame),
        profile_writer(dog_profile),
        operator_writer(op),
        clock_writer(clock),
        heartbeats(p) {}
  Topic<sst_dds::WorldUpdate> world;
  Topic<sst_dds::DogState> dog_state;
  Topic<sst_dds::DogInfo> dog_info;
  Topic<sst_dds::DogProfile> dog_profile;
  Topic<sst_dds::DeviceState> device_state;
  Topic<sst_dds::DevicePose> pose;
  Topic<sst_dds::OperatorCommand> op;
  Topic<sst_dds::ObserverEvent> observer_event;
  Topic<sst_dds::ObserverSummary> summary;
  Topic<sst_dds::Frame> frame;
  Topic<sst_dds::ClockControl> clock;
  Reader<sst_dds::WorldUpdate> world_reader;
  Reader<sst_dds::DogState> dog_state_reader;
  Reader<sst_dds::DogInfo> dog_info_reader;
  Reader<sst_dds::DeviceState> device_state_reader;
  Reader<sst_dds::DevicePose> pose_reader;
  Reader<sst_dds::ObserverEvent> observer_reader;
  Reader<sst_dds::ObserverSummary> summary_reader;
  Reader<sst_dds::Frame> frame_reader;
  Writer<sst_dds::DogProfile> profile_writer;
  Writer<sst_dds::OperatorCommand> operator_writer;
  Writer<sst_dds::ClockControl> clock_writer;
  runtime::HeartbeatMonitor heartbeats;
};

struct ConsoleComponent::Recording {
  Recording(const runtime::Participant& p, fs::path f)
      : recorder(p, recorded_topics()), file(std::move(f)) {}
  recording::Recorder recorder;
  fs::path file;
  std::string started_by;
  std::thread thread;
  std::atomic<std::uint64_t> records{0};
  std::string error;  // set by the thread before it ends
};

fs::path find_web_root(const fs::path& web_root) {
  const auto has_index = [](const fs::path& d) {
    std::error_code ec;
    return fs::is_regular_file(d / "index.html", ec);
  };
  if (!web_root.empty()) {
    if (!has_index(web_root))
      throw Error(ErrorCategory::kIo,
                  fmt::format("web_root {}: no index.html there", web_root.string()));
    return web_root;
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share/ethoarena/console/web";
    if (has_index(installed)) return installed;
    for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.parent_path();
         dir = dir.parent_path()) {
      if (has_index(dir / "components/console/web")) return dir / "components/console/web";
    }
  }
  const fs::path source = fs::path(ETHOARENA_CONSOLE_WEB_DIR);
  if (has_index(source)) return source;
  throw Error(ErrorCategory::kIo,
              "no console web root found (looked next to the executable and in the source tree); "
              "give --web-root DIR");
}

std::vector<std::string> expand_shorthands(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  constexpr std::array<std::pair<std::string_view, std::string_view>, 5> kShort{
      {{"--listen", "listen"},
       {"--tokens", "tokens"},
       {"--tls-cert", "tls_cert"},
       {"--tls-key", "tls_key"},
       {"--web-root", "web_root"}}};
  for (std::size_t i = 1; i + 1 < args.size(); ++i) {
    const auto it = std::find_if(kShort.begin(), kShort.end(),
                                 [&](const auto& s) { return s.first == args[i]; });
    if (it != kShort.end()) {
      args[i + 1] = std::string(it->second) + "=" + args[i + 1];
      args[i] = "--param";
      ++i;
    }
  }
  return args;
}

ConsoleComponent::ConsoleComponent() {
  clock_.speed = 1.0;
}

ConsoleComponent::~ConsoleComponent() = default;

void ConsoleComponent::declare(runtime::Parameters& p) {
  p.declare("listen", "127.0.0.1:8080",
            "HOST:PORT to serve on (port 0: any free one); other than loopback needs tokens");
  p.declare("tokens", "", "token file: one 'TOKEN viewer|operator [NAME]' per line");
  p.declare("tls_cert", "", "PEM certificate chain: serve HTTPS/WSS (with tls_key)");
  p.declare("tls_key", "", "PEM private key of tls_cert");
  p.declare("web_root", "", "directory of the page (default: found next to the executable)");
  p.declare("recordings_dir", "",
            "where movement recordings are written (default: a new directory under $TMPDIR)");
  p.declare("profiles_dir", "", "profile files offered in the page (default: scenes/sst/profiles)");
  p.declare("dog_id", "dog", "device id of the dog");
  p.declare("owner_id", "owner", "device id of the owner");
  p.declare("stranger_id", "stranger", "device id of the stranger");
  p.declare("toy_id", "toy", "device id of the toy");
  p.declare("message_rate", 40.0, "messages per second a browser may send (flood limit)");
  p.declare("scene", "sst", "what the run is: sst (Strange Situation Test) or homecare");
  p.declare("homecare_scene", "",
            "homecare: the apartment's scene file (default: scenes/homecare/apartment.home)");
}

void ConsoleComponent::on_configure(runtime::ComponentContext& ctx) {
  ctx_ = &ctx;
  const auto& p = ctx.params();
  dog_id_ = p.get_string("dog_id");
  owner_id_ = p.get_string("owner_id");
  stranger_id_ = p.get_string("stranger_id");
  toy_id_ = p.get_string("toy_id");
  world_ = WorldState({}, {dog_id_, owner_id_, stranger_id_, toy_id_});
  ServerOptions options;
  options.listen = parse_listen_address(p.get_string("listen"));
  if (const std::string t = p.get_string("tokens"); !t.empty())
    options.tokens = TokenTable::load(t);
  const std::string cert = p.get_string("tls_cert");
  const std::string key = p.get_string("tls_key");
  if (cert.empty() != key.empty()) {
    throw Error(ErrorCategory::kUsage, "--tls-cert and --tls-key go together");
  }
  if (!cert.empty()) options.tls = TlsFiles{cert, key};
  options.web_root = find_web_root(p.get_string("web_root"));
  options.message_rate = p.get_double("message_rate");
  options.message_burst = 2 * options.message_rate;
  recordings_dir_ = p.get_string("recordings_dir");
  if (recordings_dir_.empty()) {
    std::error_code ec;
    fs::path tmp = fs::temp_directory_path(ec);
    if (ec) tmp = "/tmp";
    recordings_dir_ = tmp / fmt::format("ethoarena-console-{}", ::getpid());
  }
  profiles_dir_ = p.get_string("profiles_dir");
  if (profiles_dir_.empty()) {
    try {
      profiles_dir_ = sst::find_scenes_dir() / "sst" / "profiles";
    } catch (const Error&) {  // no scenes: the page offers no profile files
    }
  }
  topics_ = std::make_unique<Topics>(ctx.participant());
  if (const std::string scene = p.get_string("scene"); scene == "homecare") {
    scene_ = std::make_unique<HomecareScene>(ctx.participant(), p.get_string("homecare_scene"));
    for (const dds_entity_t reader : scene_->readers())
      ctx.on_data(reader, [this] { take_scene(); });
  } else if (scene == "sst") {
    ctx.on_data(topics_->world_reader, [this] { take_world(); });
    ctx.on_data(topics_->pose_reader, [this] { take_poses(); });
    ctx.on_data(topics_->dog_state_reader, [this] { take_others(); });
    ctx.on_data(topics_->dog_info_reader, [this] { take_others(); });
    ctx.on_data(topics_->device_state_reader, [this] { take_others(); });
    ctx.on_data(topics_->observer_reader, [this] { take_others(); });
    ctx.on_data(topics_->summary_reader, [this] { take_others(); });
    ctx.on_data(topics_->frame_reader, [this] { take_frames(); });
  } else {
    throw Error(ErrorCategory::kUsage,
                fmt::format("scene '{}': expected sst or homecare", scene.substr(0, 40)));
  }
  const std::string listen = p.get_string("listen");
  server_ = std::make_unique<HttpServer>(std::move(options), *this);
  const auto addr = parse_listen_address(listen);
  const bool v6 = addr.host.find(':') != std::string::npos;
  ctx.log(fmt::format("console at {}://{}{}{}:{}/ ({} access{})", server_->tls() ? "https" : "http",
                      v6 ? "[" : "", addr.host, v6 ? "]" : "", server_->port(),
                      p.get_string("tokens").empty() ? "local operator" : "token",
                      server_->tls() ? ", TLS" : ""));
}

void ConsoleComponent::take_world() {
  const auto samples = topics_->world_reader.take(16);
  std::lock_guard lock(mutex_);
  bool push = false;
  for (const auto& s : samples) {
    if (!s.valid()) continue;
    const std::int64_t source = s.info().source_timestamp;
    for (const auto& e : world_.on_world(s.data(), source))
      publish_event_locked(e);
    // While the test runs a state goes out per World step, with its poses (take_poses); the
    // first and the last update have none.
    push = push || s->phase != ethoarena_sst_PHASE_DECISION;
  }
  if (push) push_state_locked();
}

void ConsoleComponent::take_poses() {
  const auto samples = topics_->pose_reader.take(32);
  std::lock_guard lock(mutex_);
  bool push = false;
  for (const auto& s : samples) {
    if (!s.valid()) continue;
    world_.on_pose(s.data(), s.info().source_timestamp);
    const auto id = sst_dds::view(s->id);
    if (id == dog_id_ && dds_latency_ms_.size() < 1'000'000)
      dds_latency_ms_.push_back(static_cast<double>(wall_ns() - s.info().source_timestamp) / 1e6);
    // One state per World step: the arena writes the toy's pose last (and, should that one not
    // come, the dog's pose of a newer step pushes the older step out).
    if (id == toy_id_ || (id == dog_id_ && s->step > pushed_step_ + 1)) {
      push = true;
      pushed_step_ = s->step;
    }
  }
  if (push) push_state_locked();
}

void ConsoleComponent::take_others() {
  std::lock_guard lock(mutex_);
  for (const auto& s : topics_->dog_state_reader.take(16)) {
    if (s.valid() && sst_dds::view(s->id) == dog_id_) world_.on_dog_state(s.data());
  }
  for (const auto& s : topics_->dog_info_reader.take(4)) {
    if (!s.valid() || sst_dds::view(s->id) != dog_id_) continue;
    for (const auto& e : world_.on_dog_info(s.data()))
      publish_event_locked(e);
  }
  for (const auto& s : topics_->device_state_reader.take(16)) {
    if (!s.valid()) continue;
    for (const auto& e : world_.on_device_state(s.data()))
      publish_event_locked(e);
  }
  for (const auto& s : topics_->observer_reader.take(64)) {
    if (!s.valid()) continue;
    for (const auto& e : world_.on_observer_event(s.data()))
      publish_event_locked(e);
  }
  for (const auto& s : topics_->summary_reader.take(2)) {
    if (!s.valid()) continue;
    for (const auto& e : world_.on_summary(s.data()))
      publish_event_locked(e);
    push_state_locked();
  }
}

void ConsoleComponent::take_scene() {
  std::lock_guard lock(mutex_);
  bool push = false;
  for (const auto& e : scene_->take(push))
    publish_event_locked(e);
  if (push) push_state_locked();
}

void ConsoleComponent::take_frames() {
  for (const auto& s : topics_->frame_reader.take(4)) {
    if (!s.valid() || sst_dds::view(s->encoding) != "jpeg") continue;
    auto bytes = std::make_shared<const std::string>(reinterpret_cast<const char*>(s->data._buffer),
                                                     s->data._length);
    {
      std::lock_guard lock(mutex_);
      frame_meta_ = json{{"seq", s->seq},
                         {"time", s->time},
                         {"width", s->width},
                         {"height", s->height},
                         {"bytes", s->data._length}};
    }
    server_->publish_frame(std::move(bytes));
  }
}

void ConsoleComponent::watch_components() {
  const auto now = Clock::now();
  if (now < next_watch_) return;
  next_watch_ = now + std::chrono::seconds(1);
  const auto peers = topics_->heartbeats.snapshot();
  std::lock_guard lock(mutex_);
  for (const auto& peer : peers) {
    if (peer.name == ctx_->name()) continue;
    const bool alive = peer.liveness != runtime::Liveness::kDead;
    const bool finished = peer.state == runtime::LifecycleState::kFinalized;
    const auto it = alive_.find(peer.name);
    if (it == alive_.end()) {
      alive_[peer.name] = alive;
      continue;
    }
    if (it->second == alive) continue;
    it->second = alive;
    add_event_locked("component", alive      ? fmt::format("component '{}' is back", peer.name)
                                  : finished ? fmt::format("component '{}' has finished", peer.name)
                                             : fmt::format("component '{}' is lost", peer.name));
  }
}

void ConsoleComponent::on_execute(runtime::ComponentContext& /*ctx*/, const runtime::Tick&) {
  watch_components();
  std::lock_guard lock(mutex_);
  if (recording_ && !recording_->thread.joinable() && !recording_->error.empty()) {
    publish_event_locked(world_.add_event("recording", "recording failed: " + recording_->error));
    recording_.reset();
  }
}

void ConsoleComponent::on_shutdown(runtime::ComponentContext& ctx) {
  server_.reset();  // no more callbacks from here on
  std::lock_guard lock(mutex_);
  if (recording_) (void)stop_recording("shutdown");
  if (!dds_latency_ms_.empty()) {
    ctx.log(fmt::format("world updates over {}: DDS latency median {:.2f} ms, p99 {:.2f} ms",
                        dds_latency_ms_.size(), percentile(dds_latency_ms_, 0.5),
                        percentile(dds_latency_ms_, 0.99)));
  }
}

// ---- state -----------------------------------------------------------------------------------

json ConsoleComponent::full_state() const {
  json j = scene_ ? scene_->state() : world_.state();
  if (!scene_) j["scene"] = "sst";
  const auto holder = [&](Person p) {
    const auto& h = claims_.holder(p);
    return h ? json{{"client", h->client}, {"name", h->name}} : json();
  };
  if (!scene_) {  // the SST's sections: take-over, clock control, recordings, camera
    j["claims"] = {{"owner", holder(Person::kOwner)}, {"stranger", holder(Person::kStranger)}};
    j["clock"] = {{"paused", clock_.paused}, {"speed", clock_.speed}, {"steps", clock_.steps}};
    j["recording"] = {{"on", recording_ != nullptr},
                      {"records", recording_ ? recording_->records.load() : 0},
                      {"files", json::array()}};
    for (const auto& f : recordings_)
      j["recording"]["files"].push_back(f.filename().string());
    if (frame_meta_) j["frame"] = *frame_meta_;
  }
  if (server_) {
    const ServerStats s = server_->stats();
    j["console"] = {{"clients", s.clients},
                    {"unauthorized", s.unauthorized},
                    {"malformed", s.malformed},
                    {"unknown", s.unknown},
                    {"bad_argument", s.bad_argument},
                    {"too_large", s.too_large},
                    {"flooded", s.flooded},
                    {"forbidden", s.forbidden},
                    {"commands", s.commands},
                    {"states_replaced", s.states_replaced},
                    {"events_dropped", s.events_dropped}};
  }
  return j;
}

void ConsoleComponent::push_state_locked() {
  if (server_) server_->publish_state(std::make_shared<const std::string>(dump(full_state())));
}

void ConsoleComponent::add_event_locked(std::string kind, std::string text) {
  publish_event_locked(scene_ ? scene_->add_event(std::move(kind), std::move(text))
                              : world_.add_event(std::move(kind), std::move(text)));
}

void ConsoleComponent::publish_event_locked(const Event& e) {
  json j = to_json(e);
  j["type"] = "event";
  if (server_) server_->publish_event(std::make_shared<const std::string>(dump(j)));
}

// ---- the backend -----------------------------------------------------------------------------

std::optional<HttpReply> ConsoleComponent::get(const std::string& path, const ClientInfo&) {
  std::lock_guard lock(mutex_);
  if (path == "state") return HttpReply{200, "application/json", dump(full_state()), {}};
  if (path == "report") {
    if (world_.report().empty()) {
      return HttpReply{404,
                       "application/json",
                       dump({{"error", "no report yet: the observer writes it when the run ends"}}),
                       {}};
    }
    return HttpReply{200, "application/json", world_.report(), {}};
  }
  if (path == "stats") {
    json j = full_state()["console"];
    j["dds_latency_ms"] = {{"samples", dds_latency_ms_.size()},
                           {"median", percentile(dds_latency_ms_, 0.5)},
                           {"p99", percentile(dds_latency_ms_, 0.99)}};
    return HttpReply{200, "application/json", dump(j), {}};
  }
  if (path == "profiles") {
    json list = json::array();
    std::error_code ec;
    std::vector<fs::path> files;
    if (!profiles_dir_.empty()) {
      for (fs::directory_iterator it(profiles_dir_, ec), end; !ec && it != end; it.increment(ec)) {
        if (it->path().extension() == ".profile") files.push_back(it->path());
      }
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      try {
        const sst::Profile pr = sst::Profile::load(f);
        list.push_back({{"file", f.filename().string()},
                        {"name", pr.name},
                        {"anxiety", pr.anxiety},
                        {"acceptance", pr.acceptance},
                        {"attachment", pr.attachment}});
      } catch (const Error&) {  // a broken file is not offered
      }
    }
    return HttpReply{200, "application/json", dump(list), {}};
  }
  if (path.rfind("recordings/", 0) == 0) {
    const std::string name = path.substr(11);
    for (const auto& f : recordings_) {
      if (plain_name(name) && f.filename() == name) {
        std::ifstream in(f, std::ios::binary);
        std::ostringstream body;
        body << in.rdbuf();
        return HttpReply{200, "application/octet-stream", body.str(),
                         fmt::format("attachment; filename=\"{}\"", name)};
      }
    }
    return HttpReply{404, "application/json", dump({{"error", "no such recording"}}), {}};
  }
  return std::nullopt;
}

std::string ConsoleComponent::hello(const ClientInfo& client) {
  std::lock_guard lock(mutex_);
  json events = json::array();
  for (const auto& e : scene_ ? scene_->events() : world_.events())
    events.push_back(to_json(e));
  return dump({{"type", "hello"},
               {"client", client.id},
               {"name", client.identity.name},
               {"role", to_string(client.identity.role)},
               {"events", events},
               {"state", full_state()}});
}

std::string ConsoleComponent::handle(const ClientInfo& client, const ClientCommand& c) {
  std::lock_guard lock(mutex_);
  std::string reply = command(client, c);
  push_state_locked();
  return reply;
}

void ConsoleComponent::closed(const ClientInfo& client) {
  std::lock_guard lock(mutex_);
  for (const Person p : claims_.release_all(client.id)) {
    send_operator(p, "script");
    publish_event_locked(
        world_.add_event("command", fmt::format("{} left: the {} follows the script again",
                                                client.identity.name, to_string(p))));
  }
  push_state_locked();
}

void ConsoleComponent::send_operator(Person person, const std::string& statement) {
  sst_dds::OperatorCommand c{};
  runtime::copy_bounded(c.id, person == Person::kOwner ? owner_id_ : stranger_id_);
  c.seq = ++operator_seq_;
  runtime::copy_bounded(c.command, statement);
  topics_->operator_writer.write(c);
}

void ConsoleComponent::publish_clock(const std::string& sender) {
  ++clock_.seq;
  runtime::copy_bounded(clock_.sender, sender);
  topics_->clock_writer.write(clock_);
}

std::string ConsoleComponent::command(const ClientInfo& client, const ClientCommand& c) {
  const std::string& who = client.identity.name;
  const auto log = [&](const std::string& what) {
    ctx_->log(fmt::format("command from {} ({}, {}, client {}): {}", who,
                          to_string(client.identity.role), client.remote, client.id, what));
  };
  const auto event = [&](const std::string& text) {
    publish_event_locked(world_.add_event("command", fmt::format("{}: {}", who, text)));
  };
  const char* name = command_name(c);
  if (const auto* ping = std::get_if<Ping>(&c)) {
    return dump({{"type", "pong"}, {"t", ping->t}});
  }
  if (scene_) {
    const auto text = scene_->command(who, c);
    if (!text)
      return error_message("unknown_command",
                           fmt::format("the {} scene has no '{}' command", scene_->name(), name));
    log(*text);
    add_event_locked("command", fmt::format("{}: {}", who, *text));
    return ack(name, *text);
  }
  if (std::holds_alternative<Pause>(c) || std::holds_alternative<Resume>(c)) {
    clock_.paused = std::holds_alternative<Pause>(c);
    publish_clock(who);
    log(name);
    event(clock_.paused ? "pause" : "resume");
    return ack(name, clock_.paused ? "paused" : "running");
  }
  if (std::holds_alternative<Step>(c)) {
    if (!clock_.paused) return error_message("bad_state", "step: pause the run first");
    ++clock_.steps;
    publish_clock(who);
    log(name);
    return ack(name, fmt::format("step {}", clock_.steps));
  }
  if (const auto* s = std::get_if<Speed>(&c)) {
    clock_.speed = s->value;
    publish_clock(who);
    log(fmt::format("speed {}", s->value));
    event(fmt::format("speed × {}", s->value));
    return ack(name, fmt::format("speed {}", s->value));
  }
  if (const auto* t = std::get_if<Take>(&c)) {
    if (const auto other = claims_.take(t->person, client.id, who)) {
      return error_message("held",
                           fmt::format("the {} is held by {}", to_string(t->person), other->name));
    }
    send_operator(t->person, "operator");
    log(fmt::format("take {}", to_string(t->person)));
    event(fmt::format("takes over the {}", to_string(t->person)));
    return ack(name, fmt::format("you control the {}", to_string(t->person)));
  }
  if (const auto* r = std::get_if<Release>(&c)) {
    if (!claims_.release(r->person, client.id)) {
      return error_message("not_held",
                           fmt::format("release: you do not hold the {}", to_string(r->person)));
    }
    send_operator(r->person, "script");
    log(fmt::format("release {}", to_string(r->person)));
    event(fmt::format("hands the {} back to the script", to_string(r->person)));
    return ack(name, fmt::format("the {} follows the script", to_string(r->person)));
  }
  if (const auto* m = std::get_if<Move>(&c)) {
    if (!claims_.holds(m->person, client.id)) {
      return error_message("not_held",
                           fmt::format("move: take the {} first", to_string(m->person)));
    }
    const auto& room = world_.room();
    const double margin = room.human_radius + 0.05;
    const double x = std::clamp(m->x, margin, room.width - margin);
    const double y = std::clamp(m->y, margin, room.depth - margin);
    const std::string statement = fmt::format("walk_to {:.2f},{:.2f}", x, y);
    send_operator(m->person, statement);
    log(fmt::format("{} {}", to_string(m->person), statement));
    return ack(name, statement);
  }
  if (const auto* a = std::get_if<Act>(&c)) {
    if (!claims_.holds(a->person, client.id)) {
      return error_message("not_held", fmt::format("act: take the {} first", to_string(a->person)));
    }
    const std::string statement = operator_statement(a->person, a->action);
    send_operator(a->person, statement);
    log(fmt::format("{} {}", to_string(a->person), statement));
    event(fmt::format("{} → {}", to_string(a->person), statement));
    return ack(name, statement);
  }
  if (const auto* p = std::get_if<SetProfile>(&c)) {
    sst_dds::DogProfile out{};
    runtime::copy_bounded(out.id, dog_id_);
    out.anxiety = p->anxiety;
    out.acceptance = p->acceptance;
    out.attachment = p->attachment;
    topics_->profile_writer.write(out);
    const std::string text =
        fmt::format("profile anxiety {:.2f}, acceptance {:.2f}, attachment {:.2f}", p->anxiety,
                    p->acceptance, p->attachment);
    log(text);
    event(text);
    return ack(name, text);
  }
  if (const auto* r = std::get_if<Record>(&c)) {
    std::string text = r->on ? start_recording(who) : stop_recording(who);
    log(fmt::format("record {}: {}", r->on ? "on" : "off", text));
    event(text);
    return ack(name, text);
  }
  return error_message("unknown_command", name);
}

std::string ConsoleComponent::start_recording(const std::string& who) {
  if (recording_)
    return fmt::format("already recording to {}", recording_->file.filename().string());
  std::error_code ec;
  fs::create_directories(recordings_dir_, ec);
  if (ec) {
    return fmt::format("cannot create {}: {}", recordings_dir_.string(), ec.message());
  }
  fs::path file;
  for (int n = static_cast<int>(recordings_.size()) + 1;; ++n) {
    file = recordings_dir_ / fmt::format("movement-{:03d}.rec", n);
    if (!fs::exists(file, ec)) break;
  }
  recording_ = std::make_unique<Recording>(ctx_->participant(), file);
  recording_->started_by = who;
  Recording* r = recording_.get();
  r->thread = std::thread([r] {
    try {
      recording::RecordOptions options;
      options.on_flush = [r](std::uint64_t n) { r->records = n; };
      r->records =
          r->recorder.record(r->file, Clock::now() + std::chrono::hours(24 * 365), options);
    } catch (const std::exception& e) {
      r->error = e.what();
    }
  });
  return fmt::format("recording to {}", file.filename().string());
}

std::string ConsoleComponent::stop_recording(const std::string& /*who*/) {
  if (!recording_) return "not recording";
  recording_->recorder.request_stop();
  if (recording_->thread.joinable()) recording_->thread.join();
  std::string text;
  if (recording_->error.empty()) {
    recordings_.push_back(recording_->file);
    text = fmt::format("recorded {} samples to {} (GET /api/recordings/{})",
                       recording_->records.load(), recording_->file.filename().string(),
                       recording_->file.filename().string());
  } else {
    text = "recording failed: " + recording_->error;
  }
  recording_.reset();
  return text;
}

}  // namespace ethoarena::console
