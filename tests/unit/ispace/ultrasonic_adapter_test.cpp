// UltrasonicAdapterPart (ethoarena-ultrasonic-adapter) driven in the test's process in its
// real-time mode: real loopback UDP senders (the beacons, a sender outside the allow list, a
// flood of junk), DDS out on a loopback domain of its own (152). References: the packet layout
// (core/wire), the true tag position the simulated beacons measured.
#include <gtest/gtest.h>

#include "ethoarena/homecare/scene_file.hpp"
#include "ethoarena/homecare/ultrasonic.hpp"
#include "ethoarena/homecare_parts/ultrasonic_adapter_part.hpp"
#include "ethoarena/ispace_io/udp.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/wire/packet.hpp"
#include "test_context.hpp"

namespace ethoarena::homecare_parts {
namespace {

using ispace_io::Endpoint;
using ispace_io::UdpSocket;
using namespace std::chrono_literals;
constexpr std::uint32_t kLocalhost = 0x7F000001U;

TEST(UltrasonicAdapterOnUdp, CountsAndDropsBadAndFloodingDatagramsAndStillFixesTheTag) {
  const auto scene_file =
      std::filesystem::path(ETHOARENA_SOURCE_DIR) / "scenes" / "homecare" / "apartment.home";
  Endpoint listen;
  {
    const UdpSocket probe(Endpoint{.address = kLocalhost, .port = 0});
    listen = probe.local_endpoint();
  }
  ispace_test::TestContext ctx(152, "ultrasonic_adapter");
  UltrasonicAdapterPart adapter;
  ctx.declare(adapter);
  auto& p = ctx.mutable_params();
  p.set("scene", scene_file.string());
  p.set("listen", listen.str());
  p.set("allow", "127.0.0.1/32");
  p.set("max_datagrams", "64");
  adapter.on_configure(ctx);
  const runtime::Topic<homecare_dds::TagFix> fixes_topic(ctx.participant(),
                                                         homecare_dds::topics::fix);
  const runtime::Reader<homecare_dds::TagFix> fixes(fixes_topic);

  // Noise-free beacons measuring a standing resident in the middle of the first room.
  const homecare::Scene scene = homecare::load_scene(scene_file);
  const homecare::Vec2 centre = scene.apartment.rooms.front().parts.front().centre();
  const homecare::Vec3 truth{centre.x(), centre.y(), 1.42};
  homecare::UltrasonicSimulator sonar(scene.apartment, {.sigma_m = 0, .dropout = 0, .outlier = 0},
                                      1);

  UdpSocket beacons(Endpoint{.address = kLocalhost, .port = 0});
  UdpSocket outsider(Endpoint{.address = 0x7F000002U, .port = 0});  // not on the allow list
  const std::vector<std::byte> junk(32, std::byte{0x42});
  for (int i = 0; i < 200; ++i)
    ASSERT_TRUE(beacons.send_to(junk, listen));  // a flood
  const auto good = wire::encode(homecare::to_wire(sonar.measure(truth, 0.1)));
  ASSERT_TRUE(beacons.send_to(std::span(good).first(10), listen));     // truncated
  ASSERT_TRUE(beacons.send_to(std::vector<std::byte>(5000), listen));  // oversized
  ASSERT_TRUE(
      outsider.send_to(wire::encode(homecare::to_wire(sonar.measure(truth, 0.15))), listen));
  ASSERT_TRUE(beacons.send_to(good, listen));
  ASSERT_TRUE(beacons.send_to(good, listen));  // a duplicate
  for (int i = 2; i <= 4; ++i)
    ASSERT_TRUE(
        beacons.send_to(wire::encode(homecare::to_wire(sonar.measure(truth, 0.1 * i))), listen));
  const std::uint64_t sent = 200 + 3 + 2 + 3;

  // One cycle reads at most max_datagrams: a flood cannot hold the adapter.
  adapter.on_execute(ctx, ctx.tick());
  EXPECT_EQ(adapter.stats().received, 64U);
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (adapter.stats().received < sent && std::chrono::steady_clock::now() < deadline)
    adapter.on_execute(ctx, ctx.tick());
  const auto& s = adapter.stats();
  EXPECT_EQ(s.received, sent);
  EXPECT_EQ(s.wrong_magic, 200U);
  EXPECT_EQ(s.truncated, 1U);
  EXPECT_EQ(s.oversized, 1U);
  EXPECT_EQ(s.refused_source, 1U);
  EXPECT_EQ(s.out_of_order, 1U);
  EXPECT_EQ(s.accepted, 4U);
  // The good frames still gave fixes, with the height of a standing person.
  ASSERT_GE(adapter.trilaterator().counters().fixes, 1U);
  const auto& last = adapter.trilaterator().last();
  ASSERT_TRUE(last.has_value());
  EXPECT_LT((last->position - truth).norm(), 0.01);
  bool published = false;
  const auto until = std::chrono::steady_clock::now() + 5s;
  while (!published && std::chrono::steady_clock::now() < until) {
    for (const auto& f : fixes.take())
      if (f.valid() && std::abs(f->z - truth.z()) < 0.01) published = true;
    if (!published) (void)fixes.wait_for_data(100ms);
  }
  EXPECT_TRUE(published) << "no TagFix on " << homecare_dds::topics::fix.name;
}

}  // namespace
}  // namespace ethoarena::homecare_parts
