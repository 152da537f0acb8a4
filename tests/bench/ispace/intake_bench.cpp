// Vision adapter throughput: decode + newest-only selection per packet (core), and the same behind
// a real loopback UDP socket (send + drain + decode, all on one thread, so the figure is a lower
// bound for the adapter alone).
#include <benchmark/benchmark.h>

#include "ethoarena/wire/packet.hpp"
#include "ethoarena/wire/serial_framer.hpp"
#include "ethoarena/wire/vision_intake.hpp"
#ifdef ETHOARENA_HAVE_ISPACE_IO
#include "ethoarena/ispace_io/udp.hpp"
#endif

namespace {

using namespace ethoarena;

wire::TagMap tag_map() {
  return wire::TagMap({{1, "owner"}, {2, "stranger"}, {3, "toy"}, {10, "dog"}});
}

std::vector<std::byte> packet(std::uint64_t seq) {
  wire::VisionFrame frame{.seq = seq, .capture_time_us = seq, .objects = {}};
  for (std::uint32_t id : {1U, 2U, 3U, 10U}) {
    frame.objects.push_back(
        {.id = id, .pose = {.x = 1.0 * id, .y = 2.0, .heading = 0.3}, .confidence = 0.9F});
  }
  return wire::encode(frame);
}

void BM_VisionIntakeBatch(benchmark::State& state) {
  const auto batch_size = static_cast<std::uint64_t>(state.range(0));
  wire::VisionIntake intake(tag_map());
  std::vector<std::vector<std::byte>> batch;
  std::uint64_t seq = 0;
  for (auto _ : state) {
    state.PauseTiming();
    batch.clear();
    for (std::uint64_t i = 0; i < batch_size; ++i)
      batch.push_back(packet(++seq));
    state.ResumeTiming();
    auto result = intake.process(batch, 0);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * batch_size));
}
BENCHMARK(BM_VisionIntakeBatch)->Arg(1)->Arg(10)->Arg(1000);

void BM_RobotStatusFrameDecode(benchmark::State& state) {
  const auto frame = wire::encode_frame(
      wire::encode(wire::RobotStatus{.seq = 1, .online = true, .battery = 0.5F}));
  wire::FrameDecoder decoder;
  for (auto _ : state) {
    decoder.feed(frame);
    auto payload = decoder.next();
    auto status = wire::decode_robot_status(*payload);
    benchmark::DoNotOptimize(status);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_RobotStatusFrameDecode);

#ifdef ETHOARENA_HAVE_ISPACE_IO
void BM_UdpSendDrainIntake(benchmark::State& state) {
  const auto batch_size = static_cast<std::uint64_t>(state.range(0));
  const ispace_io::Endpoint loopback{.address = 0x7F000001U, .port = 0};
  ispace_io::UdpSocket receiver(loopback);
  ispace_io::UdpSocket sender(loopback);
  const auto to = receiver.local_endpoint();
  // The same batch every iteration: resync_packets 1 accepts it as a restarted sender each time.
  wire::VisionIntake intake(tag_map(), {.max_age_us = 0, .resync_packets = 1});
  std::vector<std::vector<std::byte>> datagrams;
  std::vector<std::vector<std::byte>> queue;
  for (std::uint64_t i = 0; i < batch_size; ++i)
    datagrams.push_back(packet(i + 1));
  std::uint64_t kernel_drops = 0;
  for (auto _ : state) {
    for (const auto& d : datagrams)
      (void)sender.send_to(d, to);
    queue.clear();
    kernel_drops += receiver.drain(queue, wire::kMaxPacketSize).kernel_drops;
    auto result = intake.process(queue, 0);
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * batch_size));
  state.counters["kernel_drops"] = static_cast<double>(kernel_drops);
}
BENCHMARK(BM_UdpSendDrainIntake)->Arg(1)->Arg(100);
#endif

}  // namespace
