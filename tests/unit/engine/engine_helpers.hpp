#pragma once
// What the engine cases (test_engine.cpp and the engine/ files split from it) share: the fixture
// editions and provisions, the fixture ground class "GT" (one directory per process), the engine
// options on them and a request of GT L1.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "runsafe/crest.hpp"
#include "runsafe/demo.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/si.hpp"
#include "runsafe/signal.hpp"
#include "ground_fixture.hpp"  // write_ground_class, ProcessTempDir
#include "test_files.hpp"      // read_file, write_file
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace runsafe {

inline const fs::path kFixtures = fs::path(RUNSAFE_SOURCE_DIR) / "tests/data/editions";
inline const fs::path kProvisions = fs::path(RUNSAFE_SOURCE_DIR) / "provisions";

// A fixture ground-class directory "GT" with two synthetic design motions (scaled demo motion),
// written with the kernel's own CSV writer and pinned by SHA-256 like the shipped data
// (ground_fixture.hpp). One directory per process (ctest may run cases in parallel), removed at exit.
inline fs::path fixture_ground_dir() {
  static const test::ProcessTempDir temp("runsafe_test_engine_ground");
  const fs::path& dir = temp.path;
  if (fs::exists(dir / "GT.yaml")) return dir;
  test::GroundClassFixture g{"GT",      "TEST FIXTURE", "fixture", "test fixture", "fixture level",
                             "fixture", {},             "TEST FIXTURE: scaled demo motion"};
  for (int k = 1; k <= 2; ++k) {
    const Motion d = demo_motion();
    std::vector<double> s(d.samples().begin(), d.samples().end());
    for (auto& x : s) x *= (k == 1 ? 1.0 : 1.6);
    g.motions.emplace_back("M" + std::to_string(k), Motion(s, d.dt()));
  }
  test::write_ground_class(dir, g);
  return dir;
}

inline EngineOptions options(PluginSources src = PluginSources::builtin_only) {
  EngineOptions o;
  o.provisions_dir = kFixtures;
  o.ground_dir = fixture_ground_dir();
  o.plugin_sources = src;
  o.plugin_dirs = {RUNSAFE_BUILD_PLUGIN_DIR};
  return o;
}

inline AssessmentRequest class_request(const std::string& edition, double teq) {
  AssessmentRequest r;
  r.edition = edition;
  r.ground_class = "GT";
  r.level = "L1";
  r.teq_s = teq;
  return r;
}

}  // namespace runsafe
