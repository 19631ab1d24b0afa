#pragma once
// What the multibody cases (test_multibody.cpp and the multibody/ files split from it) share:
// the Manchester coach, a ramped sine rail input, the onset of wheel unloading under a ramp, and
// the undamped frequencies of K x = ω² M x.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "linear_modes.hpp"
#include "multibody.hpp"
#include "sinusoid_curve.hpp"
#include "rigid_rocking.hpp"
#include "test_files.hpp"  // read_file, write_file

using std::numbers::pi;

namespace runsafe {

inline const std::string kFile = std::string(RUNSAFE_SOURCE_DIR) + "/vehicles/manchester-coach.yaml";
inline std::string vehicles_dir() { return std::string(RUNSAFE_SOURCE_DIR) + "/vehicles"; }

inline MultibodyParameters coach() {
  return load_vehicle_file(kFile).values;
}

// ü(t) = A sin(2π f t) after a raised-cosine ramp of `ramp` s, for `dur` s.
inline RailMotion sine(double A, double f, double dt, double dur, double ramp = 2.0) {
  RailMotion r;
  r.dt = dt;
  const auto n = static_cast<std::size_t>(std::ceil(dur / dt)) + 1;
  r.acceleration.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * static_cast<double>(i);
    const double w = t < ramp ? 0.5 * (1 - std::cos(pi * t / ramp)) : 1.0;
    r.acceleration[i] = A * w * std::sin(2 * pi * f * t);
  }
  return r;
}

// First time at which ü = −rate·t unloads a wheel (tread and flange force zero) [returns ü].
inline double ramp_onset(const MultibodyModel& m, double rate, double dt = 0.005) {
  RailMotion r;
  r.dt = dt;
  const double amax = 0.8 * m.input().gravity;
  const auto n = static_cast<std::size_t>(amax / rate / dt) + 2;
  r.acceleration.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.acceleration[i] = -rate * dt * static_cast<double>(i);
  MultibodyRunOptions o;
  o.keep_histories = true;  // runs until the car overturns (or the ramp ends)
  const MultibodyRun run = m.run(r, o);
  // the left wheel (s = −1) unloads when the inertial force points to +y; find lift > 1e-6 m
  for (std::size_t i = 0; i < n; ++i)
    if (run.lift_left[i] > 1e-6 || run.lift_right[i] > 1e-6)
      return rate * dt * static_cast<double>(i);
  return -1.0;
}

// Undamped frequencies [Hz] of K x = ω² M x, sorted.
inline std::vector<double> frequencies(const Eigen::MatrixXd& K, const Eigen::VectorXd& M) {
  const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Ks, Eigen::MatrixXd(M.asDiagonal()));
  std::vector<double> f;
  for (int i = 0; i < es.eigenvalues().size(); ++i)
    f.push_back(std::sqrt(std::max(0.0, es.eigenvalues()(i))) / (2 * pi));
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace runsafe
