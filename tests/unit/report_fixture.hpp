#pragma once
// Test fixture shared by test_nomogram, test_report, test_verify and test_batch: a temporary
// ground-class directory with two classes whose L1 level has three short synthetic motions, so
// that the tests do not depend on (or wait for) the shipped design motions. The spectra and the
// motions are TEST INPUT, not design data: the numbers only have to be valid.
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <numbers>
#include <sys/wait.h>
#include <unistd.h>
#include <sstream>
#include <string>
#include <vector>

#include "runsafe/engine.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/response_cache.hpp"
#include "test_files.hpp"  // read_file, write_file, scratch_dir
#include "test_support.hpp"

namespace runsafe::test {

/// A fresh, empty folder for `tag` in the suite's scratch area (scratch_dir: under the build tree,
/// removed when the process ends); numbered, so that fixtures alive at once never share one.
inline std::filesystem::path temp_dir(const std::string& tag) {
  static std::atomic<int> made{0};
  return scratch_dir("fixture", fmt::format("{}-{}", tag, ++made));
}

/// The persistent response cache switched on in a fresh temporary directory for the scope of a
/// test (never the user's cache); notes are collected instead of printed. Restores on exit.
struct ScopedResponseCache {
  std::filesystem::path dir = temp_dir("response-cache");
  std::string old;
  bool had_old = false;
  std::vector<std::string> notes;
  ScopedResponseCache() {
    // Inputs noted by earlier tests of this process are files since deleted, whose inode numbers
    // a new cache file may reuse: OutputFile would then refuse it as "an input of this run".
    clear_noted_files();
    if (const char* o = std::getenv("RUNSAFE_CACHE_DIR")) had_old = true, old = o;
    ::setenv("RUNSAFE_CACHE_DIR", dir.c_str(), 1);
    set_response_cache_note_sink([this](const std::string& n) { notes.push_back(n); });
    set_response_cache_enabled(true);
  }
  ~ScopedResponseCache() {
    set_response_cache_enabled(false);
    set_response_cache_note_sink({});
    if (had_old)
      ::setenv("RUNSAFE_CACHE_DIR", old.c_str(), 1);
    else
      ::unsetenv("RUNSAFE_CACHE_DIR");
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  /// The cache files now in the directory.
  std::vector<std::filesystem::path> files() const {
    std::vector<std::filesystem::path> r;
    for (const auto& e : std::filesystem::directory_iterator(dir)) r.push_back(e.path());
    return r;
  }
};

// A decaying multi-sine ground acceleration (gal): deterministic, smooth, about `pga` gal peak.
inline Motion synthetic_motion(double pga, double f0, double dt = 0.01, std::size_t n = 1200) {
  std::vector<double> a(n);
  double peak = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    const double env = (t < 1.0 ? t : 1.0) * std::exp(-0.25 * std::max(0.0, t - 3.0));
    a[i] = env * (std::sin(2 * std::numbers::pi * f0 * t) + 0.6 * std::sin(2 * std::numbers::pi * 2.3 * f0 * t + 0.4) +
                  0.3 * std::sin(2 * std::numbers::pi * 0.45 * f0 * t + 1.1));
    peak = std::max(peak, std::fabs(a[i]));
  }
  for (auto& v : a) v *= pga / peak;
  return Motion(a, dt, AccelUnit::gal, 0.0, Provenance{"synthetic test motion", "test", "", "", "", "", "", "gal", ""});
}

// Writes <dir>/<id>.yaml with an L1 level of three synthetic motions; returns nothing.
inline void write_fixture_class(const std::filesystem::path& dir, const std::string& id, double pga,
                                double f_base) {
  std::filesystem::create_directories(dir / "motions");
  std::string motions;
  for (int k = 0; k < 3; ++k) {
    const std::string name = fmt::format("{}-L1-{}.csv", id, k + 1);
    const auto file = dir / "motions" / name;
    write_motion_csv(file, synthetic_motion(pga * (1.0 + 0.1 * k), f_base * (1.0 + 0.35 * k)),
                     {{"generator", "runsafe test fixture (synthetic multi-sine)"}});
    motions += fmt::format("      - {{label: m{}, file: motions/{}, sha256: {}}}\n", k + 1, name,
                           sha256_file(file));
  }
  const std::string yaml = fmt::format(R"(schema: runsafe-ground-class/1
id: {0}
name: 'Test class {0}'
description: 'test fixture (synthetic), not a design ground class'
standard: 'none (test fixture)'
source: 'runsafe tests/unit/report_fixture.hpp'
status: fixture
levels:
  - id: L1
    description: 'test level'
    source: 'test fixture'
    spectrum:
      damping: 0.05
      unit: gal
      plateau: 300
      tc: 1.4
      falling: {{coefficient: 420, exponent: -1}}
      sources:
        plateau: 'test fixture'
        tc: 'test fixture'
        falling: 'test fixture'
    motions:
{1})",
                                       id, motions);
  write_file(dir / (id + ".yaml"), yaml);
}

// The fixture: ground classes G1 (weaker) and G3 (stronger) and the shipped provisions.
struct Fixture {
  std::filesystem::path root, ground, provisions;
  Fixture() {
    root = temp_dir("h6");
    ground = root / "ground";
    write_fixture_class(ground, "G1", 60.0, 1.6);
    write_fixture_class(ground, "G3", 160.0, 0.9);
    provisions = std::filesystem::path(RUNSAFE_SOURCE_DIR) / "provisions";
  }
  ~Fixture() {
    std::error_code ec;
    std::filesystem::remove_all(root, ec);
  }
  EngineOptions options() const {
    EngineOptions o;
    o.plugin_sources = PluginSources::builtin_only;
    o.provisions_dir = provisions;
    o.ground_dir = ground;
    return o;
  }
  // Command-line options selecting the same data.
  std::string cli_data() const {
    return fmt::format("--builtin-plugins --provisions '{}' --ground-dir '{}'", provisions.string(), ground.string());
  }
};

// Runs a shell command; returns its exit status and stdout (stderr appended when `merge`).
struct Run {
  int code = -1;
  std::string out;
};
inline Run run(const std::string& cmd, bool merge = true) {
  Run r;
  const std::string full = cmd + (merge ? " 2>&1" : "");
  FILE* p = ::popen(full.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

inline AssessmentRequest request(const std::string& edition, const std::string& ground, const std::string& level,
                                 double teq) {
  AssessmentRequest r;
  r.edition = edition;
  r.ground_class = ground;
  r.level = level;
  r.teq_s = teq;
  return r;
}

inline std::string cli() { return std::string("'") + RUNSAFE_CLI + "'"; }

/// The verdict of the default edition for the fixture's G3 at T_eq 0.8 s. It must be decided
/// (pass or fail): the report and verify tests replay it, so an error or "not applicable" here
/// is a failure of the fixture, not something to search around.
inline Verdict decided(Engine& engine) {
  Verdict v = engine.assess(request("", "G3", "L1", 0.8));
  INFO(v.message);
  REQUIRE((v.status == VerdictStatus::pass || v.status == VerdictStatus::fail));
  return v;
}

}  // namespace runsafe::test
