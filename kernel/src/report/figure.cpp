// The figure layer (see runsafe/figure.hpp): layout by a text width model, nice ticks, legends
// outside the plots, labels inside them on opaque boxes placed where they cover the least data.
// Its other parts: the text width model (figure_text.cpp) and the axes (figure_axes.cpp).
#include "runsafe/figure.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <functional>
#include <limits>

#include "figure_axes.hpp"
#include "runsafe/error.hpp"

namespace runsafe::figure {

using namespace detail;

namespace {

std::string n1(double v) { return fmt::format("{:.1f}", v); }

// Text sizes and line heights (user units).
constexpr double kTitle = 19, kSub = 14, kPanelTitle = 15, kAxis = 14, kTick = 13, kLegend = 13,
                 kNote = 12, kLabel = 13;
double line_h(double fs) { return std::ceil(fs * 1.35); }

struct Box {
  double x0, y0, x1, y1;
  bool hits(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// Collects SVG and the box of every text written.
struct Canvas {
  std::string body;
  std::vector<TextBox> boxes;
  std::string family;

  void text(double x, double y, double fs, bool bold, std::string_view anchor, std::string_view fill,
            std::string_view s, bool rotated = false) {
    if (s.empty()) return;
    body += fmt::format("<text x=\"{0}\" y=\"{1}\" font-size=\"{2}\" text-anchor=\"{3}\"{4}{5}{6}>{7}</text>\n",
                        n1(x), n1(y), fs, anchor, bold ? " font-weight=\"bold\"" : "",
                        fill == "#000000" ? std::string() : fmt::format(" fill=\"{}\"", fill),
                        rotated ? fmt::format(" transform=\"rotate(-90 {} {})\"", n1(x), n1(y)) : std::string(),
                        xml_escape(s));
    TextBox b = text_box(s, std::stod(n1(x)), std::stod(n1(y)), fs, bold, anchor, rotated);
    boxes.push_back(std::move(b));
  }
  void boxed_text(double x, double y, double fs, std::string_view anchor, std::string_view fill, std::string_view s,
                  bool bold = false) {
    const TextBox b = text_box(s, x, y, fs, bold, anchor);
    body += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#ffffff\" fill-opacity=\"0.92\" "
                        "stroke=\"#bbbbbb\" stroke-width=\"0.6\" rx=\"2\"/>\n",
                        n1(b.x0 - 3), n1(b.y0 - 2), n1(b.x1 - b.x0 + 6), n1(b.y1 - b.y0 + 4));
    text(x, y, fs, bold, anchor, fill, s);
  }
};

std::string stroke_attrs(const Style& s, double min_width = 0.0) {
  return fmt::format("stroke=\"{}\" stroke-width=\"{}\"{}", s.colour, std::max(s.width, min_width),
                     s.dash.empty() ? "" : " stroke-dasharray=\"" + s.dash + "\"");
}

std::string marker_svg(const Style& s, double x, double y, double r) {
  if (s.marker == "circle")
    return fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"{}\"/>", n1(x), n1(y), r, s.colour);
  if (s.marker == "square")
    return fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>", n1(x - r), n1(y - r),
                       2 * r, 2 * r, s.colour);
  if (s.marker == "triangle")
    return fmt::format("<path d=\"M{} {}L{} {}L{} {}Z\" fill=\"{}\"/>", n1(x), n1(y - r * 1.2), n1(x + r), n1(y + r * 0.8),
                       n1(x - r), n1(y + r * 0.8), s.colour);
  return {};
}

// One legend entry: a line sample (or a dot) and its text lines.
struct Entry {
  Style style;
  bool dot = false, ring = false, band = false;
  std::string fill;
  std::vector<std::string> lines;
  std::string text;
};

std::vector<Entry> legend_entries(const Panel& p) {
  std::vector<Entry> e;
  for (const auto& s : p.series)
    if (!s.label.empty()) e.push_back({s.style, false, false, false, {}, {}, s.label});
  for (const auto& r : p.rules)
    if (r.legend && !r.label.empty()) e.push_back({r.style, false, false, false, {}, {}, r.label});
  for (const auto& m : p.marks)
    if (m.legend && !m.label.empty()) e.push_back({Style{m.colour, 2, "", ""}, true, m.ring, false, {}, {}, m.label});
  return e;
}

constexpr double kSample = 40, kSampleGap = 8, kEntryGap = 22;

// Lays the entries out in columns across `width`; returns the height used.
double layout_legend(std::vector<Entry>& es, double width, std::size_t& columns, double& col_w) {
  if (es.empty()) return 0;
  double widest = 0;
  for (auto& e : es) widest = std::max(widest, text_width(e.text, kLegend));
  col_w = kSample + kSampleGap + widest + kEntryGap;
  columns = std::max<std::size_t>(1, static_cast<std::size_t>(std::floor((width + kEntryGap) / col_w)));
  columns = std::min(columns, es.size());
  if (columns == 1) col_w = width;
  double h = 0;
  for (std::size_t r = 0; r * columns < es.size(); ++r) {
    std::size_t lines = 1;
    for (std::size_t c = 0; c < columns && r * columns + c < es.size(); ++c) {
      auto& e = es[r * columns + c];
      e.lines = wrap_text(e.text, col_w - kSample - kSampleGap - (columns > 1 ? kEntryGap : 0), kLegend);
      lines = std::max(lines, e.lines.size());
    }
    h += static_cast<double>(lines) * line_h(kLegend) + 3;
  }
  return h;
}

void draw_legend(Canvas& cv, std::vector<Entry>& es, double x, double y, double width) {
  std::size_t columns = 1;
  double col_w = width;
  layout_legend(es, width, columns, col_w);
  double row_y = y;
  for (std::size_t r = 0; r * columns < es.size(); ++r) {
    std::size_t lines = 1;
    for (std::size_t c = 0; c < columns && r * columns + c < es.size(); ++c) {
      const auto& e = es[r * columns + c];
      const double ex = x + static_cast<double>(c) * col_w, base = row_y + kLegend;
      const double mid = base - kLegend * 0.33;
      if (e.dot) {
        cv.body += e.ring ? fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"6\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n",
                                        n1(ex + kSample / 2), n1(mid), e.style.colour)
                          : fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"6\" fill=\"{}\" stroke=\"#000000\"/>\n",
                                        n1(ex + kSample / 2), n1(mid), e.style.colour);
      } else {
        cv.body += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" {}/>", n1(ex), n1(mid), n1(ex + kSample),
                               n1(mid), stroke_attrs(e.style, 1.5));
        cv.body += marker_svg(e.style, ex + kSample / 2, mid, 3) + "\n";
      }
      for (std::size_t k = 0; k < e.lines.size(); ++k)
        cv.text(ex + kSample + kSampleGap, base + static_cast<double>(k) * line_h(kLegend), kLegend, false, "start",
                "#000000", e.lines[k]);
      lines = std::max(lines, e.lines.size());
    }
    row_y += static_cast<double>(lines) * line_h(kLegend) + 3;
  }
}

struct PanelGeom {
  double cell_x = 0, cell_w = 0;
  std::vector<std::string> title_lines;
  double left = 0, right = 0, title_h = 0, plot_h = 0, legend_h = 0;
  Range xr, yr, y2r;
  double height() const { return title_h + plot_h + 50 + (legend_h > 0 ? legend_h + 12 : 0) + 14; }
};

}  // namespace

Style series_style(std::size_t i, double width) {
  return Style{kPalette[i % 6], width, kDashes[i % std::size(kDashes)], ""};
}

Rendered render(const Figure& f) {
  if (f.panels.empty()) throw Error("figure: no panel to draw");
  const double W = f.width, outer = 12;
  const int cols = std::max(1, std::min<int>(f.columns, static_cast<int>(f.panels.size())));
  const double cell_w = (W - 2 * outer) / cols;
  Canvas cv;
  const std::string clip_id = fmt::format("rsfig{:x}", std::hash<std::string>{}(f.title + f.subtitle) & 0xffffff);

  // Title block.
  double y = 14;
  for (const auto& l : wrap_text(f.title, W - 2 * outer, kTitle, true)) {
    y += line_h(kTitle);
    cv.text(W / 2, y, kTitle, true, "middle", "#000000", l);
  }
  for (const auto& l : wrap_text(f.subtitle, W - 2 * outer, kSub)) {
    y += line_h(kSub);
    cv.text(W / 2, y, kSub, false, "middle", "#333333", l);
  }
  y += 14;

  // Panel geometry.
  std::vector<PanelGeom> g(f.panels.size());
  for (std::size_t k = 0; k < f.panels.size(); ++k) {
    const Panel& p = f.panels[k];
    PanelGeom& G = g[k];
    G.cell_x = outer + static_cast<double>(k % cols) * cell_w;
    G.cell_w = cell_w;
    G.plot_h = p.height > 0 ? p.height : f.panel_height;
    double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
    data_range(p, false, xlo, xhi, ylo, yhi, p.x.log, p.y.log);
    G.yr = make_range(p.y, ylo, yhi, std::max(3, static_cast<int>(G.plot_h / 50)));
    if (p.y2) {
      double a = 1e300, b = -1e300, c = 1e300, d = -1e300;
      data_range(p, true, a, b, c, d, p.x.log, p.y2->log);
      G.y2r = make_range(*p.y2, c, d, std::max(3, static_cast<int>(G.plot_h / 50)));
    }
    double ytw = 0, y2tw = 0;
    for (double t : G.yr.ticks) ytw = std::max(ytw, text_width(label_of(G.yr, t), kTick));
    if (p.y2)
      for (double t : G.y2r.ticks) y2tw = std::max(y2tw, text_width(label_of(G.y2r, t), kTick));
    G.left = 6 + line_h(kAxis) + 6 + ytw + 8;
    G.right = p.y2 ? 8 + y2tw + 6 + line_h(kAxis) + 6 : 24;
    const double plot_w = cell_w - G.left - G.right;
    G.xr = make_range(p.x, xlo, xhi, std::max(3, static_cast<int>(plot_w / 75)));
    // The last x tick label is centred on the plot's right edge: keep it on the canvas.
    if (!G.xr.ticks.empty())
      G.right = std::max(G.right, text_width(label_of(G.xr, G.xr.ticks.back()), kTick) / 2 + 4);
    G.title_lines = wrap_text(p.title, cell_w - 8, kPanelTitle, true);
    G.title_h = static_cast<double>(G.title_lines.size()) * line_h(kPanelTitle) + (G.title_lines.empty() ? 0 : 6);
  }

  // Panels of one column share their margins, so that their plot areas line up.
  for (int c = 0; c < cols; ++c) {
    double left = 0, right = 0;
    for (std::size_t k = static_cast<std::size_t>(c); k < g.size(); k += static_cast<std::size_t>(cols))
      left = std::max(left, g[k].left), right = std::max(right, g[k].right);
    for (std::size_t k = static_cast<std::size_t>(c); k < g.size(); k += static_cast<std::size_t>(cols))
      g[k].left = left, g[k].right = right;
  }
  if (!f.shared_legend)
    for (std::size_t k = 0; k < g.size(); ++k) {
      auto es = legend_entries(f.panels[k]);
      std::size_t c;
      double w;
      g[k].legend_h = layout_legend(es, g[k].cell_w - 6 - g[k].right, c, w);
    }

  // Panels, row by row.
  for (std::size_t row0 = 0; row0 < f.panels.size(); row0 += static_cast<std::size_t>(cols)) {
    double row_h = 0;
    for (std::size_t k = row0; k < std::min(f.panels.size(), row0 + cols); ++k) row_h = std::max(row_h, g[k].height());
    for (std::size_t k = row0; k < std::min(f.panels.size(), row0 + cols); ++k) {
      const Panel& p = f.panels[k];
      const PanelGeom& G = g[k];
      const double L = G.cell_x + G.left, T = y + G.title_h, PW = G.cell_w - G.left - G.right, PH = G.plot_h;
      auto X = [&](double v) { return L + PW * to_unit(G.xr, v); };
      auto Y = [&](double v) { return T + PH * (1 - to_unit(G.yr, v)); };
      auto Y2 = [&](double v) { return T + PH * (1 - to_unit(G.y2r, v)); };
      for (std::size_t i = 0; i < G.title_lines.size(); ++i)
        cv.text(G.cell_x + 4, y + line_h(kPanelTitle) * static_cast<double>(i + 1) - 4, kPanelTitle, true, "start",
                "#000000", G.title_lines[i]);
      // Bands, grid.
      cv.body += fmt::format("<clipPath id=\"{}-{}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n",
                             clip_id, k, n1(L), n1(T), n1(PW), n1(PH));
      for (const auto& b : p.bands) {
        auto YY = [&](double v) { return b.right_axis && p.y2 ? Y2(v) : Y(v); };
        const double a = std::clamp(YY(b.hi), T, T + PH), c = std::clamp(YY(b.lo), T, T + PH);
        cv.body += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n", n1(L), n1(a), n1(PW),
                               n1(std::max(c - a, 1.0)), b.fill);
      }
      cv.body += "<g stroke=\"#eeeeee\" stroke-width=\"0.8\">\n";
      for (double v : G.xr.minor) cv.body += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>\n", n1(X(v)), n1(T), n1(T + PH));
      for (double v : G.yr.minor) cv.body += fmt::format("<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\"/>\n", n1(Y(v)), n1(L), n1(L + PW));
      cv.body += "</g>\n<g stroke=\"#cccccc\" stroke-width=\"1\">\n";
      for (double v : G.xr.ticks) cv.body += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>\n", n1(X(v)), n1(T), n1(T + PH));
      for (double v : G.yr.ticks) cv.body += fmt::format("<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\"/>\n", n1(Y(v)), n1(L), n1(L + PW));
      cv.body += "</g>\n";
      for (double v : G.xr.ticks) cv.text(X(v), T + PH + 18, kTick, false, "middle", "#000000", label_of(G.xr, v));
      for (double v : G.yr.ticks) cv.text(L - 7, Y(v) + kTick * 0.35, kTick, false, "end", "#000000", label_of(G.yr, v));
      if (p.y2)
        for (double v : G.y2r.ticks) cv.text(L + PW + 7, Y2(v) + kTick * 0.35, kTick, false, "start", "#000000", label_of(G.y2r, v));
      // Axis labels (wrapped to the plot's size).
      const auto xl = wrap_text(p.x.label, PW, kAxis);
      for (std::size_t i = 0; i < xl.size() && i < 1; ++i) cv.text(L + PW / 2, T + PH + 40, kAxis, false, "middle", "#000000", xl[i]);
      const auto yl = wrap_text(p.y.label, PH, kAxis);
      if (!yl.empty()) cv.text(G.cell_x + 6 + kAxis * 0.8, T + PH / 2, kAxis, false, "middle", "#000000", yl[0], true);
      if (p.y2) {
        const auto y2l = wrap_text(p.y2->label, PH, kAxis);
        if (!y2l.empty())
          cv.text(G.cell_x + G.cell_w - 6 - kAxis * 0.22, T + PH / 2, kAxis, false, "middle", "#000000", y2l[0], true);
      }

      // Data.
      std::vector<std::pair<double, double>> pts;  // screen points, for label placement
      cv.body += fmt::format("<g clip-path=\"url(#{}-{})\" fill=\"none\" stroke-linejoin=\"round\">\n", clip_id, k);
      for (const auto& r : p.rules) {
        if (r.vertical)
          cv.body += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" {3}/>\n", n1(X(r.value)), n1(T), n1(T + PH),
                                 stroke_attrs(r.style));
        else {
          const double yy = r.right_axis && p.y2 ? Y2(r.value) : Y(r.value);
          cv.body += fmt::format("<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\" {3}/>\n", n1(yy), n1(L), n1(L + PW),
                                 stroke_attrs(r.style));
        }
      }
      for (const auto& s : p.series) {
        std::string line, marks;
        auto flush = [&] {
          if (!line.empty()) cv.body += fmt::format("<polyline points=\"{}\" {}/>\n", line, stroke_attrs(s.style));
          line.clear();
        };
        for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
          const bool ok = std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!p.x.log || s.x[i] > 0) &&
                          (!(s.right_axis ? p.y2 && p.y2->log : p.y.log) || s.y[i] > 0);
          if (!ok) {
            flush();
            continue;
          }
          const double sx = X(s.x[i]), sy = s.right_axis && p.y2 ? Y2(s.y[i]) : Y(s.y[i]);
          // Points along the segment too (every ~6 px), so a label is not put across a line
          // between two far-apart vertices.
          if (!line.empty() && !pts.empty()) {
            const auto [px0, py0] = pts.back();
            const int steps = std::min(200, static_cast<int>(std::hypot(sx - px0, sy - py0) / 6.0));
            for (int q = 1; q < steps; ++q)
              pts.emplace_back(px0 + (sx - px0) * q / steps, py0 + (sy - py0) * q / steps);
          }
          if (!line.empty()) line += ' ';
          line += n1(sx) + "," + n1(sy);
          pts.emplace_back(sx, sy);
          if (!s.style.marker.empty()) marks += marker_svg(s.style, sx, sy, 2.8);
        }
        flush();
        if (!marks.empty()) cv.body += marks + "\n";
      }
      cv.body += "</g>\n";
      cv.body += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#000000\" stroke-width=\"1.2\"/>\n",
                             n1(L), n1(T), n1(PW), n1(PH));

      // Labels inside the plot: opaque boxes where they cover the fewest points and no other text.
      std::vector<Box> taken;
      const Box plot{L + 2, T + 2, L + PW - 2, T + PH - 2};
      auto place = [&](const std::vector<std::pair<double, double>>& cands, std::string_view anchor, std::string_view s,
                       std::string_view fill) {
        double best = std::numeric_limits<double>::infinity();
        std::size_t bi = 0;
        for (std::size_t i = 0; i < cands.size(); ++i) {
          const TextBox tb = text_box(s, cands[i].first, cands[i].second, kLabel, false, anchor);
          const Box b{tb.x0 - 3, tb.y0 - 2, tb.x1 + 3, tb.y1 + 2};
          double score = static_cast<double>(i) * 0.01;
          if (b.x0 < plot.x0 || b.x1 > plot.x1 || b.y0 < plot.y0 || b.y1 > plot.y1) score += 1e6;
          for (const auto& o : taken)
            if (b.hits(o)) score += 1e4;
          for (const auto& [px, py] : pts)
            if (px >= b.x0 && px <= b.x1 && py >= b.y0 && py <= b.y1) score += 1;
          if (score < best) best = score, bi = i;
        }
        if (best >= 1e6) return false;  // does not fit inside: the legend carries it
        cv.boxed_text(cands[bi].first, cands[bi].second, kLabel, anchor, fill, s);
        const TextBox tb = text_box(s, cands[bi].first, cands[bi].second, kLabel, false, anchor);
        taken.push_back({tb.x0 - 4, tb.y0 - 3, tb.x1 + 4, tb.y1 + 3});
        return true;
      };
      for (const auto& m : p.marks) {
        const double mx = X(m.x), my = Y(m.y);
        cv.body += m.ring ? fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"8\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\"/>\n",
                                        n1(mx), n1(my), m.colour)
                          : fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"7\" fill=\"{}\" stroke=\"#000000\" stroke-width=\"1.5\"/>\n",
                                        n1(mx), n1(my), m.colour);
        taken.push_back({mx - 9, my - 9, mx + 9, my + 9});
      }
      for (const auto& m : p.marks) {
        if (m.label.empty()) continue;
        const double mx = X(m.x), my = Y(m.y);
        std::vector<std::pair<double, double>> c;
        for (double dy : {-14.0, 26.0, -38.0, 50.0, -62.0})
          for (double dx : {14.0, -14.0}) c.emplace_back(mx + dx, my + dy);
        // right of the point for dx > 0 (anchor start), left for dx < 0 (anchor end): two passes
        std::vector<std::pair<double, double>> right, left;
        for (const auto& q : c) (q.first > mx ? right : left).push_back(q);
        const double wr = text_width(m.label, kLabel);
        if (mx + 14 + wr + 6 < plot.x1 ? !place(right, "start", m.label, "#000000") : true)
          place(left, "end", m.label, "#000000");
      }
      for (const auto& r : p.rules) {
        if (r.label.empty() || r.legend) continue;
        std::vector<std::pair<double, double>> c;
        if (r.vertical) {
          const double xx = X(r.value);
          for (double dy = 18; dy < PH; dy += 18) c.emplace_back(xx + 4, T + dy);
          place(c, "start", r.label, r.style.colour == "#666666" ? "#333333" : r.style.colour);
        } else {
          const double yy = r.right_axis && p.y2 ? Y2(r.value) : Y(r.value);
          for (double xx = L + PW - 6; xx > L + 40; xx -= 60) c.emplace_back(xx, yy - 5), c.emplace_back(xx, yy + 16);
          place(c, "end", r.label, r.style.colour);
        }
      }
      for (const auto& b : p.bands) {
        if (b.label.empty()) continue;
        auto YY = [&](double v) { return b.right_axis && p.y2 ? Y2(v) : Y(v); };
        const double mid = (YY(b.lo) + YY(b.hi)) / 2 + kLabel * 0.35;
        std::vector<std::pair<double, double>> c;
        for (double xx = L + PW - 6; xx > L + 40; xx -= 40) c.emplace_back(xx, mid);
        place(c, "end", b.label, "#333333");
      }
      if (!f.shared_legend) {
        auto es = legend_entries(p);
        draw_legend(cv, es, G.cell_x + 6, T + PH + 52, G.cell_w - 6 - G.right);
      }
    }
    y += row_h;
  }

  if (f.shared_legend) {
    std::vector<Entry> es;  // every panel's entries, each label once
    for (const auto& p : f.panels)
      for (auto& e : legend_entries(p))
        if (std::none_of(es.begin(), es.end(), [&](const Entry& x) { return x.text == e.text; }))
          es.push_back(std::move(e));
    std::size_t c;
    double w;
    const double h = layout_legend(es, W - 2 * outer - 12, c, w);
    draw_legend(cv, es, outer + 6, y, W - 2 * outer - 12);
    y += h + 12;
  }
  for (const auto& n : f.notes)
    for (const auto& l : wrap_text(n, W - 2 * outer - 12, kNote)) {
      y += line_h(kNote);
      cv.text(outer + 6, y, kNote, false, "start", "#444444", l);
    }
  const double H = std::ceil(y + 16);

  Rendered out;
  out.width = W;
  out.height = H;
  out.text_boxes = std::move(cv.boxes);
  const std::string name = f.aria_label.empty() ? f.title : f.aria_label;
  out.svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out.svg += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\"{3} "
      "font-family=\"DejaVu Sans, Noto Sans CJK JP, sans-serif\" role=\"img\" aria-label=\"{2}\">\n"
      "<title>{2}</title>\n<rect x=\"0\" y=\"0\" width=\"{0}\" height=\"{1}\" fill=\"#ffffff\"/>\n",
      n1(W), n1(H), xml_escape(name), f.lang.empty() ? std::string() : fmt::format(" xml:lang=\"{}\"", f.lang));
  out.svg += cv.body;
  out.svg += "</svg>\n";
  return out;
}

}  // namespace runsafe::figure
