#pragma once
// What the hostile-input cases (test_safety.cpp, safety/*.cpp) share: short names for the shared
// file helpers, the CLI runner, built-in engine options, a PEER AT2 of the demo motion, the files
// a run left behind, an edited copy of the provisions and its load error, a batch run.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "runsafe/demo.hpp"
#include "runsafe/derive.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/error.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/batch.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/plain_text.hpp"
#include "runsafe/plausibility.hpp"
#include "runsafe/text.hpp"
#include "runsafe/trace.hpp"
#include "runsafe/records.hpp"
#include "../../../plugins/common/limit_block.hpp"
#include "../../../plugins/common/strict_yaml.hpp"
#include "cli_run.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace runsafe {

using Run = test::CliRun;

// This file's short names for the shared file helpers (support/test_files.hpp).
inline const auto& slurp = test::read_file;
// a function, not a reference: the cases call it unqualified beside POSIX ::write (unistd.h), and only a function overloads
inline void write(const fs::path& p, const std::string& text) { test::write_file(p, text); }
inline const auto& q = test::shell_quote;
inline fs::path scratch(const std::string& name) { return test::scratch_dir("safety_tmp", name); }

// Runs `runsafe <args>` (args already shell-quoted); stdout and stderr separately.
inline Run run_cli(const std::string& args, const fs::path& dir) { return test::run_cli_command(args, dir / "stderr.txt"); }

inline EngineOptions builtin_options(const fs::path& provisions = {}) {
  EngineOptions o;
  o.plugin_sources = PluginSources::builtin_only;
  o.provisions_dir = provisions.empty() ? test::source_path("provisions") : provisions;
  o.ground_dir = test::source_path("ground_classes");
  return o;
}

// A PEER AT2 file of the demo motion (in g) with the header's DT replaced by `dt_text`.
inline std::string peer_at2_of_demo(const std::string& dt_text) {
  const Motion d = demo_motion();
  std::string s = fmt::format(
      "PEER NGA STRONG MOTION DATABASE RECORD\nSynthetic, 1/1/2000, Test Station, 360\n"
      "ACCELERATION TIME SERIES IN UNITS OF G\nNPTS= {}, DT= {} SEC\n",
      d.size(), dt_text);
  for (std::size_t i = 0; i < d.size(); ++i)
    s += fmt::format("{:.7E}{}", d.samples()[i] / 9.80665, (i % 5 == 4 || i + 1 == d.size()) ? "\n" : " ");
  return s;
}

// Names in `d` other than the test's own files: temporary or lock files left behind.
inline std::vector<std::string> leftovers(const fs::path& d) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(d)) {
    const std::string n = e.path().filename().string();
    if (n.find(".tmp") != std::string::npos || n.find(".lock") != std::string::npos) v.push_back(n);
  }
  return v;
}

// A copy of the shipped provisions with `edit` applied to the si-envelope edition.
inline fs::path provisions_with(const std::string& name, const std::function<void(std::string&)>& edit) {
  const fs::path d = scratch(name);
  fs::copy(test::source_path("provisions"), d / "prov", fs::copy_options::recursive);
  const fs::path f = d / "prov" / "rtri-2006-si-envelope.yaml";
  std::string y = slurp(f);
  edit(y);
  write(f, y);
  return d / "prov";
}
// The error of loading the whole directory (EditionCatalog::load); the engine, which reads an
// edition when a request uses it, must give the same located error as the request's verdict.
inline std::string load_error(const fs::path& provisions) {
  std::string whole = "loaded without error";
  try {
    (void)EditionCatalog::load(provisions);
  } catch (const InputError& x) {
    whole = x.what();
  } catch (const std::exception& x) {
    whole = std::string("NOT an InputError: ") + x.what();
  }
  Engine e(builtin_options(provisions));
  AssessmentRequest r;
  r.edition = "rtri-2006-si-envelope";
  r.ground_class = "G3";
  r.level = "L1";
  r.teq_s = 0.8;
  const Verdict v = e.assess(r);
  if (v.status != VerdictStatus::error) return "the engine assessed it: " + v.message + " (load: " + whole + ")";
  if (v.message != whole) return "the engine's error differs: " + v.message + " (load: " + whole + ")";
  return whole;
}

// Runs a batch of `csv` (written to dir/sub/in.csv) and returns the run with the CSV output.
inline Run batch_run(const fs::path& dir, const std::string& csv, const std::string& extra = "") {
  fs::create_directories(dir / "sub");
  write(dir / "sub" / "in.csv", csv);
  return run_cli(fmt::format("batch --builtin-plugins -q {} --out-csv {} --out-jsonl {} {}",
                             q(dir / "sub" / "in.csv"), q(dir / "out.csv"), q(dir / "out.jsonl"), extra),
                 dir);
}

}  // namespace runsafe
