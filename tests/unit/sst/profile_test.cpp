#include "ethoarena/sst/profile.hpp"

#include <gtest/gtest.h>

#include "ethoarena/common/error.hpp"
#include "ethoarena/sst/dog_model.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::sst {
namespace {

TEST(Profile, ShippedProfilesLoadAndContrast) {
  const Profile typical = Profile::load(testing::scenes() / "profiles" / "typical.profile");
  EXPECT_EQ(typical.name, "typical-secure");
  int contrasting = 0;
  for (const char* name : {"anxious", "detached", "unfriendly"}) {
    const Profile p =
        Profile::load(testing::scenes() / "profiles" / (std::string(name) + ".profile"));
    const double d = std::abs(p.anxiety - typical.anxiety) +
                     std::abs(p.acceptance - typical.acceptance) +
                     std::abs(p.attachment - typical.attachment);
    if (d > 0.4) ++contrasting;
  }
  EXPECT_EQ(contrasting, 3);
}

TEST(Profile, ValueOutsideUnitIntervalNamesFileAndLine) {
  try {
    (void)Profile::load(testing::data() / "bad" / "out_of_range.profile");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    EXPECT_NE(e.where()->file.find("out_of_range.profile"), std::string::npos);
    EXPECT_EQ(e.where()->line, 5);
  }
  EXPECT_THROW((void)Profile::parse("anxiety 0.3\nacceptance 0.5\n", "x"), Error);  // missing
  EXPECT_THROW((void)Profile::parse("anxiety x\nacceptance 0.5\nattachment 1\n", "x"),
               Error);  // not a number
  EXPECT_THROW((void)Profile::parse("anxiety -0.1\nacceptance 0.5\nattachment 1\n", "x"), Error);
  EXPECT_THROW((void)Profile::parse("fear 0.1\n", "x"), Error);
}

TEST(Profile, TwelveSecondaryParametersFollowTheFactors) {
  const Profile typical = Profile::load(testing::scenes() / "profiles" / "typical.profile");
  DogModel dog = DogModel::load(testing::scenes() / "dog.model", typical, 1);
  ASSERT_EQ(dog.secondary_names().size(), 12u);
  for (const double v : dog.secondary_values()) {
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
  // Changing a parameter while running recomputes the secondaries.
  const double door_before = dog.input("DoorBase");
  const double stress_before = dog.input("StressBase");
  Profile p = typical;
  p.attachment = 0.0;
  p.anxiety = 1.0;
  dog.set_profile(p);
  EXPECT_LT(dog.input("DoorBase"), door_before);
  EXPECT_GT(dog.input("StressBase"), stress_before);
  EXPECT_DOUBLE_EQ(dog.input("Attachment"), 0.0);
  p.anxiety = 2.0;
  EXPECT_THROW(dog.set_profile(p), Error);
}

}  // namespace
}  // namespace ethoarena::sst
