#pragma once
// What the multibody batch tests (test_batch.cpp, test_plugin_batch.cpp) share: their rail input
// and their bit-for-bit comparison of doubles.
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <vector>

namespace runsafe::test {

/// A sine of amplitude `A` [m/s²] and frequency `f` [Hz] at step `dt` for `dur` s, ramped in over
/// the first 2 s with a half cosine (no step at t = 0 to excite the car on its own).
inline std::vector<double> ramped_sine(double A, double f, double dt, double dur) {
  const auto n = static_cast<std::size_t>(std::ceil(dur / dt)) + 1;
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * static_cast<double>(i);
    const double w = t < 2.0 ? 0.5 * (1 - std::cos(std::numbers::pi * t / 2.0)) : 1.0;
    a[i] = A * w * std::sin(2 * std::numbers::pi * f * t);
  }
  return a;
}

/// Whether `a` and `b` are the same double to the bit (NaNs and signed zeros included).
inline bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace runsafe::test
