#pragma once
// A temporary ground-class directory of test or benchmark data: one class with one level L1 of a
// fixed spectrum and design motions written with the kernel's own CSV writer, pinned by SHA-256
// like the shipped data. The one copy of that fixture shape: the engine tests (engine_helpers.hpp,
// engine/motions.cpp) and bench/bench_assess.cpp write their classes with it. TEST or BENCHMARK
// INPUT, not design data: the numbers only have to be valid. It needs only the kernel (no Catch2,
// no test-only macros), so a benchmark may include it.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/motion.hpp"

namespace runsafe::test {

/// A fixture ground class: its texts and its L1 design motions.
struct GroundClassFixture {
  std::string id;                               ///< e.g. "GT"
  std::string name, description, source;        ///< the class's name, description, source
  std::string level_description, level_source;  ///< its level L1's
  /// (label, motion) of each design motion, written as motions/<id>_L1_<k>.csv (k from 1)
  std::vector<std::pair<std::string, Motion>> motions;
  std::string note;  ///< the `note` header of every motion file
};

/// Writes `g` into `dir`: <dir>/<id>.yaml (schema runsafe-ground-class/1, status fixture, level L1
/// with the spectrum plateau 350 gal, tc 1.4 s, falling 490/T) and <dir>/motions/<id>_L1_<k>.csv
/// (k from 1), each motion listed with its label and SHA-256.
inline void write_ground_class(const std::filesystem::path& dir, const GroundClassFixture& g) {
  std::filesystem::create_directories(dir / "motions");
  std::string motions;
  for (std::size_t k = 1; k <= g.motions.size(); ++k) {
    const std::string file = g.id + "_L1_" + std::to_string(k) + ".csv";
    const std::filesystem::path f = dir / "motions" / file;
    write_motion_csv(f, g.motions[k - 1].second, {{"note", g.note}});
    motions += "      - {label: " + g.motions[k - 1].first + ", file: motions/" + file +
               ", sha256: " + sha256_file(f) + "}\n";
  }
  std::ofstream(dir / (g.id + ".yaml"))
      << "schema: runsafe-ground-class/1\nid: " << g.id << "\nname: '" << g.name
      << "'\ndescription: '" << g.description << "'\nstandard: 'none'\nsource: '" << g.source
      << "'\nstatus: 'fixture'\nlevels:\n"
      << "  - id: L1\n    description: '" << g.level_description << "'\n    source: '"
      << g.level_source << "'\n"
      << "    spectrum: {damping: 0.05, unit: gal, plateau: 350, tc: 1.4,\n"
         "               falling: {coefficient: 490, exponent: -1},\n"
         "               sources: {plateau: x, tc: x, falling: x}}\n"
         "    motions:\n"
      << motions;
}

/// A folder <system temp>/<name>_<pid> (ctest runs cases in parallel processes), emptied when
/// made and removed when it goes: a function-local static holds one for the whole process.
struct ProcessTempDir {
  std::filesystem::path path;
  explicit ProcessTempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path);
  }
  ProcessTempDir(const ProcessTempDir&) = delete;
  ProcessTempDir& operator=(const ProcessTempDir&) = delete;
  ~ProcessTempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

}  // namespace runsafe::test
