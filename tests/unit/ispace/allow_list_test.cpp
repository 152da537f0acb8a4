// --allow ranges and the repeatable device flags.
#include "ethoarena/ispace_io/allow_list.hpp"

#include <gtest/gtest.h>

#include "ethoarena/common/error.hpp"
#include "ethoarena/ispace_io/args.hpp"
#include "ethoarena/ispace_io/log_throttle.hpp"

namespace ethoarena::ispace_io {
namespace {

constexpr std::uint32_t ip(unsigned a, unsigned b, unsigned c, unsigned d) {
  return (a << 24U) | (b << 16U) | (c << 8U) | d;
}

TEST(AllowList, CidrRanges) {
  const AllowList allow = AllowList::parse("127.0.0.1/32, 10.1.0.0/16,192.168.5.7");
  EXPECT_TRUE(allow.allows(ip(127, 0, 0, 1)));
  EXPECT_FALSE(allow.allows(ip(127, 0, 0, 2)));
  EXPECT_TRUE(allow.allows(ip(10, 1, 200, 3)));
  EXPECT_FALSE(allow.allows(ip(10, 2, 0, 1)));
  EXPECT_TRUE(allow.allows(ip(192, 168, 5, 7)));
  EXPECT_FALSE(allow.allows(ip(192, 168, 5, 8)));
  EXPECT_EQ(allow.str(), "127.0.0.1/32,10.1.0.0/16,192.168.5.7/32");
  EXPECT_TRUE(AllowList::parse("0.0.0.0/0").allows(ip(8, 8, 8, 8)));
}

TEST(AllowList, EmptyAllowsEveryone) {
  const AllowList allow = AllowList::parse("");
  EXPECT_TRUE(allow.empty());
  EXPECT_TRUE(allow.allows(ip(203, 0, 113, 9)));
  EXPECT_EQ(allow.str(), "any");
}

TEST(AllowList, BadRangesAreUsageErrors) {
  for (const char* bad : {"127.0.0.1/33", "127.0.0.1/", "127.0.0/8", "localhost", "10.0.0.1/8",
                          "1.2.3.4,", ",1.2.3.4", "1.2.3.4/-1", "1.2.3.4/8x"}) {
    try {
      (void)AllowList::parse(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.category(), ErrorCategory::kUsage) << bad;
      EXPECT_NE(std::string(e.what()).find("--allow"), std::string::npos) << e.what();
    }
  }
}

TEST(DeviceFlags, ARepeatableFlagJoinsItsValues) {
  std::vector<std::string> argv_text{
      "prog", "--allow", "127.0.0.1/32", "--map", "m.yaml", "--allow=10.0.0.0/8", "--rate", "5"};
  std::vector<char*> argv = to_argv(argv_text);
  const auto out = rewrite_device_flags(static_cast<int>(argv_text.size()), argv.data(),
                                        {{"--allow", "allow"}, {"--map", "map"}}, {"--allow"});
  EXPECT_EQ(out, (std::vector<std::string>{"prog", "--param", "allow=127.0.0.1/32,10.0.0.0/8",
                                           "--param", "map=m.yaml", "--rate", "5"}));
}

TEST(LogThrottle, FirstAtOnceThenOnePerPeriodWithTheCountHeldBack) {
  LogThrottle throttle(std::chrono::seconds(5));
  const LogThrottle::Clock::time_point t0{};
  EXPECT_EQ(throttle.event("bad", t0 + std::chrono::seconds(1)), "bad");
  EXPECT_EQ(throttle.event("bad", t0 + std::chrono::seconds(2)), std::nullopt);
  EXPECT_EQ(throttle.event("bad", t0 + std::chrono::seconds(5)), std::nullopt);
  EXPECT_EQ(throttle.event("worse", t0 + std::chrono::seconds(6)),
            "worse (and 2 more since the last report)");
  EXPECT_EQ(throttle.event("bad", t0 + std::chrono::seconds(20)), "bad");
}

}  // namespace
}  // namespace ethoarena::ispace_io
