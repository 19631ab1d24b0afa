// `runsafe derive --sensitivity`: the derivation report shows the car's sensitivity study (its Table
// section, name, SHA-256 and figure); a file without that table is refused; the shipped multibody
// reports carry the section of their car's study (issue 21 item 4).
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "runsafe/derive.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/error.hpp"
#include "runsafe/hash.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

using namespace runsafe;

namespace {

namespace fs = std::filesystem;

const char* const kTable =
    "| variant | E 0.1-0.5 s | D 0.1-0.5 s |\n"
    "|---|---|---|\n"
    "| baseline | 1.00 | 1.00 |\n"
    "| no-stop | 1.19 | 1.20 |\n"
    "| mu-0.2 | 0.99 | 0.98 |\n";

/// A study as scripts/sensitivity-report.py writes it, whose baseline ran `baseline_prefix`.
std::string study_text(const std::string& baseline_prefix, bool with_table = true) {
  std::string s = "# Sensitivity of the multibody SI_L\n\nIntro.\n\n- baseline: `b.yaml` (sha256 0123): `" +
                  baseline_prefix +
                  " --index si --out b.yaml --teq-min 0.5 --teq-max 1 --teq-step 0.25 --curve design`\n"
                  "- no-stop: `n.yaml`, bump_stop_stiffness = 0 N/m\n\n";
  if (with_table)
    s += std::string("## Table\n\nGeometric mean of variant / baseline.\n\n") + kTable +
         "\n![SI_L per variant](study.svg)\n\n";
  s += "## Per T_eq (cm/s)\n\n| T_eq (s) | baseline E |\n|---|---|\n| 0.50 | 138.3 |\n";
  return s;
}

/// A study and its figure in `dir`/study/.
fs::path write_study(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir / "study");
  test::write_file(dir / "study/study.md", text);
  test::write_file(dir / "study/study.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"/>\n");
  return dir / "study/study.md";
}

/// A two-motion rigid-rocking derivation of 3 T_eq (seconds), as in test_derive.cpp.
std::string derive_command(const fs::path& dir, const fs::path& out, const fs::path& study) {
  test::write_file(
      dir / "two.yaml",
      "schema: runsafe-motion-set/1\nid: two\ntitle: two\nmotions:\n"
      "  - label: kobe\n    kind: record\n    file: kobe1995_jma_kobe_ns/kob.ns\n    units: gal\n"
      "    sha256: 23301e9ec6111d21a61017b97bbdccf942237a2e85895651e3ab749db13d2b3e\n"
      "    stands_in_for: x\n    why: y\n"
      "  - label: hachinohe\n    kind: record\n    file: tokachioki1968_hachinohe_ns/HACHNS.dat\n"
      "    units: gal\n    sha256: 68af422dae52e668471313025dfbbbcebe782b8147afcf9770b0af531314a860\n"
      "    stands_in_for: x\n    why: y\n");
  return "cd '" + dir.string() + "' && '" RUNSAFE_CLI "' derive --motions two.yaml --vehicle rigid-rocking " +
         "--builtin-plugins --records " + test::source_path("data/records").string() + " --template " +
         test::source_path("motion_sets/rtri-2006.template.yaml").string() + " --out " + out.string() +
         " --teq-min 0.5 --teq-max 1.0 --teq-step 0.25 --quiet --sensitivity " + study.string();
}

// what derive_command_line() writes before --index for derive_command()'s run
const std::string kRigidPrefix = "runsafe derive --motions two.yaml --vehicle rigid-rocking --vehicle-config '{}'";

}  // namespace

TEST_CASE("load_sensitivity_study: the Table section, its variants, grid and a figure link relative to the report") {
  const auto dir = test::scratch_dir("derive_tmp", "sensitivity-load");
  const auto file = write_study(dir, study_text(kRigidPrefix));
  const DeriveSensitivity s = load_sensitivity_study(file, dir / "docs/x-report.md");
  CHECK(s.table.find(kTable) != std::string::npos);
  CHECK(s.table.find("Geometric mean of variant / baseline.") == 0);
  CHECK(s.table.find("![") == std::string::npos);      // the figure is linked by the section itself
  CHECK(s.table.find("Per T_eq") == std::string::npos);  // the next section is not copied
  CHECK(s.variants == std::vector<std::string>{"no-stop", "mu-0.2"});
  CHECK(s.grid == "0.5-1 s, step 0.25 s");
  CHECK(s.figure == "../study/study.svg");
  CHECK(s.sha256 == sha256_file(file));
  CHECK(s.baseline_command.rfind(kRigidPrefix + " --index si", 0) == 0);
  const std::string sec = sensitivity_report_section(s, 0.05, "PV");
  CHECK(sec.find("## Sensitivity to the car's assumptions") != std::string::npos);
  CHECK(sec.find(s.table) != std::string::npos);
  CHECK(sec.find("(../study/study.svg)") != std::string::npos);
  CHECK(sec.find(s.sha256) != std::string::npos);
  CHECK(sec.find("0.5-1 s, step 0.25 s (this edition: step 0.05 s)") != std::string::npos);
  CHECK(sec.find("2 variants, each changing one vehicle parameter: no-stop and mu-0.2.") != std::string::npos);
  CHECK(sec.find("PV_L was not varied") != std::string::npos);
}

TEST_CASE("load_sensitivity_study refuses a file without the table, without variants or without its figure") {
  const auto dir = test::scratch_dir("derive_tmp", "sensitivity-refuse");
  const auto report = dir / "r-report.md";
  const auto none = write_study(dir / "a", study_text(kRigidPrefix, false));
  CHECK_THAT(test::thrown_message<Error>([&] { load_sensitivity_study(none, report); }),
             Catch::Contains(none.string()) && Catch::Contains("no \"## Table\" section"));
  std::string only_baseline = study_text(kRigidPrefix);
  for (const char* row : {"| no-stop | 1.19 | 1.20 |\n", "| mu-0.2 | 0.99 | 0.98 |\n"})
    only_baseline.erase(only_baseline.find(row), std::string(row).size());
  const auto lone = write_study(dir / "b", only_baseline);
  CHECK_THAT(test::thrown_message<Error>([&] { load_sensitivity_study(lone, report); }),
             Catch::Contains("line 8") && Catch::Contains("no table with a baseline row and a variant row"));
  const auto figureless = write_study(dir / "c", study_text(kRigidPrefix));
  fs::remove(dir / "c/study/study.svg");
  CHECK_THAT(test::thrown_message<Error>([&] { load_sensitivity_study(figureless, report); }),
             Catch::Contains("its figure") && Catch::Contains("does not exist"));
  CHECK_THAT(test::thrown_message<Error>([&] { load_sensitivity_study(dir / "nope.md", report); }),
             Catch::Contains("cannot read"));
}

TEST_CASE("derive --sensitivity puts the study's table and figure into the report and records the option") {
  const auto dir = test::scratch_dir("derive_tmp", "sensitivity-cli");
  const auto study = write_study(dir, study_text(kRigidPrefix));
  REQUIRE(std::system(derive_command(dir, "ed.yaml", "study/study.md").c_str()) == 0);
  const std::string report = test::read_file(dir / "ed-report.md");
  CHECK(report.find("## Sensitivity to the car's assumptions") != std::string::npos);
  CHECK(report.find(kTable) != std::string::npos);
  CHECK(report.find("](study/study.svg)") != std::string::npos);
  CHECK(report.find("`study/study.md` (SHA-256 " + sha256_file(study) + ")") != std::string::npos);
  CHECK(report.find("(this edition: step 0.25 s)") != std::string::npos);
  const auto ed = load_edition(dir / "ed.yaml");
  std::string command;
  for (const auto& [k, v] : ed.provenance)
    if (k == "command") command = v;
  CHECK_THAT(command, Catch::Contains(" --sensitivity study/study.md"));
  CHECK_THAT(test::read_file(dir / "ed.yaml"), Catch::Contains("#   " + command + "\n"));  // the header's too

  // refused before anything is written: no table; a baseline of another car
  const auto bad = write_study(dir / "bad", study_text(kRigidPrefix, false));
  const auto other = write_study(dir / "other", study_text("runsafe derive --motions two.yaml --vehicle multibody --vehicle-config '{}'"));
  for (const auto& [f, msg] : {std::pair{bad, "no \"## Table\" section"}, std::pair{other, "not of this derivation's motion set and car"}}) {
    const int rc = std::system((derive_command(dir, "never.yaml", f) + " 2> err.txt").c_str());
    CHECK(WEXITSTATUS(rc) == 3);
    CHECK_THAT(test::read_file(dir / "err.txt"), Catch::Contains(msg));
    CHECK_FALSE(fs::exists(dir / "never.yaml"));
    CHECK_FALSE(fs::exists(dir / "never-report.md"));
  }
}

TEST_CASE("the shipped 2006 multibody derivation reports carry their car's sensitivity study") {
  for (const char* car : {"multibody", "japanese-type"}) {
    const std::string study = std::string("docs/derived/sensitivity-") + car + ".md";
    for (const char* e : {"si-envelope", "si-design", "pv-alternative", "pv-relative"}) {
      const std::string name = std::string("rtri-2006-") + e + "-" + car;
      INFO(name);
      const auto ed = load_edition(test::source_path("provisions/" + name + ".yaml"));
      std::string command;
      for (const auto& [k, v] : ed.provenance)
        if (k == "command") command = v;
      CHECK_THAT(command, Catch::Contains(" --sensitivity " + study + " "));
      const auto report_file = test::source_path("docs/derived/" + name + "-report.md");
      const std::string report = test::read_file(report_file);
      // the study as shipped now: a regenerated study makes the reports stale until re-derived
      const DeriveSensitivity s = load_sensitivity_study(test::source_path(study), report_file);
      CHECK(report.find("## Sensitivity to the car's assumptions") != std::string::npos);
      CHECK(report.find(s.table) != std::string::npos);
      CHECK(report.find("`" + study + "` (SHA-256 " + s.sha256 + ")") != std::string::npos);
      CHECK(report.find(std::string("](sensitivity-") + car + ".svg)") != std::string::npos);
    }
  }
}
