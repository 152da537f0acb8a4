#include "ethoarena/common/svg.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace ethoarena::svg {
namespace {

int count(const std::string& haystack, const std::string& needle) {
  int n = 0;
  for (auto pos = haystack.find(needle); pos != std::string::npos;
       pos = haystack.find(needle, pos + 1)) {
    ++n;
  }
  return n;
}

TEST(SvgCanvasTest, EscapesTextAndWritesShapes) {
  Canvas canvas(100, 50);
  canvas.text(1, 2, "a<b & \"c\"");
  canvas.circle(10, 10, 3, Style{.stroke = "red"});
  const std::string doc = canvas.str();
  EXPECT_NE(doc.find("a&lt;b &amp; &quot;c&quot;"), std::string::npos);
  EXPECT_NE(doc.find(R"(<circle cx="10.00" cy="10.00" r="3.00" stroke="red")"), std::string::npos);
  EXPECT_NE(doc.find(R"(viewBox="0 0 100 50")"), std::string::npos);
  EXPECT_EQ(doc.rfind("</svg>\n"), doc.size() - 7);
}

TEST(SvgChartTest, OnePolylinePerSeriesAndLegend) {
  Chart chart{.title = "learning"};
  chart.panels.push_back(Panel{.title = "steps", .series = {Series{.label = "steps", .x = {1, 2, 3}, .y = {10, 20, 5}},
                                                            Series{.label = "rules", .x = {1, 2, 3}, .y = {32, 40, 41}}}});
  chart.panels.push_back(Panel{.title = "reward", .series = {Series{.label = "reward", .x = {1, 2}, .y = {-1, 1}}}});
  const std::string doc = render(chart).str();
  EXPECT_EQ(count(doc, "<polyline"), 3);
  EXPECT_NE(doc.find(">rules</text>"), std::string::npos);
  EXPECT_NE(doc.find(">learning</text>"), std::string::npos);
}

TEST(SvgChartTest, SkipsNonFiniteValues) {
  Chart chart;
  chart.panels.push_back(
      Panel{.series = {Series{.label = "s", .x = {0, 1, 2}, .y = {1, std::nan(""), 3}}}});
  const std::string doc = render(chart).str();
  EXPECT_EQ(doc.find("nan"), std::string::npos);
  EXPECT_EQ(doc.find("inf"), std::string::npos);
}

TEST(SvgTicksTest, NiceTicksCoverRange) {
  const auto ticks = nice_ticks(0, 1000, 5);
  ASSERT_FALSE(ticks.empty());
  EXPECT_DOUBLE_EQ(ticks.front(), 0);
  EXPECT_DOUBLE_EQ(ticks.back(), 1000);
  EXPECT_EQ(ticks.size(), 6u);
}

}  // namespace
}  // namespace ethoarena::svg
