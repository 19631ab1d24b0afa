// Issue 23 ("nothing passes by accident, nothing read is overwritten"): each case is a finding of
// the 2026-12-24 reliability review (N1–N4, N9, N10, N12–N18) that held on main 3b6ae66.
// This file: N2 (time-step slips) and N1 (warnings travel with the verdict); N3, N4 are in
// reliability/replay_and_outputs.cpp, N9, N13, N10, N14, N11, N16 in
// reliability/strict_inputs_bounds.cpp; their shared helpers in reliability/reliability_helpers.hpp.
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
#include "reliability/reliability_helpers.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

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


// The review's N1 (a record in m/s² read as gal) and N2 (a 10x time-step slip) on the two other
// commands that take a site record: compare printed the rows without the warning, and the
// site-record nomogram drew the curve of either record without a word.
TEST_CASE("N1/N2 on compare and the site-record nomogram: the record's warning is shown, a refused time step refused") {
  const fs::path d = scratch("site_record_warnings");
  const fs::path ms2 = elcentro_ms2_text(d);
  const auto c = run_cli(fmt::format("compare --teq 0.8 --level L1 --builtin-plugins --editions rtri-2006-si-envelope "
                                     "--motion {} --motion-units gal",
                                     q(ms2)),
                         d);
  CHECK(c.rc == 0);
  CHECK_THAT(c.out, Catch::Contains("warning   PGA 2.754 gal of elc_ms2.txt is outside the plausible range"));
  const auto n = run_cli(fmt::format("nomogram --builtin-plugins --motion {} --motion-units gal --teq-step 0.1 --svg {}",
                                     q(ms2), q(d / "n.svg")),
                         d);
  CHECK(n.rc == 0);
  CHECK_THAT(n.err, Catch::Contains("note: PGA 2.754 gal of elc_ms2.txt is outside the plausible range"));
  CHECK_THAT(slurp(d / "n.svg"), Catch::Contains("outside the plausible range"));
  // A 10x slip of the stated time step: refused as check refuses it, nothing drawn.
  const fs::path slipped = elcentro_with_dt(d, ".0010");
  const auto s = run_cli(fmt::format("nomogram --builtin-plugins --motion {} --teq-step 0.1 --svg {}", q(slipped),
                                     q(d / "s.svg")),
                         d);
  CHECK(s.rc == 3);
  CHECK_THAT(s.err, Catch::Contains("mean period Tm = 0.0582 s"));
  CHECK_FALSE(fs::exists(d / "s.svg"));
  // A plausible record: no note.
  const auto ok = run_cli(fmt::format("nomogram --builtin-plugins --motion {} --teq-step 0.1 --svg {}",
                                      q(test::record(kElc)), q(d / "ok.svg")),
                          d);
  CHECK(ok.rc == 0);
  CHECK_THAT(ok.err, !Catch::Contains("plausible range") && !Catch::Contains("mean period"));
}
