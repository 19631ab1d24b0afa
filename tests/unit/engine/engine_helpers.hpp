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
#include "test_files.hpp"  // read_file, write_file
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace runsafe {

inline const fs::path kFixtures = fs::path(RUNSAFE_SOURCE_DIR) / "tests/data/editions";
inline const fs::path kProvisions = fs::path(RUNSAFE_SOURCE_DIR) / "provisions";

// A fixture ground-class directory "GT" with two synthetic design motions (scaled demo motion),
// written with the kernel's own CSV writer and pinned by SHA-256 like the shipped data.
inline fs::path fixture_ground_dir() {
  // One directory per process (ctest may run cases in parallel), removed at exit.
  struct TempDir {
    fs::path path = fs::temp_directory_path() /
                    ("runsafe_test_engine_ground_" + std::to_string(::getpid()));
    TempDir() { fs::remove_all(path); }
    ~TempDir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const TempDir temp;
  const fs::path& dir = temp.path;
  if (fs::exists(dir / "GT.yaml")) return dir;
  fs::create_directories(dir / "motions");
  std::string motions;
  for (int k = 1; k <= 2; ++k) {
    const Motion d = demo_motion();
    std::vector<double> s(d.samples().begin(), d.samples().end());
    for (auto& x : s) x *= (k == 1 ? 1.0 : 1.6);
    const Motion m(s, d.dt());
    const fs::path f = dir / "motions" / ("GT_L1_" + std::to_string(k) + ".csv");
    write_motion_csv(f, m, {{"note", "TEST FIXTURE: scaled demo motion"}});
    motions += "      - {label: M" + std::to_string(k) + ", file: motions/" + f.filename().string() +
               ", sha256: " + sha256_file(f) + "}\n";
  }
  std::ofstream(dir / "GT.yaml")
      << "schema: runsafe-ground-class/1\nid: GT\nname: 'TEST FIXTURE'\ndescription: 'fixture'\n"
         "standard: 'none'\nsource: 'test fixture'\nstatus: 'fixture'\nlevels:\n"
         "  - id: L1\n    description: 'fixture level'\n    source: 'fixture'\n"
         "    spectrum: {damping: 0.05, unit: gal, plateau: 350, tc: 1.4,\n"
         "               falling: {coefficient: 490, exponent: -1},\n"
         "               sources: {plateau: x, tc: x, falling: x}}\n"
         "    motions:\n"
      << motions;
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
