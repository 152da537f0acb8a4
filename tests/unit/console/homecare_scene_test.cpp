// The console's home-care scene: the apartment as the page draws it, from the shipped scene file
// (its rooms, furniture and the two forbidden zones, forbidden from 22:00 to 06:00).
#include "ethoarena/console/homecare_scene.hpp"

#include <gtest/gtest.h>

#include "ethoarena/homecare/monitoring_run.hpp"

namespace ethoarena::console {
namespace {

homecare::Apartment shipped() {
  return homecare::load_scene(homecare::checked_options({}).scene_file).apartment;
}

TEST(HomecareScene, ApartmentJsonHasEveryRoomItemAndZone) {
  const homecare::Apartment a = shipped();
  const auto j = HomecareScene::apartment_json(a, 0);
  EXPECT_EQ(j["width"], a.width);
  EXPECT_EQ(j["depth"], a.depth);
  ASSERT_EQ(j["rooms"].size(), a.rooms.size());
  EXPECT_EQ(j["rooms"][0]["name"], a.rooms[0].name);
  EXPECT_EQ(j["furniture"].size(), a.furniture.size());
  ASSERT_EQ(j["zones"].size(), 2U);
  EXPECT_EQ(j["zones"][0]["name"], "front_door");
  // front_door 7.8 6.6 10 8 in the scene file
  EXPECT_EQ(j["zones"][0]["rect"], nlohmann::json::array({7.8, 6.6, 10.0, 8.0}));
}

TEST(HomecareScene, ZonesAreActiveOnlyWhileForbidden) {
  const homecare::Apartment a = shipped();
  EXPECT_TRUE(HomecareScene::apartment_json(a, 23 * 3600.0)["zones"][0]["active"]);
  EXPECT_TRUE(HomecareScene::apartment_json(a, 86400 + 3 * 3600.0)["zones"][1]["active"]);
  EXPECT_FALSE(HomecareScene::apartment_json(a, 12 * 3600.0)["zones"][0]["active"]);
}

}  // namespace
}  // namespace ethoarena::console
