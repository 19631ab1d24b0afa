// Issue 23 ("nothing passes by accident, nothing read is overwritten"): each case is a finding of
// the 2026-12-24 reliability review (N1–N4, N9, N10, N12–N18) that held on main 3b6ae66.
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
#include "../../kernel/src/engine/fail_closed.hpp"
#include "cli_run.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

// This file's short names for the shared file helpers (support/test_files.hpp).
const auto& slurp = test::read_file;
// a function, not a reference: the cases call it unqualified beside POSIX ::write (unistd.h), and only a function overloads
void write(const fs::path& p, const std::string& text) { test::write_file(p, text); }
const auto& q = test::shell_quote;
fs::path scratch(const std::string& name) { return test::scratch_dir("reliability_tmp", name); }

test::CliRun run_cli(const std::string& args, const fs::path& dir) {
  return test::run_cli_command(args, dir / "stderr.txt");
}

AssessmentRequest class_request(const std::string& edition, const std::string& level, double teq = 0.8) {
  AssessmentRequest r;
  r.edition = edition;
  r.ground_class = "G3";
  r.level = level;
  r.teq_s = teq;
  return r;
}

EngineOptions builtin_options() {
  EngineOptions o;
  o.plugin_sources = PluginSources::builtin_only;
  o.provisions_dir = test::source_path("provisions");
  o.ground_dir = test::source_path("ground_classes");
  return o;
}

const char* kElc = "elcentro1940_rsn6_peer/RSN6_IMPVALL.I_I-ELC180-hor1.AT2";

// The El Centro AT2 with its header's DT text replaced (".0100" → `dt`).
fs::path elcentro_with_dt(const fs::path& dir, const std::string& dt) {
  std::string s = slurp(test::record(kElc));
  const auto at = s.find("DT=   .0100");
  REQUIRE(at != std::string::npos);
  s.replace(at, 11, "DT=   " + dt);
  const fs::path p = dir / fmt::format("elc_dt{}.AT2", dt);
  write(p, s);
  return p;
}

// A record in m/s² written as plain text without a unit (the review's elc_ms2.txt).
fs::path elcentro_ms2_text(const fs::path& dir) {
  const Motion m = read_record(test::record(kElc));
  std::string s;
  for (std::size_t i = 0; i < m.size(); ++i) s += fmt::format("{} {}\n", static_cast<double>(i) * m.dt(), m.samples()[i]);
  const fs::path p = dir / "elc_ms2.txt";
  write(p, s);
  return p;
}

// The real records of the project and (when present) of the shared folder, as read for a check.
struct RealRecord {
  fs::path path;
  RecordOptions options;
};
std::vector<RealRecord> real_records() {
  std::vector<RealRecord> v;
  auto add = [&](const fs::path& p, std::optional<AccelUnit> u = {}) {
    RecordOptions o;
    o.unit = u;
    v.push_back({p, o});
  };
  const char* shipped_self_describing[] = {
      "chinohills2008_peer_ngawest2/RSN8883_14383980_13849090.AT2",
      "chinohills2008_peer_ngawest2/RSN8883_14383980_13849360.AT2",
      "chinohills2008_peer_ngawest2/RSN8884_14383980_13873090.AT2",
      "chinohills2008_peer_ngawest2/RSN8884_14383980_13873360.AT2",
      "cosmos_v2_anchorage2018_akbmr/AKBMR--n.1000hyfh.BNZ.--.acc.V2c",
      "elcentro1940_rsn6_peer/RSN6_IMPVALL.I_I-ELC180-hor1.AT2",
      "elcentro1940_rsn6_peer/RSN6_IMPVALL.I_I-ELC270-hor2.AT2",
      "jmacsv_kumamoto2016_uki/Q4149CF2.csv",
      "jmacsv_tottori2000_yonago/AA06EA01.csv",
      "kobe1995_nishiakashi_090_peer/NIS090.AT2"};
  for (const char* r : shipped_self_describing) add(test::record(r));
  // The other components of the JMA csv files (the vertical of Uki has the shortest Tm, 0.191 s).
  for (const char* r : {"jmacsv_kumamoto2016_uki/Q4149CF2.csv", "jmacsv_tottori2000_yonago/AA06EA01.csv"})
    for (const char* c : {"EW", "UD"}) {
      add(test::record(r));
      v.back().options.component = c;
    }
  add(test::record("elcentro1940_ns_jp/ELCNNS.OUT"), AccelUnit::gal);
  add(test::record("eqsig_test_motion/test_motion_dt0p01.txt"), AccelUnit::mps2);
  for (const char* r : {"kobe1995_jma_kobe_ns/kob.ns", "kobe1995_jr_nishiakashi_ns/nisiakas.NS",
                        "kobe1995_jr_takarazuka_ns/takarazu.NS", "kobe1995_jr_takatori_ns/takatori.NS",
                        "kobe1995_osakagas_fukiai_ns/G_FUKIAI.ns", "tokachioki1968_hachinohe_ns/HACHNS.dat"})
    add(test::record(r), AccelUnit::gal);
  if (test::have_shared()) {
    for (const char* r : {"knet_aomori2018_aom008/AOM0081801241951.EW", "knet_aomori2018_aom008/AOM0081801241951.NS",
                          "knet_aomori2018_aom008/AOM0081801241951.UD", "knet_obspy_akt013_1996/test.knet",
                          "kiknet_tohoku2011_tkyh12/TKYH121103111446.EW2",
                          "kiknet_tohoku2011_tkyh12/TKYH121103111446.NS2",
                          "kiknet_tohoku2011_tkyh12/TKYH121103111446.UD2",
                          "northridge1994_rsn1044_peer/RSN1044_DirRot2.AT2",
                          "kobe1995_takatori_090_peer/Kobe_1995_TAK-090.csv",
                          "chichi1999_tcu068_ew/Chi-Chi_1999_TCU068-090.csv"})
      add(test::shared_record(r));
    add(test::shared_record("elcentro1940_ns_osm/elcentro_NS_full.dat"), AccelUnit::g);
    add(test::shared_record("elcentro1940_ns_osm/elcentro_NS_trunc.dat"), AccelUnit::mps2);
  }
  return v;
}

Motion with_dt(const Motion& m, double dt) {
  return Motion(std::vector<double>(m.samples().begin(), m.samples().end()), dt);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// N2: time-step slips inside the dt range

TEST_CASE("time scale: every real record passes, each 10x slip in the dt range is refused") {
  const auto records = real_records();
  REQUIRE(records.size() >= 18);
  std::size_t slips = 0;
  for (const auto& r : records) {
    INFO(r.path.string());
    const Motion m = read_record(r.path, r.options);
    const double tm = record_mean_period(m);
    CHECK(tm >= kMinMeanPeriodWarnS);
    CHECK(tm <= kMaxMeanPeriodWarnS);
    CHECK(record_time_scale_warnings(m, "real").empty());
    // The same samples at a tenth of the time step: refused whenever that dt is still in range.
    const Motion slip = with_dt(m, m.dt() / 10.0);
    if (slip.dt() >= kMinRecordDt) {
      CHECK_THROWS_WITH(record_time_scale_warnings(slip, "slip"), Catch::Contains("mean period Tm"));
      ++slips;
    }
  }
  CHECK(slips >= 14);
}

TEST_CASE("time scale: the 2x, 5x and 10x slips caught, as in docs/security.md's table") {
  // scripts/dt-slip-study.py measured these counts on the same records (34 with the shared ones):
  // Tm < 0.15 s refused, Tm < 0.18 s or Tm x D5-95 < 1.5 s^2 warned.
  const auto records = real_records();
  std::map<int, std::pair<int, int>> caught;  // slip -> (caught, tested)
  std::size_t product_min_record = 0;
  double product_min = 1e300;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    INFO(r.path.string() << " " << r.options.component);
    const Motion m = read_record(r.path, r.options);
    const RecordTimeScale ts = record_time_scale(m);
    if (ts.mean_period_s * ts.significant_duration_s < product_min) {
      product_min = ts.mean_period_s * ts.significant_duration_s;
      product_min_record = i;
    }
    CHECK(record_time_scale_warnings(m, "real").empty());
    for (const int k : {2, 5, 10}) {
      const Motion slip = with_dt(m, m.dt() / k);
      if (slip.dt() < kMinRecordDt) continue;
      ++caught[k].second;
      try {
        if (!record_time_scale_warnings(slip, "slip").empty()) ++caught[k].first;
      } catch (const runsafe::InputError&) {
        ++caught[k].first;
      }
    }
  }
  INFO("smallest Tm x D5-95: " << product_min << " s^2, " << records[product_min_record].path.string());
  CHECK(product_min > kMinTimeScaleProductWarnS2);
  if (test::have_shared()) {
    REQUIRE(records.size() == 34);
    CHECK(product_min == Approx(1.87).margin(0.005));
    CHECK(caught[2] == std::pair{16, 34});
    CHECK(caught[5] == std::pair{33, 33});
    CHECK(caught[10] == std::pair{28, 28});
  }
}

TEST_CASE("time scale: a short, brief record at a slipped dt warns by Tm x D5-95") {
  // JMA Yonago NS: Tm 0.363 s, D5-95 15.2 s at its true 0.01 s; read at 0.005 s Tm 0.18 s is no
  // longer below the Tm band, but Tm x D5-95 = 1.38 s^2 is.
  const Motion m = read_record(test::record("jmacsv_tottori2000_yonago/AA06EA01.csv"));
  const RecordTimeScale ts = record_time_scale(m);
  CHECK(ts.significant_duration_s == Approx(15.2).margin(0.05));
  const auto w = record_time_scale_warnings(with_dt(m, m.dt() / 2.0), "AA06EA01.csv");
  REQUIRE(w.size() == 1);
  CHECK_THAT(w[0], Catch::Contains("times significant duration D5-95") && Catch::Contains("check the time step"));
}

TEST_CASE("time scale: a 2x slip of a short-period record warns, strict makes it an error") {
  // JMA Yonago (Tottori 2000): Tm 0.36 s at its true dt 0.01 s, 0.18 s read at 0.005 s.
  const Motion m = read_record(test::record("jmacsv_tottori2000_yonago/AA06EA01.csv"));
  const Motion slip = with_dt(m, m.dt() / 2.0);
  const auto w = record_time_scale_warnings(slip, "AA06EA01.csv");
  REQUIRE(w.size() == 1);
  CHECK_THAT(w[0], Catch::Contains("check the time step"));
  Engine engine(builtin_options());
  AssessmentRequest r;
  r.teq_s = 0.8;
  r.motion = slip;
  const Verdict v = engine.assess(r);
  REQUIRE((v.status == VerdictStatus::pass || v.status == VerdictStatus::fail));
  CHECK_THAT(v.warnings.at(0), Catch::Contains("mean period"));
  r.strict = true;
  const Verdict s = engine.assess(r);
  CHECK(s.status == VerdictStatus::error);
  CHECK_THAT(s.message, Catch::StartsWith("strict:"));
}

TEST_CASE("time scale: the review's PEER DT= .0010 slip is an error, not a PASS (CLI)") {
  const fs::path d = scratch("dtslip");
  const fs::path p = elcentro_with_dt(d, ".0010");
  const auto r = run_cli(fmt::format("check --teq 0.8 --builtin-plugins --motion {}", q(p)), d);
  CHECK(r.rc == 3);
  CHECK_THAT(r.err, Catch::Contains("mean period Tm"));
  CHECK_THAT(r.out, !Catch::Contains("PASS"));
}

// ---------------------------------------------------------------------------------------------
// N1: warnings travel with the verdict

TEST_CASE("warnings: a unit slip's PGA warning is in the verdict, the trace and its JSON, strict errors") {
  const Motion m = read_record(test::record(kElc));
  // The samples in m/s², declared as gal: 100x too weak.
  Motion slip(std::vector<double>(m.samples().begin(), m.samples().end()), m.dt(), AccelUnit::gal);
  Engine engine(builtin_options());
  AssessmentRequest r;
  r.teq_s = 0.8;
  r.motion = slip;
  const Verdict v = engine.assess(r);
  REQUIRE(v.status == VerdictStatus::pass);
  REQUIRE(v.warnings.size() == 1);
  CHECK_THAT(v.warnings[0], Catch::Contains("check its unit"));
  CHECK(v.trace.warnings == v.warnings);
  const std::string json = to_json(v.trace);
  CHECK_THAT(json, Catch::Contains("\"warnings\": ["));
  CHECK(trace_from_json(json) == v.trace);
  CHECK_THAT(json, !Catch::Contains("\"strict\""));
  r.strict = true;
  const Verdict s = engine.assess(r);
  CHECK(s.status == VerdictStatus::error);
  CHECK(s.warnings == v.warnings);
  CHECK(s.trace.request.strict);
  CHECK(s.trace.request_sha256 != v.trace.request_sha256);
  const Trace back = trace_from_json(to_json(s.trace));
  CHECK(back.request.strict);
  // A replay of the strict trace is strict too.
  CHECK(request_from_trace(back, slip).strict);
  // A clean record carries none.
  AssessmentRequest c;
  c.teq_s = 0.8;
  c.motion = m;
  CHECK(engine.assess(c).warnings.empty());
}

TEST_CASE("warnings: every batch row carries them (CSV column, JSONL member), --strict makes errors") {
  const fs::path d = scratch("batchwarn");
  elcentro_ms2_text(d);
  fs::copy_file(test::record(kElc), d / "elc.AT2");
  write(d / "u.csv", "id,T_eq,ground_class,level,edition,motion,motion_units\nu1,0.8,,,rtri-2006-si-envelope,elc_ms2.txt,gal\n"
                     "e1,0.8,,,rtri-2006-si-envelope,elc.AT2,\n");
  CHECK_THAT(batch_csv_header(), Catch::EndsWith(",note,warnings\n"));
  const auto r = run_cli(fmt::format("batch {} --builtin-plugins --out-csv {} --out-jsonl {}", q(d / "u.csv"),
                                     q(d / "o.csv"), q(d / "o.jsonl")),
                         d);
  CHECK(r.rc == 1);  // e1 fails; u1 is a pass with a warning, by default
  CHECK_THAT(r.err, Catch::Contains("rest on a plausibility warning"));
  const std::string csv = slurp(d / "o.csv");
  std::istringstream lines(csv);
  std::string header, u1, e1;
  std::getline(lines, header);
  std::getline(lines, u1);
  std::getline(lines, e1);
  CHECK_THAT(header, Catch::EndsWith(",note,warnings"));
  CHECK_THAT(u1, Catch::StartsWith("2,u1,pass,"));
  CHECK_THAT(u1, Catch::Contains("PGA 2.754 gal of elc_ms2.txt is outside the plausible range"));
  CHECK_THAT(e1, Catch::StartsWith("3,e1,fail,"));
  CHECK_THAT(e1, Catch::EndsWith(","));  // no warning: an empty last field
  const std::string jsonl = slurp(d / "o.jsonl");
  CHECK_THAT(jsonl, Catch::Contains("\"warnings\":[\"PGA 2.754 gal"));
  CHECK_THAT(jsonl, Catch::Contains("\"warnings\":[]"));
  const auto s = run_cli(fmt::format("batch {} --builtin-plugins --strict --out-csv {}", q(d / "u.csv"), q(d / "s.csv")), d);
  CHECK(s.rc == 1);
  CHECK_THAT(slurp(d / "s.csv"), Catch::Contains("2,u1,error,"));
  CHECK_THAT(slurp(d / "s.csv"), Catch::Contains("3,e1,fail,"));
}

TEST_CASE("warnings: check prints them beside the verdict and on stderr, --strict exits 3") {
  const fs::path d = scratch("checkwarn");
  const fs::path p = elcentro_ms2_text(d);
  const auto r = run_cli(fmt::format("check --teq 0.8 --builtin-plugins --motion {} --motion-units gal", q(p)), d);
  CHECK(r.rc == 0);
  CHECK_THAT(r.out, Catch::Contains("warning   PGA 2.754 gal"));
  CHECK_THAT(r.out, Catch::Contains("--strict"));
  CHECK_THAT(r.err, Catch::Contains("runsafe: warning: PGA 2.754 gal"));
  const auto s =
      run_cli(fmt::format("check --teq 0.8 --builtin-plugins --strict --motion {} --motion-units gal", q(p)), d);
  CHECK(s.rc == 3);
  CHECK_THAT(s.err, Catch::Contains("strict: the pass"));
}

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

// ---------------------------------------------------------------------------------------------
// N9: strict JSON

TEST_CASE("strict JSON: a duplicate key is refused with both positions, depth is bounded unread") {
  try {
    (void)parse_json_strict("{\n  \"a\": 1,\n  \"b\": {\"c\": 2, \"c\": 3}\n}", "x.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.line() == 3);
    CHECK_THAT(std::string(e.what()), Catch::Contains("duplicate key \"c\" (first at line 3, column 9)"));
    CHECK_THAT(std::string(e.what()), Catch::StartsWith("x.json:3: column 17:"));
  }
  // The same key in two objects is fine; escapes and strings with ':' are not keys.
  CHECK(parse_json_strict(R"({"a": {"k": 1}, "b": {"k": "x:y\":"}, "k": [{"k": 1}, {"k": 2}]})", "ok").size() == 3);
  const std::string deep = std::string(100, '[') + std::string(100, ']');
  CHECK_THROWS_WITH(parse_json_strict(deep, "d"), Catch::Contains("nested deeper than 64 levels"));
  JsonLimits small;
  small.max_bytes = 4;
  CHECK_THROWS_WITH(parse_json_strict("[1, 2]", "s", small), Catch::Contains("more than the 4 allowed"));
  CHECK_THROWS_WITH(parse_json_strict("{\"a\": 1", "c"), Catch::Contains("not valid JSON"));
  // A repeated name where JSON is already broken is the syntax error (fuzz_strict_json's finding).
  CHECK_THROWS_WITH(parse_json_strict("{\"k\": 1, \"k\"6313", "f"), Catch::Contains("not valid JSON"));
}

TEST_CASE("strict JSON: a trace with \"status\" twice does not verify as anything") {
  Engine engine(builtin_options());
  const Verdict v = engine.assess(class_request("", "L1"));
  std::string json = to_json(v.trace);
  const auto at = json.find("\"status\": \"");
  REQUIRE(at != std::string::npos);
  json.insert(at, "\"status\": \"pass\", ");
  CHECK_THROWS_WITH(trace_from_json(json), Catch::Contains("duplicate key \"status\""));
  CHECK_THROWS_WITH(derive_part_from_json("{\"a\": 1, \"a\": 2}", "p.json"),
                    Catch::Contains("not a derive part (JSON): column 10: duplicate key \"a\""));
}

// ---------------------------------------------------------------------------------------------
// N13: the title block through the strict loader

TEST_CASE("title block: duplicates, aliases, complex keys and FIFOs are located input errors") {
  const fs::path d = scratch("titleblock");
  write(d / "dup.yaml", "project: A\nproject: B\n");
  CHECK_THROWS_WITH(read_title_block(d / "dup.yaml"), Catch::Contains("dup.yaml:2: project: duplicate key"));
  write(d / "alias.yaml", "project: &x B\nengineer: *x\n");
  CHECK_THROWS_AS(read_title_block(d / "alias.yaml"), InputError);
  write(d / "complex.yaml", "? [a, b]\n: 1\n");
  CHECK_THROWS_AS(read_title_block(d / "complex.yaml"), InputError);
  write(d / "latin1.yaml", "project: caf\xe9\n");
  CHECK_THROWS_WITH(read_title_block(d / "latin1.yaml"), Catch::Contains("UTF-8"));
  REQUIRE(::mkfifo((d / "fifo.yaml").c_str(), 0600) == 0);
  CHECK_THROWS_WITH(read_title_block(d / "fifo.yaml"), Catch::Contains("not a regular file"));
  write(d / "ok.yaml", "project: P\nengineer: E\n");
  TitleBlock given;
  given.engineer = "option wins";
  const TitleBlock t = read_title_block(d / "ok.yaml", given);
  CHECK(t.project == "P");
  CHECK(t.engineer == "option wins");
}

// ---------------------------------------------------------------------------------------------
// N10: plausibility bounds of editions, ground classes and plugin answers

namespace {

// A copy of the shipped provisions (and ground classes) with one text replaced in one file.
EngineOptions edited(const fs::path& d, const std::string& file, const std::string& from, const std::string& to,
                     bool ground = false) {
  fs::copy(test::source_path("provisions"), d / "P", fs::copy_options::recursive);
  fs::copy(test::source_path("ground_classes"), d / "G", fs::copy_options::recursive);
  const fs::path f = (ground ? d / "G" : d / "P") / file;
  std::string s = slurp(f);
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  s.replace(at, from.size(), to);
  write(f, s);
  EngineOptions o = builtin_options();
  o.provisions_dir = d / "P";
  o.ground_dir = d / "G";
  return o;
}

std::string verdict_message(const EngineOptions& o, const std::string& edition) {
  Engine engine(o);
  const Verdict v = engine.assess(class_request(edition, "L1"));
  CHECK(v.status == VerdictStatus::error);
  return v.message;
}

}  // namespace

TEST_CASE("bounds: a gravity in cm/s² under m/s², a table value 1e308, a damping in percent are refused") {
  {
    const fs::path d = scratch("gravity");
    const auto o = edited(d, "rtri-1999-si-sinusoid.yaml", "value: 9.80665", "value: 980.665");
    CHECK_THAT(verdict_message(o, "rtri-1999-si-sinusoid"),
               Catch::Contains("limit.gravity.value: = 980.665") && Catch::Contains("plausible range [9.7"));
  }
  {
    const fs::path d = scratch("table");
    const auto o = edited(d, "rtri-2006-si-envelope.yaml", "77.6994", "1e308");
    CHECK_THAT(verdict_message(o, "rtri-2006-si-envelope"),
               Catch::Contains("limit.values[") && Catch::Contains("outside the plausible range [1"));
  }
  {
    const fs::path d = scratch("damping");
    const auto o = edited(d, "rtri-2006-si-envelope.yaml", "structure: {damping: 0.05}", "structure: {damping: 5}");
    CHECK_THAT(verdict_message(o, "rtri-2006-si-envelope"),
               Catch::Contains("structure.damping: = 5 is outside the plausible range [0, 0.5]"));
  }
}

TEST_CASE("bounds: a ground class's plateau in the wrong unit is refused naming the field and range") {
  const fs::path d = scratch("plateau");
  std::string g3 = slurp(test::source_path("ground_classes/G3.yaml"));
  const auto at = g3.find("plateau: ");
  REQUIRE(at != std::string::npos);
  const auto end = g3.find('\n', at);
  const auto o = edited(d, "G3.yaml", g3.substr(at, end - at), "plateau: 250000", true);
  const std::string m = verdict_message(o, "");
  CHECK_THAT(m, Catch::Contains("'plateau' = 250000 gal") && Catch::Contains("plausible range [20, 10000] gal"));
}

TEST_CASE("bounds: a plugin's finite but absurd limit is an error verdict") {
  LimitEvaluation lim;
  lim.unit = "cm/s";
  for (double v : {1e300, 8913.0, 0.5}) {
    lim.value = v;
    CHECK_THROWS_WITH(engine_detail::check_limit(lim, "p", 0.8, "SI"), Catch::Contains("outside the plausible range"));
  }
  lim.value = 77.7;
  CHECK_NOTHROW(engine_detail::check_limit(lim, "p", 0.8, "SI"));
}

// ---------------------------------------------------------------------------------------------
// N14, N11, N16: a level typo, a deferred _exit(0), no file content in messages

TEST_CASE("level: a typo is an input error naming the levels, not NOT APPLICABLE") {
  Engine engine(builtin_options());
  // ("l1" is L1: ids are matched without regard to case, docs/ground-classes.md; the message
  // names the typo in canonical case)
  for (const char* typo : {"L1x", "l1x", "L3"}) {
    const Verdict v = engine.assess(class_request("", typo));
    CHECK(v.status == VerdictStatus::error);
    CHECK_THAT(v.message, Catch::Contains("unknown level '", Catch::CaseSensitive::No) &&
                              Catch::Contains(fmt::format("{}' of ground class G3", typo), Catch::CaseSensitive::No));
  }
  CHECK(engine.assess(class_request("", "L2")).status !=
        VerdictStatus::error);
}

TEST_CASE("plugins: a FAIL stays exit 1 when the plugin defers _exit(0) to the process's exit") {
#ifdef RUNSAFE_SANITIZE_BUILD
  // cli/main.cpp ends with _Exit only outside the sanitizers (LeakSanitizer reports at exit), so
  // there a deferred _exit(0) still runs: the Release suite runs this check.
  RUNSAFE_SKIP("under ASan/UBSan the CLI returns from main (for LeakSanitizer), so the deferred _exit runs");
#endif
  const fs::path dir = fs::path(RUNSAFE_BINARY_DIR) / "test-plugins-fatal" / "deferred_exit_in_limit";
  RUNSAFE_SKIP_UNLESS(fs::is_directory(dir), "the test plugins are not built (" << dir.string() << ")");
  const fs::path d = scratch("deferred");
  const auto r = run_cli(fmt::format("check --ground G3 --teq 0.8 --edition rtri-2006-si-envelope --plugin-dir {}", q(dir)), d);
  CHECK(r.rc == 1);
  CHECK_THAT(r.out, Catch::Contains("FAIL"));
}

TEST_CASE("batch: --allow-motion-outside never quotes a file outside the CSV's directory") {
  const fs::path d = scratch("outside");
  fs::create_directories(d / "csv");
  write(d / "secret.txt", "root:*:20228:0:99999:7:::\n");
  write(d / "csv" / "s.csv", "id,T_eq,ground_class,level,edition,motion,motion_units\ns1,0.8,,,,../secret.txt,gal\n");
  const auto r = run_cli(fmt::format("batch {} --builtin-plugins --allow-motion-outside --out-csv -", q(d / "csv" / "s.csv")), d);
  CHECK(r.rc == 3);
  CHECK_THAT(r.out + r.err, !Catch::Contains("root:"));
  CHECK_THAT(r.out, Catch::Contains("not a readable record"));
}
