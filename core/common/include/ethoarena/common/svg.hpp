#pragma once
/// @file
/// Dependency-free SVG output: a small canvas for pictures (plan views, partitions) and stacked
/// line charts (learning curves, state traces). SVG is text, diffable and opens in every browser.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace ethoarena::svg {

/// Drawing style of a shape. Colours are any SVG colour ("#1f77b4", "magenta", "none").
struct Style {
  std::string stroke = "black";
  std::string fill = "none";
  double stroke_width = 1.0;
  double opacity = 1.0;
  std::string dash;  ///< stroke-dasharray, empty = solid
};

/// A canvas in pixel coordinates (y grows downwards, as in SVG).
class Canvas {
 public:
  Canvas(double width, double height);

  void line(double x1, double y1, double x2, double y2, const Style& style = {});
  void polyline(const std::vector<std::pair<double, double>>& points, const Style& style = {});
  void polygon(const std::vector<std::pair<double, double>>& points, const Style& style = {});
  void rect(double x, double y, double w, double h, const Style& style = {});
  void circle(double cx, double cy, double r, const Style& style = {});
  /// anchor: "start", "middle" or "end".
  void text(double x, double y, std::string_view content, double size = 12,
            std::string_view anchor = "start", std::string_view color = "black",
            double rotate_deg = 0);

  [[nodiscard]] double width() const noexcept { return width_; }
  [[nodiscard]] double height() const noexcept { return height_; }
  [[nodiscard]] std::string str() const;
  /// Writes the document atomically.
  void write(const std::filesystem::path& file) const;

 private:
  double width_;
  double height_;
  std::string body_;
};

/// One data series of a chart.
struct Series {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  std::string color;  ///< empty = next colour of the palette
  bool points = false;  ///< draw markers instead of a line
  bool step = false;    ///< draw as a step function
};

/// One panel (axes) of a chart.
struct Panel {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Series> series;
  std::optional<std::pair<double, double>> y_range;  ///< default: fitted to the data
};

/// Panels stacked vertically, sharing the width.
struct Chart {
  std::string title;
  std::vector<Panel> panels;
  double width = 900;
  double panel_height = 220;
};

/// Renders a chart into a canvas.
[[nodiscard]] Canvas render(const Chart& chart);
/// Renders and writes a chart to `file`.
void write_chart(const Chart& chart, const std::filesystem::path& file);

/// The default categorical palette (10 colours).
[[nodiscard]] const std::string& palette(std::size_t index);

/// "Nice" axis ticks covering [lo, hi] (about `count` of them).
[[nodiscard]] std::vector<double> nice_ticks(double lo, double hi, int count = 5);

}  // namespace ethoarena::svg
