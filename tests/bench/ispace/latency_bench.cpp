// ispace_latency_bench: latency from a vision packet to the robot command it causes, through the
// real ethoarena-vision-adapter and ethoarena-robot-bridge processes (UDP in, DDS between them,
// serial out on a pseudo-terminal). This process plays the positioning system (UDP sender at 30
// Hz), the dog brain (DogCommand at 20 Hz, a constant room-frame velocity) and the robot (the pty's
// master end).
//
// Each trial holds the robot's observed heading until the bridge's commands are steady, waits a
// random 0..2 cycles, then flips the heading by 90 degrees in one vision packet; the room-frame
// velocity then maps to a different robot-frame command, so the first command that changes is the
// one this packet caused.
//
//   ispace_latency_bench [--trials N] [--rate HZ]   (HZ: cycle rate of adapter and bridge, default
//   20)
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "ethoarena/testing/process.hpp"
#include "ethoarena/ispace_io/robot_link.hpp"
#include "ethoarena/ispace_io/udp.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "ethoarena/wire/packet.hpp"

namespace {

using namespace ethoarena;
using Clock = std::chrono::steady_clock;

struct Options {
  int trials = 100;
  double rate = 20.0;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--trials") o.trials = std::stoi(argv[i + 1]);
    if (flag == "--rate") o.rate = std::stod(argv[i + 1]);
  }
  return o;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(
      std::clamp(p * static_cast<double>(v.size() - 1), 0.0, static_cast<double>(v.size() - 1)));
  return v[i];
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse(argc, argv);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("ethoarena-ispace-latency-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "tags.yaml") << "tags: {10: dog}\n";
  const std::string config =
      std::string("file://") + ETHOARENA_SOURCE_DIR + "/deploy/cyclonedds/loopback.xml";
  const int domain = 149;
  const std::string bin = ETHOARENA_BIN_DIR;

  ispace_io::PtyRobotPort robot(dir / "robot");
  ispace_io::UdpSocket vision(ispace_io::Endpoint{.address = 0x7F000001U, .port = 0});
  std::uint16_t port = 0;
  {
    const ispace_io::UdpSocket probe(ispace_io::Endpoint{.address = 0x7F000001U, .port = 0});
    port = probe.local_endpoint().port;
  }
  const ispace_io::Endpoint adapter_at{.address = 0x7F000001U, .port = port};
  const std::vector<std::string> common{"--domain",     std::to_string(domain),
                                        "--dds-config", config,
                                        "--rate",       fmt::format("{}", options.rate)};
  auto with = [&](std::vector<std::string> args) {
    args.insert(args.end(), common.begin(), common.end());
    return args;
  };
  ethoarena::testing::Process adapter(
      bin + "/ethoarena-vision-adapter",
      with({"--listen", adapter_at.str(), "--map", (dir / "tags.yaml").string()}),
      dir / "adapter.log");
  ethoarena::testing::Process bridge(
      bin + "/ethoarena-robot-bridge",
      with({"--serial", (dir / "robot").string(), "--param", "command_timeout=2", "--param",
            "vision_timeout=1"}),
      dir / "bridge.log");

  runtime::Participant participant(runtime::DomainOptions{.domain_id = domain, .config = config});
  runtime::Topic<sst_dds::DogCommand> topic(participant, sst_dds::topics::dog_command);
  runtime::Writer<sst_dds::DogCommand> dog(topic);
  sst_dds::DogCommand intent{};
  runtime::copy_bounded(intent.id, "dog");
  intent.vx = 0.3;  // room frame: towards +x

  double heading = 0.0;
  std::uint64_t vision_seq = 0;
  auto next_vision = Clock::now();
  auto next_dog = Clock::now();
  std::vector<wire::RobotCommand> commands;
  std::optional<wire::RobotCommand> previous;
  int steady = 0;
  std::optional<Clock::time_point> flipped_at;
  std::optional<Clock::time_point> flip_at;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> phase(0.0, 1.0);
  std::vector<double> latencies_ms;
  const auto deadline = Clock::now() + std::chrono::seconds(30 + options.trials * 2);
  const auto motion_of = [](const wire::RobotCommand& c) {
    return std::get<wire::BaseVelocity>(c.motion);
  };

  while (static_cast<int>(latencies_ms.size()) < options.trials && Clock::now() < deadline) {
    const auto now = Clock::now();
    if (now >= next_dog) {
      dog.write(intent);
      next_dog = now + std::chrono::milliseconds(50);
    }
    bool flip = false;
    if (!flipped_at && !flip_at && steady >= 6) {
      // A random phase against both cycles: flipping right after a command would always hit the
      // same point of the bridge's cycle.
      flip_at = now + std::chrono::microseconds(
                          static_cast<std::int64_t>(phase(random) * 2e6 / options.rate));
    }
    if (flip_at && now >= *flip_at) {
      heading = heading == 0.0 ? std::numbers::pi / 2 : 0.0;
      flip = true;
      flip_at.reset();
    }
    if (now >= next_vision || flip) {
      const wire::VisionFrame frame{
          .seq = ++vision_seq,
          .capture_time_us =
              static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                             std::chrono::system_clock::now().time_since_epoch())
                                             .count()),
          .objects = {
              {.id = 10, .pose = {.x = 1.0, .y = 1.0, .heading = heading}, .confidence = 1.0F}}};
      (void)vision.send_to(wire::encode(frame), adapter_at);
      if (flip) {
        flipped_at = Clock::now();
        steady = 0;
      }
      next_vision = now + std::chrono::microseconds(33'333);
    }
    (void)ispace_io::wait_readable(
        robot.fd(), std::min({next_dog, next_vision, flip_at.value_or(next_vision)}));
    commands.clear();
    robot.poll(commands);
    const auto arrived = Clock::now();
    for (const wire::RobotCommand& c : commands) {
      if (c.stop || !std::holds_alternative<wire::BaseVelocity>(c.motion)) continue;
      const bool same = previous && std::abs(motion_of(c).vx - motion_of(*previous).vx) < 1e-9 &&
                        std::abs(motion_of(c).vy - motion_of(*previous).vy) < 1e-9 &&
                        std::abs(motion_of(c).omega - motion_of(*previous).omega) < 1e-9;
      if (flipped_at && !same) {
        latencies_ms.push_back(
            std::chrono::duration<double, std::milli>(arrived - *flipped_at).count());
        flipped_at.reset();
      }
      steady = same ? steady + 1 : 0;
      previous = c;
    }
  }
  adapter.stop();
  bridge.stop();
  std::filesystem::remove_all(dir);
  if (latencies_ms.empty()) {
    fmt::print(stderr, "no trial completed\n{}\n{}\n", adapter.output(), bridge.output());
    return 1;
  }
  fmt::print(
      "vision packet -> robot command, adapter and bridge at {} Hz, {} trials: median {:.2f} ms, "
      "p99 {:.2f} ms, min {:.2f} ms, max {:.2f} ms\n",
      options.rate, latencies_ms.size(), percentile(latencies_ms, 0.5),
      percentile(latencies_ms, 0.99), percentile(latencies_ms, 0.0), percentile(latencies_ms, 1.0));
  return 0;
}
