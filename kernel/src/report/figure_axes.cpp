// The axes of a figure (see runsafe/figure.hpp): ranges around the data, nice ticks, tick labels.
#include "runsafe/figure.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "figure_axes.hpp"

namespace runsafe::figure {

namespace detail {

Range make_range(const Axis& a, double dlo, double dhi, int target) {
  Range r;
  r.log = a.log;
  if (a.log) {
    if (!(dlo > 0) || !std::isfinite(dlo)) dlo = 0.1;
    if (!(dhi > dlo) || !std::isfinite(dhi)) dhi = dlo * 10;
    // The range ends at 1, 2 or 5 × 10^k around the data (not a whole empty decade).
    auto down = [](double v) {
      const double d = std::pow(10.0, std::floor(std::log10(v) + 1e-9));
      return v >= 5 * d * (1 - 1e-9) ? 5 * d : v >= 2 * d * (1 - 1e-9) ? 2 * d : d;
    };
    auto up = [](double v) {
      const double d = std::pow(10.0, std::floor(std::log10(v) - 1e-9));
      return v <= 2 * d * (1 + 1e-9) ? 2 * d : v <= 5 * d * (1 + 1e-9) ? 5 * d : 10 * d;
    };
    double lo = a.min && *a.min > 0 ? *a.min : down(dlo);
    double hi = a.max && *a.max > lo ? *a.max : up(dhi);
    if (!(hi > lo)) hi = lo * 10;
    r.lo = lo;
    r.hi = hi;
    const int d0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9)), d1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    const bool many = d1 - d0 > 3;
    for (int d = d0; d <= d1; ++d)
      for (int k = 1; k <= 9; ++k) {
        const double v = k * std::pow(10.0, d);
        if (v < lo * (1 - 1e-9) || v > hi * (1 + 1e-9)) continue;
        if (k == 1 || (!many && (k == 2 || k == 5)))
          r.ticks.push_back(v);
        else
          r.minor.push_back(v);
      }
    return r;
  }
  if (a.include_zero) dlo = std::min(dlo, 0.0), dhi = std::max(dhi, 0.0);
  if (a.min) dlo = *a.min;
  if (a.max) dhi = *a.max;
  if (!std::isfinite(dlo) || !std::isfinite(dhi)) dlo = 0, dhi = 1;
  if (!(dhi > dlo)) {
    const double d = std::max(1.0, std::fabs(dlo) * 0.1);
    dlo -= a.min ? 0 : d;
    dhi += d;
  }
  r.ticks = nice_ticks(dlo, dhi, target);
  r.step = r.ticks.size() > 1 ? r.ticks[1] - r.ticks[0] : 1.0;
  r.lo = a.min ? *a.min : r.ticks.front();
  r.hi = a.max ? *a.max : r.ticks.back();
  std::erase_if(r.ticks, [&](double t) { return t < r.lo - 1e-9 * r.step || t > r.hi + 1e-9 * r.step; });
  // Minor grid: 5 (or 2 for a 2.5/2 step's leading digit 2) subdivisions.
  const double lead = r.step / std::pow(10.0, std::floor(std::log10(r.step) + 1e-12));
  const int sub = std::fabs(lead - 2.0) < 1e-9 ? 4 : std::fabs(lead - 2.5) < 1e-9 ? 5 : 5;
  if (a.minor_grid)
    for (double t = r.ticks.empty() ? r.lo : r.ticks.front() - r.step; t <= r.hi; t += r.step)
      for (int k = 1; k < sub; ++k) {
        const double v = t + r.step * k / sub;
        if (v > r.lo && v < r.hi) r.minor.push_back(v);
      }
  return r;
}

double to_unit(const Range& r, double v) {
  if (r.log) return std::log(v / r.lo) / std::log(r.hi / r.lo);
  return (v - r.lo) / (r.hi - r.lo);
}

std::string label_of(const Range& r, double v) {
  if (r.log) return fmt::format("{:g}", v);
  return tick_label(v, r.step);
}

void data_range(const Panel& p, bool right, double& xlo, double& xhi, double& ylo, double& yhi, bool xlog, bool ylog) {
  auto take_x = [&](double v) {
    if (std::isfinite(v) && (!xlog || v > 0)) xlo = std::min(xlo, v), xhi = std::max(xhi, v);
  };
  auto take_y = [&](double v) {
    if (std::isfinite(v) && (!ylog || v > 0)) ylo = std::min(ylo, v), yhi = std::max(yhi, v);
  };
  for (const auto& s : p.series) {
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      take_x(s.x[i]);
      if (s.right_axis == right) take_y(s.y[i]);
    }
  }
  for (const auto& r : p.rules) {
    if (r.vertical) take_x(r.value);
    else if (r.right_axis == right) take_y(r.value);
  }
  for (const auto& b : p.bands)
    if (b.right_axis == right) take_y(b.lo), take_y(b.hi);
  if (!right)
    for (const auto& m : p.marks) take_x(m.x), take_y(m.y);
}

}  // namespace detail

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) hi = lo + 1;
  target = std::max(target, 2);
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  static const double kNice[] = {1.0, 2.0, 2.5, 5.0, 10.0};
  std::size_t i = 0;
  while (i + 1 < std::size(kNice) && f > kNice[i]) ++i;
  auto ticks = [&](double step) {
    const double a = std::floor(lo / step + 1e-9), b = std::ceil(hi / step - 1e-9);
    std::vector<double> t;
    for (double k = a; k <= b + 0.5; k += 1.0) t.push_back(k * step);
    if (t.size() < 2) t.push_back((b + 1) * step);
    return t;
  };
  std::vector<double> t = ticks(kNice[i] * mag);
  // A step that wastes more than a seventh of the axis gives way to the next smaller one (0–2.5 s
  // rather than 0–3 s), as long as the ticks stay fewer than twice the target.
  for (std::size_t j = i; j > 0 && (t.back() - t.front()) > 1.15 * (hi - lo); --j) {
    auto u = ticks(kNice[j - 1] * mag);
    if (static_cast<int>(u.size()) - 1 > 2 * target) break;
    t = std::move(u);
  }
  return t;
}

std::string tick_label(double v, double step) {
  int decimals = 0;
  while (decimals < 8 && std::fabs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) >
                             1e-6 * step * std::pow(10.0, decimals))
    ++decimals;
  if (std::fabs(v) < step * 1e-6) v = 0.0;
  std::string s = fmt::format("{:.{}f}", v, decimals);
  if (s.rfind("-", 0) == 0) s = "\u2212" + s.substr(1);  // a true minus sign
  return s;
}

}  // namespace runsafe::figure
