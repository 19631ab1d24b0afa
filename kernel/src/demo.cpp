#include "runsafe/demo.hpp"

#include <cmath>
#include <numbers>

#include "runsafe/signal.hpp"

namespace runsafe {

Motion demo_motion() {
  constexpr double dt = 0.01;
  constexpr std::size_t n = 4001;
  constexpr double periods[] = {0.2, 0.35, 0.6, 1.0, 1.7};
  constexpr double weights[] = {0.6, 1.0, 0.9, 0.7, 0.4};
  constexpr double phases[] = {0.3, 1.9, 4.1, 0.8, 2.6};
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * static_cast<double>(i);
    // rise 0–4 s (quadratic), hold 4–14 s, exponential decay after 14 s
    const double env = t < 4.0 ? (t / 4.0) * (t / 4.0) : (t <= 14.0 ? 1.0 : std::exp(-0.25 * (t - 14.0)));
    double s = 0.0;
    for (int k = 0; k < 5; ++k)
      s += weights[k] * std::sin(2.0 * std::numbers::pi * t / periods[k] + phases[k]);
    a[i] = env * s;
  }
  Provenance p;
  p.source = "built-in demo motion (synthetic, not a record)";
  p.format = "built-in";
  Motion m(std::move(a), dt, AccelUnit::mps2, 0.0, std::move(p));
  return scale_to_pga(m, 1.0);
}

}  // namespace runsafe
