// Motion validation: bad dt, non-finite samples and too few samples are refused with a message
// that names the offending value; units convert as documented.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "runsafe/error.hpp"
#include "runsafe/motion.hpp"

using namespace runsafe;
using Catch::Contains;

TEST_CASE("dt <= 0 or non-finite is refused, naming the value") {
  const std::vector<double> a = {0.0, 1.0, 0.5};
  CHECK_THROWS_AS(Motion(a, 0.0), Error);
  CHECK_THROWS_WITH(Motion(a, 0.0), Contains("dt") && Contains("got 0"));
  CHECK_THROWS_WITH(Motion(a, -0.01), Contains("dt") && Contains("-0.01"));
  CHECK_THROWS_WITH(Motion(a, std::nan("")), Contains("dt") && Contains("nan"));
  CHECK_THROWS_WITH(Motion(a, std::numeric_limits<double>::infinity()),
                    Contains("dt") && Contains("inf"));
  Provenance p;
  p.source = "rec.txt";
  CHECK_THROWS_WITH(Motion(a, -1.0, AccelUnit::gal, 0.0, p), Contains("rec.txt"));
}

TEST_CASE("NaN or Inf samples are refused, naming the sample and its time") {
  CHECK_THROWS_WITH(Motion({0.0, 1.0, std::nan(""), 2.0}, 0.01),
                    Contains("sample 2") && Contains("0.02") && Contains("nan"));
  CHECK_THROWS_WITH(Motion({0.0, -std::numeric_limits<double>::infinity()}, 0.5),
                    Contains("sample 1") && Contains("-inf"));
  CHECK_THROWS_WITH(Motion({0.0, 1.0}, 0.01, AccelUnit::mps2, std::nan("")),
                    Contains("start time") && Contains("nan"));
}

TEST_CASE("a finite sample that overflows in m/s2 is refused, naming it and its unit") {
  // found by fuzz_eqsig_txt: 2.42e307 g is finite, 2.42e307 x 9.80665 m/s2 is not
  CHECK_THROWS_WITH(Motion({0.0, 2.42e307, 0.4}, 0.01, AccelUnit::g),
                    Contains("sample 1") && Contains("too large") && Contains("g"));
  CHECK_NOTHROW(Motion({0.0, 2.42e307, 0.4}, 0.01, AccelUnit::mps2));
}

TEST_CASE("fewer than 2 samples are refused, naming the count") {
  CHECK_THROWS_WITH(Motion(std::vector<double>{}, 0.01), Contains("at least 2") && Contains("got 0"));
  CHECK_THROWS_WITH(Motion({1.0}, 0.01), Contains("at least 2") && Contains("got 1"));
  CHECK_NOTHROW(Motion({1.0, 2.0}, 0.01));
}

TEST_CASE("units convert to m/s2 and back, PGA and duration") {
  const Motion g({0.1, -0.5, 0.25}, 0.02, AccelUnit::g);
  CHECK(g.samples()[1] == -0.5 * kStandardGravity);
  CHECK(g.pga() == 0.5 * kStandardGravity);
  const auto back = g.samples_in(AccelUnit::g);
  for (std::size_t i = 0; i < back.size(); ++i)
    CHECK(std::abs(back[i] - std::vector<double>{0.1, -0.5, 0.25}[i]) < 1e-16);
  const Motion gal({100.0, -818.0}, 0.02, AccelUnit::gal);
  CHECK(gal.samples()[1] == Approx(-8.18).epsilon(1e-15));
  CHECK(gal.samples_in(AccelUnit::gal)[1] == Approx(-818.0).epsilon(1e-15));
  CHECK(g.duration() == Approx(0.04).epsilon(1e-15));
  CHECK(parse_accel_unit("cm/s^2") == AccelUnit::gal);
  CHECK(parse_accel_unit("M/S2") == AccelUnit::mps2);
  CHECK_THROWS_WITH(parse_accel_unit("kine"), Contains("kine"));
}
