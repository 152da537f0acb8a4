// ispace_flood_bench: what the real ethoarena-vision-adapter process sustains. Sends vision packets
// (4 tagged objects each) as fast as one sender can, or at --pps, for --seconds, then reads the
// adapter's counters (VisionStats on DDS): packets it received and decoded per second, and how many
// the kernel dropped because the adapter did not drain its socket in time.
//
//   ispace_flood_bench [--seconds S] [--pps N] [--rate HZ]
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>

#include "ethoarena/testing/process.hpp"
#include "ethoarena/ispace_dds/topics.hpp"
#include "ethoarena/ispace_io/udp.hpp"
#include "ethoarena/runtime/participant.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/wire/packet.hpp"
#include "wait_until.hpp"

int main(int argc, char** argv) {
  using namespace ethoarena;
  using Clock = std::chrono::steady_clock;
  double seconds = 3.0;
  double pps = 0.0;  // 0 = as fast as possible
  double rate = 20.0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--seconds") seconds = std::stod(argv[i + 1]);
    if (flag == "--pps") pps = std::stod(argv[i + 1]);
    if (flag == "--rate") rate = std::stod(argv[i + 1]);
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("ethoarena-ispace-flood-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string config =
      std::string("file://") + ETHOARENA_SOURCE_DIR + "/deploy/cyclonedds/loopback.xml";
  const int domain = 148;
  std::uint16_t port = 0;
  {
    const ispace_io::UdpSocket probe(ispace_io::Endpoint{.address = 0x7F000001U, .port = 0});
    port = probe.local_endpoint().port;
  }
  const ispace_io::Endpoint to{.address = 0x7F000001U, .port = port};
  runtime::Participant participant(runtime::DomainOptions{.domain_id = domain, .config = config});
  runtime::Topic<ispace_dds::VisionStats> topic(
      participant, ispace_dds::topics::vision_stats);
  runtime::Reader<ispace_dds::VisionStats> reader(topic);
  ethoarena::testing::Process adapter(
      std::string(ETHOARENA_BIN_DIR) + "/ethoarena-vision-adapter",
      {"--listen", to.str(), "--map", "{tags: {1: owner, 2: stranger, 3: toy, 10: dog}}",
       "--domain", std::to_string(domain), "--dds-config", config, "--rate",
       fmt::format("{}", rate), "--param", "stats_period=0.1"},
      dir / "adapter.log");
  std::optional<ispace_dds::VisionStats> stats;
  const auto poll = [&] {
    for (const auto& s : reader.take()) {
      if (s.valid()) stats = s.data();
    }
  };
  if (!ispace_io::testing::wait_until(
          [&] {
            poll();
            return stats.has_value();
          },
          {}, std::chrono::seconds(15))) {
    fmt::print(stderr, "adapter did not come up\n{}\n", adapter.output());
    return 1;
  }
  ispace_io::UdpSocket sender(ispace_io::Endpoint{.address = 0x7F000001U, .port = 0});
  std::uint64_t sent = 0;
  const auto start = Clock::now();
  const auto end =
      start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  while (Clock::now() < end) {
    wire::VisionFrame frame{.seq = sent + 1, .capture_time_us = sent + 1, .objects = {}};
    for (std::uint32_t id : {1U, 2U, 3U, 10U}) {
      frame.objects.push_back(
          {.id = id, .pose = {.x = 1.0, .y = 2.0, .heading = 0.3}, .confidence = 0.9F});
    }
    if (sender.send_to(wire::encode(frame), to)) ++sent;
    if (pps > 0.0) {
      const auto due = start + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(static_cast<double>(sent) / pps));
      std::this_thread::sleep_until(due);  // pacing a load generator, not synchronisation
    }
  }
  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  (void)ispace_io::testing::wait_until(
      [&] {
        poll();
        return stats->received + stats->kernel_drops >= sent;
      },
      {}, std::chrono::seconds(5));
  adapter.stop();
  std::filesystem::remove_all(dir);
  fmt::print(
      "adapter at {} Hz: sent {} packets in {:.2f} s ({:.0f}/s); adapter received {} ({:.0f}/s), "
      "published {}, kernel drops {}, malformed {}\n",
      rate, sent, elapsed, static_cast<double>(sent) / elapsed, stats->received,
      static_cast<double>(stats->received) / elapsed, stats->published, stats->kernel_drops,
      stats->malformed);
  return 0;
}
