#include "ethoarena/common/svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "ethoarena/common/staged_output.hpp"

namespace ethoarena::svg {

namespace {

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string style_attributes(const Style& s) {
  std::string out = fmt::format(R"(stroke="{}" fill="{}" stroke-width="{:.3g}")", escape(s.stroke),
                                escape(s.fill), s.stroke_width);
  if (s.opacity < 1.0) out += fmt::format(R"( opacity="{:.3g}")", s.opacity);
  if (!s.dash.empty()) out += fmt::format(R"( stroke-dasharray="{}")", escape(s.dash));
  return out;
}

std::string points_attribute(const std::vector<std::pair<double, double>>& points) {
  std::string out;
  for (const auto& [x, y] : points) out += fmt::format("{:.2f},{:.2f} ", x, y);
  return out;
}

std::string tick_label(double v) {
  if (v == 0) return "0";
  const double a = std::abs(v);
  if (a >= 1e5 || a < 1e-3) return fmt::format("{:.2g}", v);
  return fmt::format("{:.6g}", v);
}

}  // namespace

Canvas::Canvas(double width, double height) : width_(width), height_(height) {}

void Canvas::line(double x1, double y1, double x2, double y2, const Style& style) {
  body_ += fmt::format(R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" {}/>)", x1, y1, x2,
                       y2, style_attributes(style));
  body_ += '\n';
}

void Canvas::polyline(const std::vector<std::pair<double, double>>& points, const Style& style) {
  if (points.empty()) return;
  body_ += fmt::format(R"(<polyline points="{}" {} stroke-linejoin="round"/>)",
                       points_attribute(points), style_attributes(style));
  body_ += '\n';
}

void Canvas::polygon(const std::vector<std::pair<double, double>>& points, const Style& style) {
  if (points.empty()) return;
  body_ += fmt::format(R"(<polygon points="{}" {}/>)", points_attribute(points),
                       style_attributes(style));
  body_ += '\n';
}

void Canvas::rect(double x, double y, double w, double h, const Style& style) {
  body_ += fmt::format(R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" {}/>)", x, y,
                       w, h, style_attributes(style));
  body_ += '\n';
}

void Canvas::circle(double cx, double cy, double r, const Style& style) {
  body_ += fmt::format(R"(<circle cx="{:.2f}" cy="{:.2f}" r="{:.2f}" {}/>)", cx, cy, r,
                       style_attributes(style));
  body_ += '\n';
}

void Canvas::text(double x, double y, std::string_view content, double size,
                  std::string_view anchor, std::string_view color, double rotate_deg) {
  std::string transform;
  if (rotate_deg != 0) {
    transform = fmt::format(R"svg( transform="rotate({:.1f} {:.2f} {:.2f})")svg", rotate_deg, x, y);
  }
  body_ += fmt::format(
      R"(<text x="{:.2f}" y="{:.2f}" font-family="sans-serif" font-size="{:.3g}" text-anchor="{}" fill="{}"{}>{}</text>)",
      x, y, size, escape(anchor), escape(color), transform, escape(content));
  body_ += '\n';
}

std::string Canvas::str() const {
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      "{2}</svg>\n",
      width_, height_, body_);
}

void Canvas::write(const std::filesystem::path& file) const { write_file_atomically(file, str()); }

const std::string& palette(std::size_t index) {
  static const std::array<std::string, 10> colours = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                      "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                                                      "#bcbd22", "#17becf"};
  return colours[index % colours.size()];
}

std::vector<double> nice_ticks(double lo, double hi, int count) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  const double raw = (hi - lo) / std::max(1, count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) {
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  }
  return ticks;
}

Canvas render(const Chart& chart) {
  constexpr double kLeft = 80, kRight = 170, kTop = 34, kBottom = 42;
  const double title_height = chart.title.empty() ? 0 : 26;
  const double height = title_height + chart.panels.size() * chart.panel_height;
  Canvas canvas(chart.width, std::max(height, 1.0));
  if (!chart.title.empty()) {
    canvas.text(chart.width / 2, 20, chart.title, 16, "middle");
  }
  for (std::size_t p = 0; p < chart.panels.size(); ++p) {
    const Panel& panel = chart.panels[p];
    const double y0 = title_height + p * chart.panel_height + kTop;
    const double plot_w = chart.width - kLeft - kRight;
    const double plot_h = chart.panel_height - kTop - kBottom;
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
    double ymin = xmin, ymax = -xmin;
    for (const Series& s : panel.series) {
      for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        xmin = std::min(xmin, s.x[i]);
        xmax = std::max(xmax, s.x[i]);
        ymin = std::min(ymin, s.y[i]);
        ymax = std::max(ymax, s.y[i]);
      }
    }
    if (panel.y_range) std::tie(ymin, ymax) = *panel.y_range;
    if (!std::isfinite(xmin)) xmin = 0, xmax = 1;
    if (!std::isfinite(ymin)) ymin = 0, ymax = 1;
    if (xmax <= xmin) xmax = xmin + 1;
    if (ymax <= ymin) ymin -= 0.5, ymax += 0.5;
    const auto sx = [&](double x) { return kLeft + (x - xmin) / (xmax - xmin) * plot_w; };
    const auto sy = [&](double y) {
      return y0 + plot_h - (std::clamp(y, ymin, ymax) - ymin) / (ymax - ymin) * plot_h;
    };

    canvas.text(kLeft, y0 - 10, panel.title, 13);
    const Style grid{.stroke = "#dddddd", .stroke_width = 0.8};
    for (const double t : nice_ticks(ymin, ymax)) {
      canvas.line(kLeft, sy(t), kLeft + plot_w, sy(t), grid);
      canvas.text(kLeft - 6, sy(t) + 4, tick_label(t), 10, "end");
    }
    for (const double t : nice_ticks(xmin, xmax, 8)) {
      canvas.line(sx(t), y0, sx(t), y0 + plot_h, grid);
      canvas.text(sx(t), y0 + plot_h + 14, tick_label(t), 10, "middle");
    }
    canvas.rect(kLeft, y0, plot_w, plot_h, Style{.stroke = "#444444"});
    canvas.text(kLeft + plot_w / 2, y0 + plot_h + 32, panel.x_label, 11, "middle");
    canvas.text(22, y0 + plot_h / 2, panel.y_label, 11, "middle", "black", -90);

    for (std::size_t si = 0; si < panel.series.size(); ++si) {
      const Series& s = panel.series[si];
      const std::string& colour = s.color.empty() ? palette(si) : s.color;
      std::vector<std::pair<double, double>> points;
      const std::size_t n = std::min(s.x.size(), s.y.size());
      points.reserve(s.step ? 2 * n : n);
      for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        if (s.step && !points.empty()) points.emplace_back(sx(s.x[i]), points.back().second);
        points.emplace_back(sx(s.x[i]), sy(s.y[i]));
      }
      if (s.points) {
        for (const auto& [x, y] : points) canvas.circle(x, y, 2.2, Style{.stroke = colour, .fill = colour});
      } else {
        canvas.polyline(points, Style{.stroke = colour, .stroke_width = 1.5});
      }
      const double ly = y0 + 14 + 16 * static_cast<double>(si);
      canvas.line(kLeft + plot_w + 12, ly - 4, kLeft + plot_w + 30, ly - 4,
                  Style{.stroke = colour, .stroke_width = 2});
      canvas.text(kLeft + plot_w + 34, ly, s.label, 11);
    }
  }
  return canvas;
}

void write_chart(const Chart& chart, const std::filesystem::path& file) { render(chart).write(file); }

}  // namespace ethoarena::svg
