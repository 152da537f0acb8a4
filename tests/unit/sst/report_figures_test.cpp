// The pictures of a report (docs/sst.md, "timeline.csv, pictures"): states.svg shows every state of
// the trace and every episode as a labelled band; time_budget.svg has one stacked bar per episode
// (its classes sum to the episode's duration) with contact and proximity beside; in neither does a
// text run past the picture (legends are never clipped).
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "ethoarena/sst/report.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::sst {
namespace {

struct Text {
  double x, y, size;
  std::string anchor, content;
  bool rotated;
};

std::pair<double, double> view_box(const std::string& svg) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(svg, m, std::regex(R"re(viewBox="0 0 ([0-9.]+) ([0-9.]+)")re")));
  return {std::stod(m[1]), std::stod(m[2])};
}

std::vector<Text> texts(const std::string& svg) {
  std::vector<Text> out;
  const std::regex re(
      R"re(<text x="([-0-9.]+)" y="([-0-9.]+)" font-family="[^"]*" font-size="([0-9.]+)" text-anchor="([a-z]+)" fill="[^"]*"( transform="[^"]*")?>([^<]*)</text>)re");
  for (std::sregex_iterator it(svg.begin(), svg.end(), re), end; it != end; ++it) {
    const auto& m = *it;
    out.push_back({std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), m[4], m[6], m[5].matched});
  }
  return out;
}

// Every (unrotated) text lies inside the viewBox, its width taken as 0.6 em per character (a
// generous estimate for sans-serif: real glyphs average less).
void ExpectNoTextOutside(const std::string& svg) {
  const auto [w, h] = view_box(svg);
  const auto all = texts(svg);
  ASSERT_FALSE(all.empty());
  for (const Text& t : all) {
    if (t.rotated) continue;
    const double width = static_cast<double>(t.content.size()) * t.size * 0.6;
    const double left = t.anchor == "start"    ? t.x
                        : t.anchor == "middle" ? t.x - width / 2
                                               : t.x - width;
    EXPECT_GE(left, 0) << t.content;
    EXPECT_LE(left + width, w) << t.content << " runs past the width " << w;
    EXPECT_GE(t.y - t.size, 0) << t.content;
    EXPECT_LE(t.y, h) << t.content;
  }
}

TEST(ReportFigures, StatesSvgShowsEveryStateOfTheTraceAndEveryEpisode) {
  const RunResult& r = testing::standard_run();
  const std::string svg = states_svg(r);
  ASSERT_GE(r.trace.names().size(), 15U);
  for (const auto& name : r.trace.names())
    EXPECT_NE(svg.find(">" + name + "</text>"), std::string::npos) << name << " is not shown";
  // The two the old picture lost or cut.
  EXPECT_NE(svg.find(">DogFollowsStranger</text>"), std::string::npos);
  EXPECT_NE(svg.find(">DogPlayMoodWithStranger</text>"), std::string::npos);
  for (const auto& e : r.episodes) {
    const std::string band = ">" + std::to_string(e.episode) + " " + e.label + "</text>";
    const std::string number = ">" + std::to_string(e.episode) + "</text>";
    EXPECT_TRUE(svg.find(band) != std::string::npos || svg.find(number) != std::string::npos)
        << "episode " << e.episode;
  }
  ExpectNoTextOutside(svg);
}

TEST(ReportFigures, TimeBudgetHasAStackedBarPerEpisodeThatSumsToItsDuration) {
  const RunResult& r = testing::standard_run();
  const std::string svg = time_budget_svg(r);
  for (const char* label : {"playing", "exploring", "at the door", "passive", "circling",
                            "contact owner", "contact stranger", "near owner", "near stranger"})
    EXPECT_NE(svg.find(std::string(">") + label + "</text>"), std::string::npos) << label;
  // The class segments (their colours) of each episode, in order: heights sum to the duration on
  // the axis' scale (the plot is 300 px high from 0 to the top tick).
  const std::regex seg(
      R"re(<rect x="([0-9.]+)" y="([0-9.]+)" width="34.00" height="([0-9.]+)" stroke="white" fill="(#[0-9a-f]+)")re");
  std::map<std::string, double> height_per_bar;
  for (std::sregex_iterator it(svg.begin(), svg.end(), seg), end; it != end; ++it)
    height_per_bar[(*it)[1]] += std::stod((*it)[3]);
  ASSERT_EQ(height_per_bar.size(), r.episodes.size());
  double longest = 0;
  for (const auto& e : r.episodes)
    longest = std::max(longest, e.duration_s);
  std::size_t k = 0;
  std::vector<double> heights;
  for (const auto& [x, h] : height_per_bar)
    heights.push_back(h);
  // Episodes of equal length have bars of equal height; 120 s of 120 s fills 300 px (top tick 120).
  for (const auto& e : r.episodes)
    EXPECT_NEAR(heights[k++], 300.0 * e.duration_s / longest, 0.05 * 300) << e.episode;
  for (const auto& e : r.episodes)
    EXPECT_NE(svg.find(">ep " + std::to_string(e.episode) + "</text>"), std::string::npos);
  ExpectNoTextOutside(svg);
}

}  // namespace
}  // namespace ethoarena::sst
