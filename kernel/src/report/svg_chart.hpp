#pragma once
// A small hand-written SVG line-chart writer (private to the kernel): axes with "nice" ticks,
// labelled units, polylines, one marked point and a legend under the plot. No scripts, no fonts
// to download, no external references, so the SVG can be inlined into a self-contained HTML page.
#include <optional>
#include <string>
#include <vector>

namespace runsafe::report {

struct ChartSeries {
  std::string label;
  std::vector<double> x, y;
  std::string colour = "#000000";
  double width = 2.0;
  std::string dash;  // SVG stroke-dasharray, empty = solid
};

struct ChartMark {
  double x = 0.0, y = 0.0;
  std::string label;
};

struct Chart {
  std::string title, subtitle;
  std::string x_label, y_label;
  std::vector<ChartSeries> series;
  std::optional<ChartMark> mark;
  std::vector<std::string> notes;  // small print under the legend
  double x_min = 0.0;              // the x axis starts here; its end is the data maximum, rounded
  double width = 1000.0;
};

/// Escapes &, <, >, " and ' for XML text and attributes.
std::string xml_escape(const std::string& s);
/// Renders the chart as an SVG document (or element: `standalone` adds the XML prolog).
std::string render_svg(const Chart& chart, bool standalone = true);

}  // namespace runsafe::report
