// Issue 23 ("nothing passes by accident, nothing read is overwritten"): each case is a finding of
// the 2026-12-24 reliability review (N1–N4, N9, N10, N12–N18) that held on main 3b6ae66.
// This file: N3 (report never shows a verdict it could not replay) and N4 (no output replaces
// a file the run has read).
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
#include "reliability_helpers.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// N3: report never shows a verdict it could not replay

TEST_CASE("report: a forged user-motion trace without its record shows no verdict and exits 3") {
  const fs::path d = scratch("reportforge");
  const auto c = run_cli(fmt::format("check --teq 0.8 --edition rtri-2006-si-envelope --builtin-plugins --motion {} --json {}", q(test::record(kElc)),
                                     q(d / "um.json")),
                         d);
  REQUIRE(c.rc == 1);  // the true record fails
  // Forge: the verdict and the verdict step say pass (self-consistent: SI 12.19 <= 77.7).
  Trace t = trace_from_json(slurp(d / "um.json"));
  t.response /= 10;
  t.status = "pass";
  t.utilisation = t.response / t.limit;
  t.margin = t.limit - t.response;
  for (auto& s : t.steps)
    if (s.id == "verdict") {
      s.inputs[0].value = t.response;
      s.outputs[0].value = t.utilisation;
      s.outputs[1].value = t.margin;
      s.outputs[2].value = 1.0;
    }
  write(d / "forged.json", to_json(t));
  const auto r = run_cli(fmt::format("report {} --builtin-plugins --no-figure --html {} --md {}", q(d / "forged.json"),
                                     q(d / "f.html"), q(d / "f.md")),
                         d);
  CHECK(r.rc == 3);
  const std::string html = slurp(d / "f.html"), md = slurp(d / "f.md");
  CHECK_THAT(html, Catch::Contains("— NOT VERIFIED</title>"));
  for (const std::string& page : {html, md}) {
    CHECK_THAT(page, !Catch::Contains("PASS"));
    CHECK_THAT(page, !Catch::Contains("pass = yes"));
    CHECK_THAT(page, !Catch::Contains("Recorded verdict"));
  }
  // With the figure (the limit line only: no record given): no check point drawn either.
  const auto fig = run_cli(fmt::format("report {} --builtin-plugins --threads 1 --html {}", q(d / "forged.json"),
                                       q(d / "fig.html")),
                           d);
  CHECK(fig.rc == 3);
  const std::string fhtml = slurp(d / "fig.html");
  CHECK_THAT(fhtml, !Catch::Contains("this check"));
  CHECK_THAT(fhtml, Catch::Contains("No check point: the recorded verdict was not reproduced"));
  // With the record the replay runs and the forgery shows as not reproduced: differences, no table.
  const auto m = run_cli(fmt::format("report {} --builtin-plugins --no-figure --motion {} --html {}", q(d / "forged.json"),
                                     q(test::record(kElc)), q(d / "g.html")),
                         d);
  CHECK(m.rc == 1);
  const std::string g = slurp(d / "g.html");
  CHECK_THAT(g, Catch::Contains("NOT REPRODUCED"));
  CHECK_THAT(g, !Catch::Contains("pass = yes"));
  CHECK_THAT(g, Catch::Contains("steps-withheld"));
  CHECK_THAT(g, Catch::Contains("difference"));
}

TEST_CASE("report: Markdown writes no raw HTML of the title block or the trace") {
  Engine engine(builtin_options());
  const Verdict v = engine.assess(class_request("", "L1"));
  ReportContext c;
  c.title.project = "<script>alert(1)</script> & co";
  const std::string md = report_markdown(v.trace, c);
  CHECK_THAT(md, Catch::Contains("&lt;script&gt;alert(1)&lt;/script&gt; &amp; co"));
  CHECK_THAT(md, !Catch::Contains("<script>"));
}

// ---------------------------------------------------------------------------------------------
// N4: no output replaces a file the run has read

TEST_CASE("outputs: the edition, defaults, ground class and title block read by the run are never replaced") {
  const fs::path d = scratch("clobber");
  fs::copy(test::source_path("provisions"), d / "P", fs::copy_options::recursive);
  fs::copy(test::source_path("ground_classes"), d / "G", fs::copy_options::recursive);
  const std::string base = fmt::format("check --ground G3 --teq 0.8 --builtin-plugins --provisions {} --ground-dir {}",
                                       q(d / "P"), q(d / "G"));
  for (const fs::path& victim : {d / "P" / "rtri-2006-si-design-multibody.yaml", d / "P" / "defaults.yaml",
                                 d / "G" / "G3.yaml", d / "G" / "index.yaml"}) {
    INFO(victim.string());
    REQUIRE(fs::exists(victim));
    const std::string before = slurp(victim);
    const auto r = run_cli(fmt::format("{} --json {}", base, q(victim)), d);
    CHECK(r.rc == 3);
    CHECK_THAT(r.err, Catch::Contains("input of this run"));
    CHECK(slurp(victim) == before);
  }
  // Files of the same folders this run does not read (the catalogs read lazily: the review's own
  // victim, rtri-2006-si-envelope.yaml, is no longer the default edition), a translation, and a
  // new file that later runs would read as an edition or a class: refused as data.
  for (const fs::path& victim : {d / "P" / "rtri-2006-si-envelope.yaml", d / "P" / "rtri-1999-si-sinusoid.yaml",
                                 d / "P" / "translations" / "ja.yaml", d / "P" / "new.yaml", d / "G" / "G4.yaml",
                                 d / "G" / "G9.yaml"}) {
    INFO(victim.string());
    const bool existed = fs::exists(victim);
    const std::string before = existed ? slurp(victim) : std::string();
    const auto r = run_cli(fmt::format("{} --json {}", base, q(victim)), d);
    CHECK(r.rc == 3);
    CHECK_THAT(r.err, Catch::Contains("would be a data file of the directory of"));
    CHECK_THAT(r.err, !Catch::Contains("--ground-dir DIR"));  // no hint as for a missing directory
    CHECK(fs::exists(victim) == existed);
    if (existed) CHECK(slurp(victim) == before);
  }
  // Elsewhere, and beside the data in a kind not read as data, an output is written as before.
  CHECK(run_cli(fmt::format("{} --json {}", base, q(d / "P" / "t.json")), d).rc <= 1);
  CHECK(run_cli(fmt::format("{} --json {}", base, q(d / "G" / "motions" / "t.csv")), d).rc <= 1);
  // The title block of a report.
  const auto c = run_cli(fmt::format("{} --json {}", base, q(d / "t.json")), d);
  REQUIRE((c.rc == 0 || c.rc == 1));
  write(d / "tb.yaml", "project: P\n");
  const auto r = run_cli(fmt::format("report {} --builtin-plugins --provisions {} --ground-dir {} --no-figure "
                                     "--title-block {} --html {}",
                                     q(d / "t.json"), q(d / "P"), q(d / "G"), q(d / "tb.yaml"), q(d / "tb.yaml")),
                         d);
  CHECK(r.rc == 3);
  CHECK(slurp(d / "tb.yaml") == "project: P\n");
}

TEST_CASE("outputs: no output becomes a new module of a --plugin-dir the engine lists lazily") {
  // The review's N4 with a plugin directory: the engine lists the modules of --plugin-dir and
  // loads only the one a request needs, so the directory must be noted as data there too (a trace
  // written as pl/new.so would be offered to dlopen by every later run).
  const fs::path d = scratch("plugin_dir_output");
  fs::create_directories(d / "pl");
  const std::string base = fmt::format("--provisions {} --ground-dir {} --plugin-dir {}",
                                       q(test::source_path("provisions")),
                                       q(test::source_path("ground_classes")), q(d / "pl"));
  for (const std::string& cmd :
       {fmt::format("check --ground G3 --teq 0.8 {} --json {}", base, q(d / "pl" / "new.so")),
        fmt::format("nomogram --ground G3 {} --svg {}", base, q(d / "pl" / "fig.so"))}) {
    INFO(cmd);
    const auto r = run_cli(cmd, d);
    CHECK(r.rc == 3);
    CHECK_THAT(r.err, Catch::Contains("would be a data file of the directory of plugins"));
  }
  CHECK(fs::is_empty(d / "pl"));  // nothing written, no temporary or lock file left behind
  // Beside the modules in a kind not loaded as a module, an output is written as before.
  CHECK(
      run_cli(fmt::format("check --ground G3 --teq 0.8 {} --json {}", base, q(d / "pl" / "t.json")),
              d)
          .rc <= 1);
  CHECK(fs::exists(d / "pl" / "t.json"));
}

TEST_CASE("outputs: identity is taken from the descriptor read (a hard link is the same file)") {
  const fs::path d = scratch("identity");
  write(d / "a.yaml", "x: 1\n");
  fs::create_hard_link(d / "a.yaml", d / "b.yaml");
  clear_noted_files();
  CHECK_THROWS_WITH(read_title_block(d / "a.yaml"), Catch::Contains("x: unknown key"));  // read, then refused
  // The file read is noted by its device and inode: another name of it is refused as an output.
  CHECK_THROWS_WITH(write_output_file(d / "b.yaml", "y: 2\n"), Catch::Contains("input of this run"));
  CHECK(slurp(d / "a.yaml") == "x: 1\n");
  clear_noted_files();
  write_output_file(d / "b.yaml", "y: 2\n");  // not read by this run: written (both names)
  CHECK(slurp(d / "b.yaml") == "y: 2\n");
}

