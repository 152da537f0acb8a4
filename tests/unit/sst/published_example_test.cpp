// Dissertation 5.4, Figs. 30-32: the published example on the state trace and the positions.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "sst_test_support.hpp"

namespace ethoarena::sst {
namespace {

class PublishedExample : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    RunOptions o = testing::options("typical", 1);
    o.scenario = testing::data() / "published_example.scenario";
    InProcessRun run(std::move(o));
    result_ = std::make_unique<RunResult>(run.run());
  }
  static void TearDownTestSuite() { result_.reset(); }
  static double at(const char* state, double t) {
    const auto& names = result_->trace.names();
    const auto idx =
        static_cast<std::size_t>(std::find(names.begin(), names.end(), state) - names.begin());
    const auto step = static_cast<std::size_t>(
        std::clamp(t / result_->dt - 1, 0.0, double(result_->trace.size() - 1)));
    return result_->trace.at(step)[idx];
  }
  static double max_between(const char* state, double t0, double t1) {
    double m = 0;
    for (double t = t0; t <= t1; t += result_->dt)
      m = std::max(m, at(state, t));
    return m;
  }
  /// When the owner is last seen in the room.
  static double owner_out_time() {
    for (std::size_t i = 0; i < result_->tracks.time.size(); ++i) {
      if (result_->tracks.time[i] > 18 && !result_->tracks.in_room[0][i])
        return result_->tracks.time[i];
    }
    return -1;
  }
  static inline std::unique_ptr<RunResult> result_;
};

TEST_F(PublishedExample, OwnerInAndPlaceUnknownTheDogExplores) {
  EXPECT_GT(max_between("DogExploresTheRoom", 2, 17), 0.8);
  EXPECT_LT(max_between("DogGoesToDoor", 0, 17), 0.1);
  double exploring = 0;
  for (const auto& f : result_->frames) {
    if (f.time < 18 && f.activity == Activity::kExploring) exploring += result_->dt;
  }
  EXPECT_GT(exploring, 8.0);
}

TEST_F(PublishedExample, OwnerHeadsForTheDoorExplorationDropsGoingToOwnerRises) {
  const double out = owner_out_time();
  ASSERT_GT(out, 18);
  EXPECT_GT(at("DogExploresTheRoom", 17.5), 0.5);
  EXPECT_LT(at("DogExploresTheRoom", out), 0.2);
  EXPECT_LT(at("DogGoesToOwner", 17.5), 0.2);
  EXPECT_GT(max_between("DogGoesToOwner", 18, out), 0.5);
}

TEST_F(PublishedExample, OwnerOutStrangerInDogGoesToDoorAndMissesTheOwner) {
  const double out = owner_out_time();
  EXPECT_GT(at("DogGoesToDoor", 40), 0.7);
  EXPECT_GT(at("DogGoesToDoor", 69), 0.7);
  EXPECT_GT(at("DogMissTheOwner", 45), at("DogMissTheOwner", out) + 0.3);
  EXPECT_GT(at("DogAnxietyLevel", 60), at("DogAnxietyLevel", out));
  // The dog ends at the door while the stranger is in the room.
  const Vec2 end = result_->tracks.dog.back();
  EXPECT_LT((end - Room{}.door_inside()).norm(), 0.8) << end.transpose();
  EXPECT_TRUE(result_->tracks.in_room[1].back());
  EXPECT_EQ(result_->frames.back().activity, Activity::kDoor);
}

}  // namespace
}  // namespace ethoarena::sst
