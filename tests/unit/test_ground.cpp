// Ground classes: the shipped catalog (spectra, provenance, motions, hashes), the not-shipped
// errors, and the malformed-YAML corpus under tests/data/ground_bad/.
#include <algorithm>
#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <cstring>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <string>

#include "runsafe/error.hpp"
#include "runsafe/generator.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"
#include "test_files.hpp"
#include "test_support.hpp"
#include "../../kernel/src/ground/motion_file_internal.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

fs::path shipped_dir() {
  return test::source_path("ground_classes");
}

// This file's short name for the shared helper (support/test_files.hpp).
const auto& slurp = test::read_file;

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "<no error>";
}

// The design-motion CSV's number as read before its fast path: trimmed, one '+', from_chars.
bool reference_number(std::string_view s, double& v) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
}

// Same acceptance and the same bits (sign of zero included) as the reference; a failure names the
// text (no assertion per number: half a million of them stay fast under the sanitizers too).
void check_same_number(const std::string& s) {
  double a = 1.25, b = 1.25;
  const bool ra = parse_motion_number(s, a), rb = reference_number(s, b);
  if (ra != rb || (ra && std::memcmp(&a, &b, sizeof a) != 0))
    FAIL(std::setprecision(17) << '"' << s << "\": fast path " << (ra ? "accepts" : "refuses") << " " << a << ", from_chars "
              << (rb ? "accepts" : "refuses") << " " << b);
}

}  // namespace

TEST_CASE("shipped catalog: G0-G5 with L1 and L2-II, provenance flagged unverified") {
  const auto cat = GroundCatalog::load(shipped_dir());
  REQUIRE(cat.ids() == std::vector<std::string>{"G0", "G1", "G2", "G3", "G4", "G5"});
  for (const auto& g : cat.classes()) {
    INFO(g.id);
    CHECK(g.status == DataStatus::transcribed_unverified);
    for (const auto& l : g.levels) CHECK(l.status == DataStatus::transcribed_unverified);
    CHECK(g.standard.find("2012") != std::string::npos);
    CHECK(g.file_sha256 == sha256_file(g.file));
    REQUIRE(g.level_ids() == std::vector<std::string>{"L1", "L2-II"});
    for (const auto& l : g.levels) {
      CHECK(l.target.damping == 0.05);
      CHECK(l.motions.size() == 3);
      CHECK(!l.generated_by.empty());
      CHECK(l.generated_by.find(std::to_string(l.seed)) != std::string::npos);
      // Every present coefficient has a source text.
      CHECK(l.coefficient_sources.size() >= 3);
    }
  }
}

TEST_CASE("shipped spectra are continuous at their corner periods to 0.5 %") {
  const auto cat = GroundCatalog::load(shipped_dir());
  for (const auto& g : cat.classes())
    for (const auto& l : g.levels) {
      INFO(g.id << " " << l.id << " " << l.target.formula());
      CHECK(l.target.max_corner_jump() <= 0.005);
      CHECK(l.target.discontinuity_reason.empty());
      // sa() is continuous across each corner (left and right limits agree).
      for (double t : {l.target.tb, l.target.tc}) {
        if (t <= 0.0) continue;
        const double left = l.target.sa(t * (1 - 1e-9)), right = l.target.sa(t * (1 + 1e-9));
        CHECK(std::abs(left - right) / right <= 0.005);
      }
    }
}

TEST_CASE("shipped values match domain-facts §4.1 at sample periods (gal)") {
  const auto cat = GroundCatalog::load(shipped_dir());
  // Independent re-evaluation of the transcribed formulas (domain-facts.md §4.1).
  CHECK(cat.at("G3").level("L1").target.sa_in_unit(0.1) == Approx(744 * std::pow(0.1, 0.44)));
  CHECK(cat.at("G3").level("L1").target.sa_in_unit(1.0) == Approx(350));
  CHECK(cat.at("G3").level("L1").target.sa_in_unit(2.0) == Approx(490 / 2.0));
  CHECK(cat.at("G5").level("L1").target.sa_in_unit(1.5) == Approx(400));
  CHECK(cat.at("G5").level("L1").target.sa_in_unit(2.0) == Approx(640 / 2.0));
  CHECK(cat.at("G0").level("L2-II").target.sa_in_unit(0.05) == Approx(1650));
  CHECK(cat.at("G0").level("L2-II").target.sa_in_unit(1.0) == Approx(750));
  CHECK(cat.at("G2").level("L2-II").target.sa_in_unit(0.1) ==
        Approx(6401.95 * std::pow(0.1, 0.65)));
  CHECK(cat.at("G4").level("L2-II").target.sa_in_unit(2.0) ==
        Approx(2006.02 * std::pow(2.0, -1.137)));
  // sa() is in m/s².
  CHECK(cat.at("G3").level("L1").target.sa(1.0) == Approx(3.5));
  // G0 L1 corner: resolved to continuity (0.1506 s) and the file says why.
  const auto& g0 = cat.at("G0").level("L1");
  CHECK(g0.target.tb == Approx(0.1506));
  bool explained = false;
  for (const auto& [k, v] : g0.coefficient_sources)
    if (k == "tb")
      explained = v.find("0.2 s") != std::string::npos && v.find("slip") != std::string::npos;
  CHECK(explained);
}

TEST_CASE("L2 is an alias of L2-II, L2-I, G6, G7 and unknown ids give clear errors") {
  const auto cat = GroundCatalog::load(shipped_dir());
  CHECK(&cat.at("G3").level("L2") == &cat.at("G3").level("L2-II"));
  const std::string l2i = message_of([&] { cat.at("G3").level("L2-I"); });
  CHECK(l2i.find("not in the shipped data") != std::string::npos);
  CHECK(l2i.find("docs/ground-classes.md") != std::string::npos);
  for (const char* id : {"G6", "G7"}) {
    const std::string m = message_of([&] { cat.at(id); });
    INFO(m);
    CHECK(m.find("not in the shipped data") != std::string::npos);
    CHECK(m.find("RUNSAFE_GROUND_DIR") != std::string::npos);
  }
  CHECK(cat.classes_not_shipped().size() == 2);
  CHECK(cat.levels_not_shipped().size() == 1);
  // The knowledge is data (ground_classes/index.yaml): a directory without an index knows no G6,
  // and the kernel source names none of these ids.
  const auto plain = GroundCatalog::load(test::source_path("tests/data/ground_ok"));
  CHECK(message_of([&] { plain.at("G6"); }).find("unknown ground class 'G6'") != std::string::npos);
  const std::string code = test::read_file(test::source_path("kernel/src/ground/ground.cpp")) +
                           test::read_file(test::source_path("kernel/src/ground/ground_file.cpp"));
  for (const char* id : {"\"G6\"", "\"G7\"", "\"L2-I\""}) CHECK(code.find(id) == std::string::npos);
  const std::string unk = message_of([&] { cat.at("G9"); });
  CHECK(unk.find("unknown ground class 'G9'") != std::string::npos);
  CHECK(message_of([&] { cat.at("G3").level("L3"); }).find("unknown level 'L3'") !=
        std::string::npos);
}

TEST_CASE("every shipped motion passes its hash and acceptance check") {
  const auto cat = GroundCatalog::load(shipped_dir());
  int n = 0;
  for (const auto& g : cat.classes())
    for (const auto& l : g.levels) {
      const auto ms = l.load_motions();
      REQUIRE(ms.size() == 3);
      const SetAcceptance s = check_set(ms, l.target);
      INFO(g.id << " " << l.id << " mean " << s.mean_min << ".." << s.mean_max);
      CHECK(s.pass);
      CHECK(std::abs(s.mean_min - 1.0) <= 0.10);
      CHECK(std::abs(s.mean_max - 1.0) <= 0.10);
      for (std::size_t i = 0; i < ms.size(); ++i) {
        const Acceptance& a = s.motions[i];
        INFO(l.motions[i].label << " min " << a.min_ratio << " max " << a.max_ratio);
        CHECK(a.min_ratio >= 0.90);
        CHECK(a.max_ratio <= 1.30);
        // Baseline correction: final velocity and displacement near zero (rounding of the file).
        CHECK(std::abs(a.final_velocity) < 1e-4);
        CHECK(std::abs(a.final_displacement) < 1e-3);
        CHECK(ms[i].dt() == 0.01);
        CHECK(ms[i].size() == 4001);
        ++n;
      }
    }
  CHECK(n == 36);
}

TEST_CASE("shipped motion headers record generator, version, seed, target and command") {
  const auto cat = GroundCatalog::load(shipped_dir());
  const auto& l = cat.at("G3").level("L1");
  MotionFileHeader h;
  read_motion_csv(l.motions[0].file, &h);
  CHECK(h.get("generator").find(kGeneratorVersion) != std::string::npos);
  CHECK(h.get("seed") == std::to_string(l.seed));
  CHECK(h.get("target").find("G3 L1") != std::string::npos);
  CHECK(h.get("units") == "time s, acceleration gal");
  CHECK(l.generated_by.find(h.get("command")) == 0);  // the YAML command = file command + --out
}

TEST_CASE("a user directory loads the same way, default_directory honours RUNSAFE_GROUND_DIR") {
  const fs::path ok = test::source_path("tests/data/ground_ok");
  const auto cat = GroundCatalog::load(ok);
  REQUIRE(cat.ids() == std::vector<std::string>{"G3"});
  CHECK(cat.at("G3").level("L1").load_motions().size() == 1);
  ::setenv("RUNSAFE_GROUND_DIR", ok.c_str(), 1);
  CHECK(GroundCatalog::default_directory() == ok);
  ::unsetenv("RUNSAFE_GROUND_DIR");
  CHECK(GroundCatalog::default_directory() == shipped_dir());
}

TEST_CASE("malformed ground-class corpus: each file gives its expected message") {
  const fs::path root = test::source_path("tests/data/ground_bad");
  std::vector<fs::path> cases;
  for (const auto& e : fs::directory_iterator(root))
    if (e.is_directory()) cases.push_back(e.path());
  std::sort(cases.begin(), cases.end());
  REQUIRE(cases.size() >= 25);
  for (const auto& dir : cases) {
    std::string expected = slurp(dir / "expected.txt");
    while (!expected.empty() && expected.back() == '\n') expected.pop_back();
    const auto colon = expected.find(": ");
    REQUIRE(colon != std::string::npos);
    const std::string stage = expected.substr(0, colon), text = expected.substr(colon + 2);
    std::string got;
    if (stage == "load") {
      got = message_of([&] { GroundCatalog::load(dir); });
    } else {
      REQUIRE(stage == "motions");
      const auto cat = GroundCatalog::load(dir);
      got = message_of([&] { cat.at("G3").level("L1").load_motions(); });
    }
    INFO(dir.filename().string() << "\n  expected: " << text << "\n  got:      " << got);
    CHECK(got.find(text) != std::string::npos);
  }
}

TEST_CASE("design-motion CSV numbers: the plain-decimal fast path gives from_chars' bits and acceptance") {
  // Every number of every shipped motion file.
  std::size_t plain = 0;
  for (const auto& f : fs::directory_iterator(shipped_dir() / "motions")) {
    const std::string text = slurp(f.path());
    for (std::size_t pos = text.find("t_s,acc_gal\n"); pos != std::string::npos && pos < text.size();) {
      const std::size_t nl = std::min(text.find('\n', pos), text.size());
      const std::string line = text.substr(pos, nl - pos);
      pos = nl + 1;
      if (line == "t_s,acc_gal") continue;
      const auto comma = line.find(',');
      REQUIRE(comma != std::string::npos);
      check_same_number(line.substr(0, comma));
      check_same_number(line.substr(comma + 1));
      plain += 2;
    }
  }
  CHECK(plain > 200000);
  // Plain decimals at and past the path's bounds (19 digits, 2^53, 22 after the point), halfway
  // and near-halfway cases, zeros and signs.
  for (const char* s : {"0", "-0", "+0", "-0.0000", "0.0", "9007199254740992", "9007199254740993", "900719925474099.3",
                        "90071992547409.93", "1234567890123456789", "12345678901234567890", "0.1", "0.3", "2.5",
                        "1.0000000000000000000001", "0.0000000000000000000001", "0.00000000000000000000001",
                        "4503599627370497.5", "1.7976931348623157", "123456789012345.6789", "5e-324", "1e308", "1e309",
                        "inf", "nan", "-", ".", "1.", ".5", "-.5", "1..2", "1.2.3", "--1", "+-1", "-+1", " 1 ",
                        "\t-2.5\r", "0x10", "1e5", "1E5", "12a", "", " "})
    check_same_number(s);
  // Random strings of digits, points, signs, exponents and blanks; random plain decimals of 1-24
  // digits with 0-24 of them after the point.
  std::uint64_t x = 0x9E3779B97F4A7C15ull;
  const auto next = [&x] {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return x;
  };
  const std::string alphabet = "0123456789012345678901234567890123456789.-+e ";
  for (int i = 0; i < 200000; ++i) {
    std::string s;
    if (i % 2 == 0) {
      const int n = 1 + static_cast<int>(next() % 24);
      for (int k = 0; k < n; ++k) s += alphabet[next() % alphabet.size()];
    } else {
      const int n = 1 + static_cast<int>(next() % 24), point = static_cast<int>(next() % (n + 1));
      if (next() % 2) s += '-';
      for (int k = 0; k < n; ++k) {
        if (k == n - point && point > 0) s += (k == 0 ? "0." : ".");
        s += static_cast<char>('0' + next() % 10);
      }
    }
    check_same_number(s);
  }
}
