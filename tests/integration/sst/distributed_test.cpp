#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <thread>

#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/launch/launcher.hpp"
#include "ethoarena/render/jpeg.hpp"
#include "ethoarena/render/png.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "ethoarena/testing/process.hpp"
#include "ethoarena/testing/pty.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

bool has_colour_variety(const render::Image& image) {
  std::set<int> colours;
  for (int y = 0; y < image.height; y += 4) {
    for (int x = 0; x < image.width; x += 4) {
      const auto p = image.at(x, y);
      colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
    }
  }
  return colours.size() > 15;
}

// The acceptance test of the distributed run: same seed, same report.json, byte for byte.
TEST(DistributedSst, LockstepRunGivesTheInProcessReport) {
  const fs::path dir = fresh_dir("lockstep");
  auto options = standard_options(50, dir / "distributed");
  options.scene.seed = 3;
  options.frame_rate = 0.05;  // a frame every 20 simulated seconds
  const std::string expected = in_process_report(options, dir / "inprocess");
  // The scripted devices' intents (keep-all): with horizons (docs/runtime.md, "Horizons") they
  // answer when an action is due or a horizon of at most 10 simulated seconds ends, not each of
  // the 8402 ticks.
  const auto p = test_participant(50);
  const runtime::Topic<sst_dds::DeviceIntent> intent_topic(p, sst_dds::topics::device_intent);
  const runtime::Reader<sst_dds::DeviceIntent> intents(intent_topic);
  const auto result = cli::run_distributed_sst(options);
  ASSERT_EQ(result.exit_code, 0) << (result.failures.empty() ? "" : result.failures.front())
                                 << "; logs in " << (dir / "distributed" / "logs");
  EXPECT_TRUE(result.failures.empty());
  EXPECT_EQ(read_file(dir / "distributed" / "report.json"), expected);
  std::map<std::string, int> intents_from;
  for (auto got = intents.take(64); !got.empty(); got = intents.take(64)) {
    for (const auto& s : got) {
      if (s.valid()) ++intents_from[std::string(sst_dds::view(s->id))];
    }
  }
  for (const char* device : {"owner", "stranger"}) {
    EXPECT_GT(intents_from[device], 0) << device;     // the reader heard the run
    EXPECT_LT(intents_from[device], 1000) << device;  // an intent per tick would be 8402
  }
  for (const char* f : {"report.txt", "timeline.csv", "plan_view.svg", "states.svg"}) {
    EXPECT_EQ(read_file(dir / "distributed" / f), read_file(dir / "inprocess" / f)) << f;
  }
  // Plus the frames: 840 s at 0.05 Hz → 43 frames (first and last included), none blank.
  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(dir / "distributed" / "frames")) {
    if (e.path().extension() != ".png") continue;  // index.csv
    ++frames;
    if (frames == 1) {
      EXPECT_TRUE(has_colour_variety(render::read_png(e.path())));
    }
  }
  EXPECT_GE(frames, 40U);
  EXPECT_TRUE(fs::exists(dir / "distributed" / "logs" / "arena.log"));
  // Every frame is stamped (PNG tEXt) with its simulated time and episode, and index.csv maps each
  // frame file to the same (docs/sst.md, "Frames"); times never go back, episodes follow the
  // scenario.
  std::ifstream index(dir / "distributed" / "frames" / "index.csv");
  std::string line;
  ASSERT_TRUE(std::getline(index, line));
  EXPECT_EQ(line, "frame,file,step,time_s,episode");
  std::size_t rows = 0;
  double last_time = -1;
  while (std::getline(index, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');)
      cells.push_back(c);
    ASSERT_EQ(cells.size(), 5U) << line;
    const double t = std::stod(cells[3]);
    EXPECT_GE(t, last_time) << line;  // the final frame may repeat the last time
    last_time = t;
    // 120 s episodes in standard.scenario.
    EXPECT_EQ(std::stoi(cells[4]), std::min(7, static_cast<int>(t / 120.0 + 1e-9) + 1)) << line;
    if (rows++ % 10 == 0) {
      const std::string png = read_file(dir / "distributed" / "frames" / cells[1]);
      std::map<std::string, std::string> text;
      for (const auto& [k, v] : render::read_png_text(
               std::span(reinterpret_cast<const std::uint8_t*>(png.data()), png.size())))
        text[k] = v;
      EXPECT_EQ(text["ethoarena:time_s"], cells[3]) << cells[1];
      EXPECT_EQ(text["ethoarena:episode"], cells[4]) << cells[1];
      EXPECT_EQ(text["ethoarena:frame"], cells[0]) << cells[1];
    }
  }
  EXPECT_EQ(rows, frames);
}

// Waits for a sample satisfying `pred` on `reader`.
template <class T, class Pred>
bool wait_for(const runtime::Reader<T>& reader, Pred pred, std::chrono::seconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    for (const auto& s : reader.take(64)) {
      if (s.valid() && pred(s.data())) return true;
    }
    (void)reader.wait_for_data(deadline - Clock::now());
  }
  return false;
}

// Supervises until `name` has exited (the launcher records the failure on the way).
std::optional<launch::ComponentExit> wait_exit(launch::Launcher& launcher, const std::string& name,
                                               std::chrono::seconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    for (const auto& e : launcher.supervise(
             std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()))) {
      if (e.name == name) return e;
    }
  }
  return std::nullopt;
}

runtime::Topic<sst_dds::DevicePose> pose_topic(const runtime::Participant& p) {
  return {p, sst_dds::topics::pose};
}

bool is_dog(const sst_dds::DevicePose& p) {
  return sst_dds::view(p.id) == "dog";
}

TEST(DistributedSst, KilledDogBrainStopsTheDogAndARestartResumes) {
  const fs::path dir = fresh_dir("kill_brain");
  auto options = standard_options(51, dir / "out");
  options.frames = false;
  options.realtime = true;  // wall-clock pace, so there is time to look
  const auto participant = test_participant(51);
  const auto topic = pose_topic(participant);
  const runtime::Reader<sst_dds::DevicePose> poses(topic);
  cli::SstLaunch launch(options);
  launch.start();
  // The dog moves under the brain's commands.
  ASSERT_TRUE(wait_for(
      poses, [](const auto& p) { return is_dog(p) && std::hypot(p.vx, p.vy) > 0.05; }, 20s));
  launch::Launcher& launcher = launch.launcher();
  ASSERT_TRUE(launcher.kill("dog_brain", SIGKILL));
  // The launcher reports the failure and, the brain not being required, carries on.
  const auto exit = wait_exit(launcher, "dog_brain", 5s);
  ASSERT_TRUE(exit.has_value());
  EXPECT_FALSE(exit->ok);
  ASSERT_EQ(launcher.failures().size(), 1U);
  EXPECT_NE(launcher.failures().front().find("component 'dog_brain' killed by signal 9"),
            std::string::npos)
      << launcher.failures().front();
  EXPECT_FALSE(launcher.outcome().has_value());
  // No stale commands: within the command timeout (+ a step) the dog is still …
  ASSERT_TRUE(wait_for(
      poses, [](const auto& p) { return is_dog(p) && std::hypot(p.vx, p.vy) < 1e-3; }, 5s));
  // … and stays still.
  const auto quiet_until = Clock::now() + 1s;
  bool moved = false;
  while (Clock::now() < quiet_until) {
    for (const auto& s : poses.take(64)) {
      if (s.valid() && is_dog(s.data()) && std::hypot(s->vx, s->vy) > 1e-3) moved = true;
    }
    (void)poses.wait_for_data(quiet_until - Clock::now());
  }
  EXPECT_FALSE(moved);
  // Restarting the brain resumes the dog.
  launcher.start_component("dog_brain");
  EXPECT_TRUE(wait_for(
      poses, [](const auto& p) { return is_dog(p) && std::hypot(p.vx, p.vy) > 0.05; }, 20s));
  EXPECT_TRUE(launcher.running("arena"));
  EXPECT_TRUE(launcher.running("dog_brain"));
  EXPECT_FALSE(launcher.outcome().has_value());
  const std::string arena_log = read_file(launch.log_dir() / "arena.log");
  EXPECT_NE(arena_log.find("the dog is stopped"), std::string::npos);
  EXPECT_NE(arena_log.find("dog brain is back"), std::string::npos);
  launcher.stop();
  EXPECT_TRUE(launcher.running().empty());
}

TEST(DistributedSst, KilledCyberdeviceIsReportedAndTheRunCarriesOn) {
  const fs::path dir = fresh_dir("kill_device");
  auto options = standard_options(52, dir / "out");
  options.frames = false;
  const auto participant = test_participant(52);
  const auto topic = pose_topic(participant);
  const runtime::Reader<sst_dds::DevicePose> poses(topic);
  cli::SstLaunch launch(options);
  launch.start();
  ASSERT_TRUE(wait_for(
      poses, [](const auto& p) { return is_dog(p) && p.time > 60.0; }, 60s));
  ASSERT_TRUE(launch.launcher().kill("stranger", SIGKILL));
  const auto result = launch.wait(std::chrono::seconds(120));
  // Reported, and the rest finished the test: the observer wrote its report.
  ASSERT_EQ(result.failures.size(), 1U);
  EXPECT_NE(result.failures.front().find("component 'stranger' killed by signal 9"),
            std::string::npos)
      << result.failures.front();
  EXPECT_EQ(result.exit_code, exit_code::kFailure);
  EXPECT_TRUE(result.report);
  EXPECT_TRUE(fs::exists(dir / "out" / "report.json"));
  EXPECT_NE(read_file(dir / "out" / "logs" / "launch.log")
                .find("'stranger' failed but is not required: continuing"),
            std::string::npos);
  EXPECT_NE(read_file(dir / "out" / "logs" / "arena.log").find("device 'stranger' is not running"),
            std::string::npos);
}

// On a terminal a real-time run says where it is (episode, simulated time, time left) on one line
// rewritten in place, and ends with its report (domain 173; a 4-second scenario).
TEST(DistributedSst, RealTimeRunShowsItsProgressOnATerminal) {
  const TempDir dir;
  std::ofstream(dir.path() / "tiny.scenario") << "duration 4\nepisode 1 0 dog + owner\n"
                                                 "0 owner appear owner_chair\n"
                                                 "0 owner sit owner_chair\n";
  Pty pty;
  Process run({Bin("ethoarena"), "sst", "run", "--realtime", "--domain", "173", "--frame-rate", "0",
               "--scenario", (dir.path() / "tiny.scenario").string(), "--out",
               (dir.path() / "out").string()},
              {}, dir.path(), "sst_run", pty.slave_path());
  const std::regex line(R"(sst: episode 1 \(dog \+ owner\), ([0-9]+) s of 4 s simulated, about ([0-9]+) s left +\r)");
  const auto updates = [&line](const std::string& text) {
    return std::distance(std::sregex_iterator(text.begin(), text.end(), line),
                         std::sregex_iterator());
  };
  EXPECT_TRUE(pty.read_until([&](const std::string& t) { return updates(t) >= 2; }, 60s))
      << pty.text();
  const auto st = run.wait(60s);
  ASSERT_TRUE(st);
  EXPECT_EQ(st->code, 0) << pty.text();
  (void)pty.read_until([](const std::string&) { return false; }, 500ms);  // the rest, to its end
  // The seconds count up, and the time left down with them.
  const std::string text = pty.text();
  std::vector<int> done, left;
  for (std::sregex_iterator it(text.begin(), text.end(), line), end; it != end; ++it) {
    done.push_back(std::stoi((*it)[1]));
    left.push_back(std::stoi((*it)[2]));
  }
  ASSERT_GE(done.size(), 2U) << text;
  EXPECT_TRUE(std::is_sorted(done.begin(), done.end())) << text;
  EXPECT_LT(done.front(), done.back()) << text;
  for (std::size_t i = 0; i < done.size(); ++i)
    EXPECT_EQ(done[i] + left[i], 4) << text;
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "report.json"));
}

// Ctrl-C on `ethoarena sst run --realtime`: every component is stopped, none outlives the CLI, and
// the exit code says it was interrupted (128 + SIGINT).
TEST(DistributedSst, InterruptedRunStopsEveryComponent) {
  const TempDir dir;
  Process run({Bin("ethoarena"), "-v", "sst", "run", "--realtime", "--domain", "85", "--frame-rate",
               "0", "--out", (dir.path() / "out").string()},
              {}, dir.path(), "sst_run");
  const auto deadline = Clock::now() + 60s;
  while (run.err().find("'arena' is alive") == std::string::npos && Clock::now() < deadline &&
         run.running()) {
    std::this_thread::sleep_for(20ms);  // polling the CLI's log file: there is no event to wait on
  }
  ASSERT_NE(run.err().find("'arena' is alive"), std::string::npos) << run.err();
  run.signal(SIGINT);
  const auto st = run.wait(30s);
  ASSERT_TRUE(st) << run.err();
  EXPECT_TRUE(st->exited);
  EXPECT_EQ(st->code, 128 + SIGINT) << run.err();
  const std::string err = run.err();
  EXPECT_NE(err.find("launch: Interrupt received: stopping all components"), std::string::npos)
      << err;
  EXPECT_NE(err.find("stopped by Interrupt before the end: no report"), std::string::npos) << err;
  // Every started component is gone (its pid no longer exists), and none was SIGKILLed.
  const std::regex started(R"(launch: started '([a-z_]+)' \(pid ([0-9]+)\))");
  std::set<std::string> names;
  for (std::sregex_iterator it(err.begin(), err.end(), started), end; it != end; ++it) {
    names.insert((*it)[1]);
    EXPECT_NE(::kill(static_cast<pid_t>(std::stoi((*it)[2])), 0), 0) << (*it)[1] << " still runs";
    EXPECT_NE(err.find("launch: '" + std::string((*it)[1]) + "' stopped (exited with code 0)"),
              std::string::npos)
        << (*it)[1];
  }
  EXPECT_EQ(names.size(), 6U) << err;
  EXPECT_EQ(err.find("SIGKILL"), std::string::npos) << err;
  // No report, but the logs of the interrupted run, visible; nothing hidden is left.
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "report.json"));
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "logs" / "launch.log"));
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
}

// A component that fails at start fails the run with its own error line and the in-process exit
// code: the dog brain's parse error of a bad model (file:line), exit 65, not "heartbeat lost".
TEST(DistributedSst, ComponentFailingAtStartFailsTheRunWithItsOwnError) {
  const TempDir dir;
  const std::string model = std::string(ETHOARENA_SOURCE_DIR) + "/tests/data/sst/bad/dog.model";
  Process inprocess({Bin("ethoarena"), "sst", "run", "--inprocess", "--model", model, "--out",
                     (dir.path() / "in").string()},
                    {}, dir.path(), "sst_inprocess");
  const auto in_st = inprocess.wait(60s);
  ASSERT_TRUE(in_st);
  // -q: only results and errors, and this is an error.
  Process run({Bin("ethoarena"), "-q", "sst", "run", "--domain", "231", "--frame-rate", "0",
               "--model", model, "--out", (dir.path() / "out").string()},
              {}, dir.path(), "sst_bad_model");
  const auto st = run.wait(90s);
  ASSERT_TRUE(st) << run.err();
  EXPECT_TRUE(st->exited);
  EXPECT_EQ(st->code, 65) << run.err();
  EXPECT_EQ(st->code, in_st->code);
  const std::string err = run.err();
  EXPECT_NE(err.find("'dog_brain' failed at start: [dog_brain] error: " + model + ":3"),
            std::string::npos)
      << err;
  EXPECT_NE(err.find("unknown statement 'stat'"), std::string::npos) << err;
  EXPECT_EQ(err.find("heartbeat lost"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "report.json"));
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "logs" / "dog_brain.log"));
  for (const auto& e : fs::directory_iterator(dir.path()))
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
}

TEST(DistributedSst, LateJoinerGetsEveryDeviceAtOnce) {
  const fs::path dir = fresh_dir("late_joiner");
  auto options = standard_options(53, dir / "out");
  options.frames = false;
  options.realtime = true;
  cli::SstLaunch launch(options);
  launch.start();
  {
    const auto early = test_participant(53);
    const auto topic = pose_topic(early);
    const runtime::Reader<sst_dds::DevicePose> poses(topic);
    ASSERT_TRUE(wait_for(
        poses, [](const auto& p) { return is_dog(p) && p.time > 2.0; }, 30s));
  }
  // A new participant, as a console started now would be.
  const auto late = test_participant(53);
  const auto topic = pose_topic(late);
  const auto joined = Clock::now();
  const runtime::Reader<sst_dds::DevicePose> poses(topic);
  std::set<std::string> ids;
  while (ids.size() < 4 && Clock::now() < joined + 5s) {
    for (const auto& s : poses.take(64)) {
      if (s.valid()) ids.insert(std::string(sst_dds::view(s->id)));
    }
    if (ids.size() < 4) (void)poses.wait_for_data(joined + 5s - Clock::now());
  }
  EXPECT_EQ(ids, (std::set<std::string>{"dog", "owner", "stranger", "toy"}));
  // Transient-local history arrives with discovery, well before the next 10 Hz publication round
  // would have filled all four.
  EXPECT_LT(Clock::now() - joined, 3s);
  const runtime::Topic<sst_dds::DeviceState> state_topic(late, sst_dds::topics::device_state);
  const runtime::Reader<sst_dds::DeviceState> states(state_topic);
  std::set<std::string> devices;
  const auto until = Clock::now() + 5s;
  while (devices.size() < 3 && Clock::now() < until) {
    for (const auto& s : states.take(16)) {
      if (s.valid()) devices.insert(std::string(sst_dds::view(s->id)));
    }
    if (devices.size() < 3) (void)states.wait_for_data(until - Clock::now());
  }
  EXPECT_EQ(devices, (std::set<std::string>{"owner", "stranger", "toy"}));
  launch.launcher().stop();
}

// A device without a script (the toy) does not subscribe to world updates, so a run sends it none;
// its first operator command subscribes it, and the command goes out dated with the World's time
// from the update it then gets (the arena's latched one). Domain 221.
TEST(DistributedSst, ToyDeviceFollowsTheWorldOnlyFromItsFirstOperatorCommand) {
  const fs::path dir = fresh_dir("toy_device");
  fs::create_directories(dir);
  const auto p = test_participant(221);
  const runtime::Topic<sst_dds::WorldUpdate> world_topic(p, sst_dds::topics::world);
  const runtime::Writer<sst_dds::WorldUpdate> world(world_topic);
  const runtime::Topic<sst_dds::OperatorCommand> op_topic(p, sst_dds::topics::operator_command);
  const runtime::Writer<sst_dds::OperatorCommand> op(op_topic);
  const runtime::Topic<sst_dds::DeviceIntent> intent_topic(p, sst_dds::topics::device_intent);
  const runtime::Reader<sst_dds::DeviceIntent> intents(intent_topic);
  const runtime::Topic<sst_dds::DeviceState> state_topic(p, sst_dds::topics::device_state);
  const runtime::Reader<sst_dds::DeviceState> states(state_topic);
  sst_dds::WorldUpdate u{};
  u.phase = ethoarena_sst_PHASE_DECISION;
  u.has_decision = true;
  u.decision.time = 12.5;
  u.decision.step = 125;
  world.write(u);
  Process toy({Bin("ethoarena-cyberdevice"), "--role", "toy", "--id", "toy", "--domain", "221"}, {},
              dir, "toy");
  // Up and discovered: its state came and its operator reader matched (its endpoints are
  // announced together, a world reader among them if it had one).
  ASSERT_TRUE(wait_for(
      states, [](const auto& s) { return sst_dds::view(s.id) == "toy"; }, 20s))
      << toy.err();
  const auto deadline = Clock::now() + 10s;
  while (op.matched() < 1 && Clock::now() < deadline)
    (void)states.wait_for_data(50ms);
  ASSERT_EQ(op.matched(), 1);
  EXPECT_EQ(world.matched(), 0) << "the toy subscribed to world updates without a command";
  sst_dds::OperatorCommand c{};
  runtime::copy_bounded(c.id, "toy");
  c.seq = 1;
  runtime::copy_bounded(c.command, "walk_to 1.0,1.0");
  op.write(c);
  std::optional<double> dated;
  const auto until = Clock::now() + 10s;
  while (!dated && Clock::now() < until) {
    for (const auto& s : intents.take(16)) {
      if (s.valid() && sst_dds::view(s->id) == "toy" && s->actions._length == 1)
        dated = s->actions._buffer[0].time;
    }
    if (!dated) (void)intents.wait_for_data(100ms);
  }
  ASSERT_TRUE(dated) << toy.err();
  EXPECT_DOUBLE_EQ(*dated, 12.5);  // the World's time in the update it got after the command
  EXPECT_EQ(world.matched(), 1);
}

TEST(DistributedSst, FramesArriveOnTheFrameTopicAsJpeg) {
  const fs::path dir = fresh_dir("frames");
  auto options = standard_options(54, dir / "out");
  options.frames = false;
  options.realtime = true;
  options.frame_rate = 5.0;
  const auto participant = test_participant(54);
  const runtime::Topic<sst_dds::Frame> topic(participant, sst_dds::topics::frame);
  const runtime::Reader<sst_dds::Frame> frames(topic);
  cli::SstLaunch launch(options);
  launch.start();
  ASSERT_TRUE(frames.wait_for_data(30s));
  const auto deadline = Clock::now() + 10s;
  bool checked = false;
  std::vector<double> latency_ms;
  while ((!checked || latency_ms.size() < 20) && Clock::now() < deadline) {
    for (const auto& s : frames.take(4)) {
      if (!s.valid()) continue;
      const auto now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                              std::chrono::system_clock::now().time_since_epoch())
                              .count();
      latency_ms.push_back(static_cast<double>(now_ns - s->rendered_ns) / 1e6);
      if (checked) continue;
      EXPECT_EQ(std::string(sst_dds::view(s->encoding)), "jpeg");
      const render::Image image = render::decode_jpeg({s->data._buffer, s->data._length});
      EXPECT_EQ(image.width, 640);
      EXPECT_EQ(image.height, 480);
      EXPECT_TRUE(has_colour_variety(image));
      checked = true;
    }
    (void)frames.wait_for_data(deadline - Clock::now());
  }
  EXPECT_TRUE(checked);
  if (!latency_ms.empty()) {
    std::sort(latency_ms.begin(), latency_ms.end());
    std::printf(
        "frame topic latency (encoded -> taken, %zu frames, ~25 KB JPEG): median %.2f ms, max %.2f "
        "ms\n",
        latency_ms.size(), latency_ms[latency_ms.size() / 2], latency_ms.back());
  }
  launch.launcher().stop();
}

}  // namespace
}  // namespace ethoarena::testing
