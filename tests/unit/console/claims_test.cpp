// One operator at a time per person: a second one is refused and told who holds it; a client that
// leaves releases what it held.
#include "ethoarena/console/claims.hpp"

#include <gtest/gtest.h>

namespace ethoarena::console {
namespace {

TEST(ConsoleClaims, ASecondOperatorCannotTakeAHeldPerson) {
  Claims c;
  EXPECT_FALSE(c.take(Person::kOwner, 1, "alice"));
  EXPECT_FALSE(c.take(Person::kOwner, 1, "alice"));  // again: still hers
  const auto refused = c.take(Person::kOwner, 2, "bob");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->name, "alice");
  EXPECT_TRUE(c.holds(Person::kOwner, 1));
  EXPECT_FALSE(c.holds(Person::kOwner, 2));
  EXPECT_FALSE(c.take(Person::kStranger, 2, "bob"));
  EXPECT_FALSE(c.release(Person::kOwner, 2));  // not his
  EXPECT_TRUE(c.release(Person::kOwner, 1));
  EXPECT_FALSE(c.holder(Person::kOwner));
  EXPECT_FALSE(c.take(Person::kOwner, 2, "bob"));
}

TEST(ConsoleClaims, LeavingReleasesEverything) {
  Claims c;
  (void)c.take(Person::kOwner, 7, "x");
  (void)c.take(Person::kStranger, 7, "x");
  const auto released = c.release_all(7);
  EXPECT_EQ(released.size(), 2u);
  EXPECT_FALSE(c.holder(Person::kOwner));
  EXPECT_FALSE(c.holder(Person::kStranger));
  EXPECT_TRUE(c.release_all(7).empty());
}

}  // namespace
}  // namespace ethoarena::console
