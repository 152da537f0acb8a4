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

TEST(Profile, DuplicateKeyNamesItsFirstLine) {
  try {
    (void)Profile::parse("anxiety 0.3\nacceptance 0.5\n# again:\nanxiety 0.9\nattachment 1\n",
                         "dup.profile");
    FAIL() << "a duplicate key silently won";
  } catch (const Error& e) {
    ASSERT_TRUE(e.where());
    EXPECT_EQ(e.where()->file, "dup.profile");
    EXPECT_EQ(e.where()->line, 4);
    EXPECT_NE(e.detail().find("duplicate key 'anxiety' (first given on line 1)"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(
      (void)Profile::parse("name a\nname b\nanxiety 0.3\nacceptance 0.5\nattachment 1\n", "x"),
      Error);
}

TEST(Profile, BinaryJunkIsQuotedEscapedNeverRaw) {
  try {
    (void)Profile::parse("anxiety 0.3\n\x1b[31mfear\xc3 1\n", "junk.profile");
    FAIL();
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.where()->line, 2);
    EXPECT_NE(what.find("'\\x1b[31mfear\\xc3'"), std::string::npos) << what;
    EXPECT_EQ(what.find('\x1b'), std::string::npos);
  }
  try {
    (void)Profile::parse("anxiety \x01" + std::string(300, '9') + "\n", "junk.profile");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("\\x01999"), std::string::npos) << e.what();
    EXPECT_LT(std::string(e.what()).size(), 250u);
  }
  // A name or description is printed in reports: no control characters.
  EXPECT_THROW(
      (void)Profile::parse("name a\x1b[2Jb\nanxiety 0.3\nacceptance 0.5\nattachment 1\n", "x"),
      Error);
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
