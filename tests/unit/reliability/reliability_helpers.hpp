#pragma once
// What the review-finding cases (test_reliability.cpp and the reliability/ files split from it)
// share: short names for the shared file helpers, the CLI runner, a request of class G3, the
// built-in engine options and the El Centro record's name.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "runsafe/batch.hpp"
#include "runsafe/derive_job.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/plausibility.hpp"
#include "runsafe/records.hpp"
#include "runsafe/report.hpp"
#include "runsafe/strict_json.hpp"
#include "runsafe/trace.hpp"
#include "runsafe/units.hpp"
#include "../../../kernel/src/engine/fail_closed.hpp"
#include "cli_run.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace runsafe {

// This file's short names for the shared file helpers (support/test_files.hpp).
inline const auto& slurp = test::read_file;
// a function, not a reference: the cases call it unqualified beside POSIX ::write (unistd.h), and only a function overloads
inline void write(const fs::path& p, const std::string& text) { test::write_file(p, text); }
inline const auto& q = test::shell_quote;
inline fs::path scratch(const std::string& name) { return test::scratch_dir("reliability_tmp", name); }

inline test::CliRun run_cli(const std::string& args, const fs::path& dir) {
  return test::run_cli_command(args, dir / "stderr.txt");
}

inline AssessmentRequest class_request(const std::string& edition, const std::string& level, double teq = 0.8) {
  AssessmentRequest r;
  r.edition = edition;
  r.ground_class = "G3";
  r.level = level;
  r.teq_s = teq;
  return r;
}

inline EngineOptions builtin_options() {
  EngineOptions o;
  o.plugin_sources = PluginSources::builtin_only;
  o.provisions_dir = test::source_path("provisions");
  o.ground_dir = test::source_path("ground_classes");
  return o;
}

inline const char* kElc = "elcentro1940_rsn6_peer/RSN6_IMPVALL.I_I-ELC180-hor1.AT2";

}  // namespace runsafe
