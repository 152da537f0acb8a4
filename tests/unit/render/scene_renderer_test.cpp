#include "ethoarena/render/scene_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>
#include <tuple>

#include "ethoarena/common/error.hpp"
#include "ethoarena/render/gl_context.hpp"
#include "ethoarena/render/png.hpp"
#include "test_scene.hpp"

namespace ethoarena::render {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

bool close_to(std::array<std::uint8_t, 3> pixel, std::array<unsigned char, 3> expected, int tol) {
  for (std::size_t c = 0; c < 3; ++c) {
    if (std::abs(int{pixel[c]} - int{expected[c]}) > tol) return false;
  }
  return true;
}

std::string describe(std::array<std::uint8_t, 3> p) {
  return std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]);
}

class SceneRendererTest : public ::testing::Test {
 protected:
  std::unique_ptr<GlContext> context_ = make_osmesa_context(kWidth, kHeight);
  SceneRenderer renderer_{*context_};
};

TEST_F(SceneRendererTest, FrameIsNotBlank) {
  const Image& frame = renderer_.render(testing::standard_scene());
  ASSERT_EQ(frame.width, kWidth);
  ASSERT_EQ(frame.height, kHeight);
  std::set<int> colours;
  const auto background = frame.at(0, 0);
  int background_pixels = 0;
  for (int y = 0; y < kHeight; y += 2) {
    for (int x = 0; x < kWidth; x += 2) {
      const auto p = frame.at(x, y);
      colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
      if (p == background) ++background_pixels;
    }
  }
  EXPECT_GT(colours.size(), 15U) << "too few distinct colours: a blank or flat frame";
  EXPECT_LT(background_pixels, kWidth * kHeight / 4 / 2)
      << "the room should fill most of the frame";
}

TEST_F(SceneRendererTest, SceneIsLowPoly) {
  (void)renderer_.render(testing::standard_scene());
  EXPECT_GT(renderer_.last_triangle_count(), 100U);
  EXPECT_LT(renderer_.last_triangle_count(), 2000U);
}

TEST_F(SceneRendererTest, RenderingIsDeterministic) {
  const Image first = renderer_.render(testing::standard_scene());
  const Image& second = renderer_.render(testing::standard_scene());
  EXPECT_EQ(first.rgb, second.rgb);
}

// The dog's pose, projected through the documented camera model, lands on the dog's colour.
class DogPixelTest
    : public SceneRendererTest,
      public ::testing::WithParamInterface<std::tuple<double, double, double, double>> {};

TEST_P(DogPixelTest, ProjectedCentreShowsTheDogColour) {
  const auto [x, y, heading, anxiety] = GetParam();
  Scene scene = testing::standard_scene();
  scene.dog = Dog{.pose = {x, y, heading}, .head_yaw = 0.0, .tail_angle = 0.0, .anxiety = anxiety};
  const Camera camera = Camera::overview(scene, kWidth, kHeight);
  const Image& frame = renderer_.render(scene, camera);
  const auto p = camera.project({x, y, kDogBodyTop}, kWidth, kHeight);
  ASSERT_TRUE(p.has_value());
  const int col = static_cast<int>(std::floor(p->x()));
  const int row = static_cast<int>(std::floor(p->y()));
  ASSERT_GE(col, 0);
  ASSERT_LT(col, kWidth);
  ASSERT_GE(row, 0);
  ASSERT_LT(row, kHeight);
  const auto expected = to_bytes(anxiety_colour(anxiety));
  EXPECT_TRUE(close_to(frame.at(col, row), expected, 3))
      << "pixel " << col << "," << row << " is " << describe(frame.at(col, row));

  // Without the dog the same pixel shows something else.
  scene.dog.reset();
  const Image& empty = renderer_.render(scene, camera);
  EXPECT_FALSE(close_to(empty.at(col, row), expected, 12));
}

INSTANTIATE_TEST_SUITE_P(Poses, DogPixelTest,
                         ::testing::Values(std::make_tuple(3.0, 2.4, 0.6, 0.0),
                                           std::make_tuple(1.0, 1.0, 0.0, 0.5),
                                           std::make_tuple(5.2, 2.0, 2.0, 1.0),
                                           std::make_tuple(0.6, 4.4, -1.0, 0.3),
                                           std::make_tuple(5.4, 0.6, 3.0, 0.8)));

TEST_F(SceneRendererTest, AnxiousDogIsRedder) {
  Scene scene = testing::standard_scene();
  const Camera camera = Camera::overview(scene, kWidth, kHeight);
  const auto p =
      camera.project({scene.dog->pose.x, scene.dog->pose.y, kDogBodyTop}, kWidth, kHeight);
  ASSERT_TRUE(p.has_value());
  scene.dog->anxiety = 0.0;
  const auto calm =
      renderer_.render(scene, camera).at(static_cast<int>(p->x()), static_cast<int>(p->y()));
  scene.dog->anxiety = 1.0;
  const auto anxious =
      renderer_.render(scene, camera).at(static_cast<int>(p->x()), static_cast<int>(p->y()));
  EXPECT_GT(int{anxious[0]} - int{anxious[1]}, int{calm[0]} - int{calm[1]} + 60);
}

TEST_F(SceneRendererTest, OwnerAndStrangerColoursAreVisible) {
  const Image& frame = renderer_.render(testing::standard_scene());
  int blue = 0;
  int magenta = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const auto p = frame.at(x, y);
      const int r = p[0];
      const int g = p[1];
      const int b = p[2];
      if (b > 120 && b > r + 60 && b > g + 40) ++blue;
      if (r > 110 && b > 90 && g < 60) ++magenta;
    }
  }
  EXPECT_GT(blue, 300);
  EXPECT_GT(magenta, 300);
}

// Golden image at a small size. llvmpipe versions rasterise edges slightly differently, so the
// comparison allows a small mean error and a few outlier pixels instead of exact equality.
// ETHOARENA_UPDATE_GOLDEN=1 rewrites the golden file (inspect it before committing).
constexpr double kGoldenMeanError = 1.0;          // 0–255 scale, over all channels
constexpr double kGoldenOutlierFraction = 0.002;  // pixels off by more than 48 in some channel
constexpr int kGoldenOutlierThreshold = 48;

std::filesystem::path golden_file() {
  return std::filesystem::path(ETHOARENA_TEST_DATA_DIR) / "render" / "sst_room_160x120.png";
}

bool matches_golden(const ImageDifference& d) {
  return d.mean_abs_error < kGoldenMeanError && d.outlier_fraction < kGoldenOutlierFraction;
}

TEST(SceneRendererGolden, MatchesGoldenImage) {
  const auto context = make_osmesa_context(160, 120);
  SceneRenderer renderer(*context);
  const Image& frame = renderer.render(testing::standard_scene());
  const std::filesystem::path golden = golden_file();
  if (std::getenv("ETHOARENA_UPDATE_GOLDEN") != nullptr) {
    write_png(golden, frame);
    GTEST_SKIP() << "golden image rewritten: " << golden;
  }
  const Image expected = read_png(golden);
  const ImageDifference d = compare_images(frame, expected, kGoldenOutlierThreshold);
  EXPECT_TRUE(matches_golden(d));
  if (HasFailure()) {
    const auto actual = std::filesystem::path(::testing::TempDir()) / "sst_room_160x120.actual.png";
    write_png(actual, frame);
    ADD_FAILURE() << "mean error " << d.mean_abs_error << ", outliers " << d.outlier_fraction
                  << "; actual frame written to " << actual;
  }
}

// The tolerance must still catch a real change: the dog half a metre off its place fails it.
TEST(SceneRendererGolden, ToleranceDetectsAMovedDog) {
  const auto context = make_osmesa_context(160, 120);
  SceneRenderer renderer(*context);
  Scene scene = testing::standard_scene();
  scene.dog->pose.x += 0.5;
  const ImageDifference d =
      compare_images(renderer.render(scene), read_png(golden_file()), kGoldenOutlierThreshold);
  EXPECT_FALSE(matches_golden(d)) << "mean " << d.mean_abs_error << " outliers "
                                  << d.outlier_fraction;
}

TEST(OsMesaContext, RejectsBadSizes) {
  EXPECT_THROW((void)make_osmesa_context(0, 10), Error);
  EXPECT_THROW((void)make_osmesa_context(10, -1), Error);
}

TEST(OsMesaContext, ReportsARenderer) {
  const auto context = make_osmesa_context(8, 8);
  EXPECT_FALSE(context->renderer().empty());
}

}  // namespace
}  // namespace ethoarena::render
