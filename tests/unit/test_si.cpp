// SI: the presets say what their definitions say (checked against spectra computed separately),
// linearity, zero input, time shift by leading zeros, and definition validation.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "runsafe/crest.hpp"
#include "runsafe/demo.hpp"
#include "runsafe/error.hpp"
#include "runsafe/sdof.hpp"
#include "runsafe/si.hpp"
#include "runsafe/signal.hpp"
#include "runsafe/spectrum.hpp"

using namespace runsafe;
using std::numbers::pi;

namespace {
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
// 0.1, 0.11, ..., 2.5 built here, not by period_grid.
std::vector<double> grid_0p1_2p5() {
  std::vector<double> p;
  for (int k = 0; k <= 240; ++k) p.push_back((10 + k) / 100.0);
  return p;
}
double trapezoid(const std::vector<double>& y, double step) {
  double s = 0.0;
  for (std::size_t k = 0; k + 1 < y.size(); ++k) s += 0.5 * step * (y[k] + y[k + 1]);
  return s;
}
}  // namespace

TEST_CASE("presets hold the definitions they are named after") {
  const SiDefinition hs = housner_si();
  CHECK(hs.spectrum == SpectrumKind::PSV);
  CHECK(hs.damping == 0.05);
  CHECK(hs.t1 == 0.1);
  CHECK(hs.t2 == 2.5);
  CHECK(hs.step == 0.01);
  CHECK(hs.normalisation == SiNormalisation::none);
  CHECK(hs.factor() == 1.0);
  CHECK(std::string(hs.display_unit()) == "cm");
  CHECK(housner_si(0.2).damping == 0.2);
  const SiDefinition jp = japanese_si();
  CHECK(jp.spectrum == SpectrumKind::SV);
  CHECK(jp.damping == 0.2);
  CHECK(jp.t1 == 0.1);
  CHECK(jp.t2 == 2.5);
  CHECK(jp.normalisation == SiNormalisation::per_range);
  CHECK(std::abs(jp.factor() - 1.0 / 2.4) < 1e-15);
  CHECK(std::string(jp.display_unit()) == "cm/s");
  CHECK_THAT(jp.describe(), Catch::Contains("1/2.4") && Catch::Contains("SV") &&
                                Catch::Contains("h=0.20"));
  CHECK_THAT(housner_si(0.025).describe(), Catch::Contains("h=0.025"));  // not rounded to 0.03
}

TEST_CASE("jp-si is the mean of SV(h = 0.2) over 0.1-2.5 s, Housner the area under PSV(h = 0.05)") {
  const Motion m = demo_motion();
  const auto periods = grid_0p1_2p5();
  // jp-si: from response_spectrum's SV, trapezoid, divided by the range 2.4 s.
  const Spectrum s20 = response_spectrum(m, periods, 0.20);
  const double jp = trapezoid(s20.sv, 0.01) / 2.4;
  const SiResult r = spectral_intensity(m, japanese_si());
  INFO("jp-si " << r.value_si << " m/s, independent " << jp);
  CHECK(rel(r.value_si, jp) < 1e-12);
  CHECK(std::abs(r.display_value() - 100.0 * r.value_si) < 1e-12);
  // Housner: PSV = ω·max|u| from single-oscillator histories (not the bank), trapezoid.
  std::vector<double> psv;
  for (double T : periods) psv.push_back(2 * pi / T * sdof_response(m, T, 0.05).peaks.displacement);
  const double hs = trapezoid(psv, 0.01);
  const SiResult rh = spectral_intensity(m, housner_si());
  INFO("Housner SI " << rh.value_si << " m, independent " << hs);
  CHECK(rel(rh.value_si, hs) < 1e-12);
  // The spectrum overload agrees with the motion overload.
  CHECK(rel(spectral_intensity(response_spectrum(m, periods, 0.05), housner_si()).value_si,
            rh.value_si) < 1e-12);
  // A user definition: SV, h = 0.05, 0.2-2.0 s, ΔT = 0.05, normalised by 1.8 s.
  SiDefinition u;
  u.spectrum = SpectrumKind::SV;
  u.t1 = 0.2;
  u.t2 = 2.0;
  u.step = 0.05;
  u.normalisation = SiNormalisation::per_range;
  std::vector<double> pu;
  for (int k = 0; k <= 36; ++k) pu.push_back(0.2 + 0.05 * k);
  const Spectrum su = response_spectrum(m, pu, 0.05);
  CHECK(rel(spectral_intensity(m, u).value_si, trapezoid(su.sv, 0.05) / 1.8) < 1e-12);
}

TEST_CASE("SI and PV scale linearly with the input, zero input gives zero") {
  const Motion m = demo_motion();
  for (const SiDefinition& d : {housner_si(), japanese_si()}) {
    const double s1 = spectral_intensity(m, d).value_si;
    CHECK(rel(spectral_intensity(scale(m, 3.7), d).value_si, 3.7 * s1) < 1e-12);
    CHECK(rel(spectral_intensity(scale(m, -0.25), d).value_si, 0.25 * s1) < 1e-12);
    CHECK(spectral_intensity(Motion(std::vector<double>(500, 0.0), 0.01), d).value_si == 0.0);
  }
  const StructureModel st{0.8, 0.05};
  const double pv1 = peak_velocity(crest_response(m, st).absolute_acceleration).value_mps;
  const double pv2 = peak_velocity(crest_response(scale(m, 3.7), st).absolute_acceleration).value_mps;
  CHECK(rel(pv2, 3.7 * pv1) < 1e-12);
  const Motion z(std::vector<double>(500, 0.0), 0.01);
  CHECK(peak_velocity(crest_response(z, st).absolute_acceleration).value_mps == 0.0);
  const Spectrum sz = response_spectrum(z, {0.1, 1.0, 5.0}, 0.05);
  for (const auto* o : {&sz.sd, &sz.sv, &sz.psv, &sz.psa, &sz.sa})
    for (double x : *o) CHECK(x == 0.0);
}

TEST_CASE("leading zeros (a time shift) change neither SI, PV nor spectra") {
  const Motion m = demo_motion();
  const Motion shifted = zero_pad(m, 777, 0);
  REQUIRE(shifted.t0() < m.t0());
  for (const SiDefinition& d : {housner_si(), japanese_si(), housner_si(0.0)}) {
    const double a = spectral_intensity(m, d).value_si, b = spectral_intensity(shifted, d).value_si;
    CHECK(rel(b, a) < 1e-14);
  }
  const auto periods = grid_0p1_2p5();
  const Spectrum s0 = response_spectrum(m, periods, 0.05), s1 = response_spectrum(shifted, periods, 0.05);
  for (std::size_t k = 0; k < periods.size(); ++k) {
    CHECK(rel(s1.sd[k], s0.sd[k]) < 1e-14);
    CHECK(rel(s1.sv[k], s0.sv[k]) < 1e-14);
    CHECK(rel(s1.sa[k], s0.sa[k]) < 1e-14);
  }
  const StructureModel st{1.2, 0.05};
  const PvResult p0 = peak_velocity(crest_response(m, st).absolute_acceleration);
  const PvResult p1 = peak_velocity(crest_response(shifted, st).absolute_acceleration);
  CHECK(rel(p1.value_mps, p0.value_mps) < 1e-14);
  CHECK(std::abs(p1.time - p0.time) < 1e-9);  // same absolute time of the peak
}

TEST_CASE("SI definitions are validated with the reason") {
  SiDefinition d = housner_si();
  d.spectrum = SpectrumKind::SA;
  CHECK_THROWS_WITH(d.validate(), Catch::Contains("PSV or SV"));
  d = housner_si(-0.1);
  CHECK_THROWS_WITH(d.validate(), Catch::Contains("damping"));
  d = housner_si();
  d.step = 0.07;
  CHECK_THROWS_WITH(d.validate(), Catch::Contains("does not divide"));
  d = housner_si();
  d.t1 = 3.0;
  CHECK_THROWS_WITH(d.validate(), Catch::Contains("T1"));
  d = housner_si();
  d.rule = "simpson";
  CHECK_THROWS_WITH(d.validate(), Catch::Contains("trapezoid"));
  // A spectrum on another grid or damping is refused, not silently integrated.
  const Motion m = demo_motion();
  CHECK_THROWS_WITH(spectral_intensity(response_spectrum(m, {0.1, 0.2}, 0.05), housner_si()),
                    Catch::Contains("grid"));
  CHECK_THROWS_WITH(spectral_intensity(response_spectrum(m, grid_0p1_2p5(), 0.02), housner_si()),
                    Catch::Contains("damping"));
}

TEST_CASE("SI of a slowly ramped long sinusoid matches the steady-state closed form") {
  // domain-facts §2.1: SV amplitude of a steady sine A·sin Ωt is AΩ/√((ω²−Ω²)² + (2hωΩ)²).
  // With h = 0.2 and a slow ramp, the peak of u̇ is the steady-state amplitude.
  const double dt = 0.005, A = 1.0, f = 1.25, W = 2 * pi * f, Tr = 40.0, Tend = 100.0;
  const auto n = static_cast<std::size_t>(Tend / dt) + 1;
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dt * i;
    a[i] = A * (t < Tr ? std::pow(std::sin(0.5 * pi * t / Tr), 2) : 1.0) * std::sin(W * t);
  }
  std::vector<double> sv;
  for (double T : grid_0p1_2p5()) {
    const double w = 2 * pi / T;
    sv.push_back(A * W / std::hypot(w * w - W * W, 2 * 0.2 * w * W));
  }
  const double expect = trapezoid(sv, 0.01) / 2.4;
  const double got = spectral_intensity(Motion(a, dt), japanese_si()).value_si;
  INFO("SI " << got << " m/s, closed form " << expect);
  CHECK(std::abs(got / expect - 1.0) < 1e-3);
}
