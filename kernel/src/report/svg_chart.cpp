// Hand-written SVG line chart (see svg_chart.hpp).
#include "svg_chart.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

namespace runsafe::report {

std::string xml_escape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&#39;"; break;
      default: o += c;
    }
  }
  return o;
}

namespace {

// A "nice" tick step (1, 2 or 5 × 10^k) giving about `target` intervals over `span`.
double nice_step(double span, int target) {
  if (!(span > 0.0)) return 1.0;
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double nf = f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0;
  return nf * mag;
}

// Tick label without trailing zeros, with as many decimals as the step needs.
std::string tick_label(double v, double step) {
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  if (std::fabs(v) < step * 1e-6) v = 0.0;
  return fmt::format("{:.{}f}", v, decimals);
}

std::string num(double v) { return fmt::format("{:.2f}", v); }

}  // namespace

std::string render_svg(const Chart& c, bool standalone) {
  // Data range (only finite points).
  double xmax = c.x_min, ymax = 0.0;
  bool any = false;
  for (const auto& s : c.series)
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i)
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        xmax = std::max(xmax, s.x[i]);
        ymax = std::max(ymax, s.y[i]);
        any = true;
      }
  if (c.mark) {
    xmax = std::max(xmax, c.mark->x);
    ymax = std::max(ymax, c.mark->y);
    any = true;
  }
  if (!any || !(xmax > c.x_min)) xmax = c.x_min + 1.0;
  if (!(ymax > 0.0)) ymax = 1.0;
  const double xstep = nice_step(xmax - c.x_min, 10);
  const double x_hi = c.x_min + std::ceil((xmax - c.x_min) / xstep - 1e-9) * xstep;
  const double ystep = nice_step(ymax * 1.05, 8);
  const double y_hi = std::ceil(ymax * 1.05 / ystep - 1e-9) * ystep;

  // Layout: plot area, then the legend (two columns) and the notes below it.
  const double W = c.width;
  const double left = 95, right = 30, top = c.subtitle.empty() ? 60 : 80, plot_h = 540;
  const double plot_w = W - left - right;
  const double legend_top = top + plot_h + 75;
  const std::size_t entries = c.series.size() + (c.mark ? 1 : 0);
  const std::size_t rows = (entries + 1) / 2;
  const double row_h = 24;
  const double notes_top = legend_top + static_cast<double>(rows) * row_h + 16;
  std::vector<std::string> notes;  // wrapped to the plot width (about 7 px per character)
  const std::size_t max_chars = static_cast<std::size_t>(plot_w / 6.8);
  for (const auto& n : c.notes) {
    std::string line, word;
    auto push_word = [&] {
      if (!line.empty() && line.size() + 1 + word.size() > max_chars) {
        notes.push_back(line);
        line = "   " + word;
      } else {
        line += (line.empty() ? "" : " ") + word;
      }
      word.clear();
    };
    for (char ch : n) {
      if (ch == ' ') push_word(); else word += ch;
    }
    push_word();
    if (!line.empty()) notes.push_back(line);
  }
  const double H = notes_top + static_cast<double>(notes.size()) * 20 + 20;
  auto px = [&](double x) { return left + (x - c.x_min) / (x_hi - c.x_min) * plot_w; };
  auto py = [&](double y) { return top + plot_h - y / y_hi * plot_h; };

  std::string o;
  if (standalone) o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"DejaVu Sans, Arial, Helvetica, sans-serif\" role=\"img\" "
      "aria-label=\"{2}\">\n",
      num(W), num(H), xml_escape(c.title));
  o += fmt::format("<title>{}</title>\n", xml_escape(c.title));
  o += fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", num(W), num(H));
  o += fmt::format("<text x=\"{}\" y=\"32\" font-size=\"20\" font-weight=\"bold\" text-anchor=\"middle\">{}</text>\n",
                   num(W / 2), xml_escape(c.title));
  if (!c.subtitle.empty())
    o += fmt::format("<text x=\"{}\" y=\"56\" font-size=\"14\" text-anchor=\"middle\" fill=\"#333333\">{}</text>\n",
                     num(W / 2), xml_escape(c.subtitle));

  // Grid, ticks and tick labels.
  o += "<g stroke=\"#d9d9d9\" stroke-width=\"1\">\n";
  const int nx = static_cast<int>(std::lround((x_hi - c.x_min) / xstep));
  const int ny = static_cast<int>(std::lround(y_hi / ystep));
  for (int i = 0; i <= nx; ++i)
    o += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>\n", num(px(c.x_min + i * xstep)), num(top),
                     num(top + plot_h));
  for (int i = 0; i <= ny; ++i)
    o += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\"/>\n", num(left), num(py(i * ystep)),
                     num(left + plot_w));
  o += "</g>\n<g font-size=\"14\" fill=\"#000000\">\n";
  for (int i = 0; i <= nx; ++i)
    o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n",
                     num(px(c.x_min + i * xstep)), num(top + plot_h + 22),
                     tick_label(c.x_min + i * xstep, xstep));
  for (int i = 0; i <= ny; ++i)
    o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", num(left - 8),
                     num(py(i * ystep) + 5), tick_label(i * ystep, ystep));
  o += "</g>\n";
  o += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#000000\" "
                   "stroke-width=\"1.5\"/>\n",
                   num(left), num(top), num(plot_w), num(plot_h));
  o += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"16\" text-anchor=\"middle\">{}</text>\n",
                   num(left + plot_w / 2), num(top + plot_h + 50), xml_escape(c.x_label));
  o += fmt::format("<text x=\"{0}\" y=\"{1}\" font-size=\"16\" text-anchor=\"middle\" "
                   "transform=\"rotate(-90 {0} {1})\">{2}</text>\n",
                   num(28), num(top + plot_h / 2), xml_escape(c.y_label));

  // Series, clipped to the plot area (a polyline per run of finite points).
  o += fmt::format("<clipPath id=\"plot\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n",
                   num(left), num(top), num(plot_w), num(plot_h));
  o += "<g clip-path=\"url(#plot)\" fill=\"none\" stroke-linejoin=\"round\">\n";
  for (const auto& s : c.series) {
    std::string pts;
    auto flush = [&] {
      if (!pts.empty())
        o += fmt::format("<polyline points=\"{}\" stroke=\"{}\" stroke-width=\"{}\"{}/>\n", pts, s.colour,
                         num(s.width), s.dash.empty() ? "" : " stroke-dasharray=\"" + s.dash + "\"");
      pts.clear();
    };
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      if (!pts.empty()) pts += ' ';
      pts += num(px(s.x[i])) + "," + num(py(s.y[i]));
    }
    flush();
  }
  o += "</g>\n";
  if (c.mark) {
    const double mx = px(c.mark->x), my = py(c.mark->y);
    o += fmt::format("<g><circle cx=\"{}\" cy=\"{}\" r=\"7\" fill=\"#d62728\" stroke=\"#000000\" "
                     "stroke-width=\"1.5\"/>\n",
                     num(mx), num(my));
    const bool right_side = mx < left + plot_w * 0.75;
    o += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"14\" font-weight=\"bold\" text-anchor=\"{}\" stroke=\"#ffffff\" "
                     "stroke-width=\"4\" paint-order=\"stroke\">{}</text></g>\n",
                     num(right_side ? mx + 12 : mx - 12), num(my - 10), right_side ? "start" : "end",
                     xml_escape(c.mark->label));
  }

  // Legend under the plot, two columns.
  o += "<g font-size=\"14\">\n";
  const double col_w = plot_w / 2;
  std::size_t k = 0;
  auto slot = [&](std::size_t i, double& x, double& y) {
    x = left + static_cast<double>(i % 2) * col_w;
    y = legend_top + static_cast<double>(i / 2) * row_h;
  };
  for (const auto& s : c.series) {
    double x, y;
    slot(k++, x, y);
    o += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"{}\"{}/>\n",
                     num(x), num(y - 5), num(x + 40), num(y - 5), s.colour, num(std::max(s.width, 2.0)),
                     s.dash.empty() ? "" : " stroke-dasharray=\"" + s.dash + "\"");
    o += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", num(x + 48), num(y), xml_escape(s.label));
  }
  if (c.mark) {
    double x, y;
    slot(k++, x, y);
    o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"6\" fill=\"#d62728\" stroke=\"#000000\"/>\n",
                     num(x + 20), num(y - 5));
    o += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", num(x + 48), num(y), xml_escape(c.mark->label));
  }
  o += "</g>\n<g font-size=\"12\" fill=\"#444444\">\n";
  for (std::size_t i = 0; i < notes.size(); ++i)
    o += fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", num(left),
                     num(notes_top + static_cast<double>(i) * 20), xml_escape(notes[i]));
  o += "</g>\n</svg>\n";
  return o;
}

}  // namespace runsafe::report
