// Strong-motion record readers: every third-party record (dt, npts, PGA, metadata against the
// source's own table, data/records/README.md) and a corpus of malformed inputs written here (never
// copies of the records), each with the expected message and line. Shipped records
// (data/records/) always run; records that may not be redistributed are read from ../shared and
// their cases are CTest skips without it.
#include <algorithm>
#include <array>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <malloc.h>
#include <new>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>

#include "runsafe/error.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/records.hpp"
#include "test_files.hpp"  // read_file
#include "test_support.hpp"

using runsafe::AccelUnit;
using runsafe::InputError;
using runsafe::Motion;
using runsafe::RecordOptions;
using runsafe::test::record;
using runsafe::test::shared_record;

namespace {

/// Peak of |a| in `unit` and its signed value.
double signed_peak(const Motion& m, AccelUnit unit) {
  const auto v = m.samples_in(unit);
  double best = 0.0;
  for (double x : v)
    if (std::abs(x) > std::abs(best)) best = x;
  return best;
}

struct Expect {
  const char* file;
  const char* format;
  double dt;
  std::size_t npts;
  AccelUnit unit;    // unit of the README's PGA column
  double pga;        // signed where the README gives a sign, else |PGA|
  double tol;        // absolute, in `unit` (the README's rounding)
  bool signed_pga;
};

/// Checks a record against its table row; `shipped`: data/records/, else ../shared/records.
void check_record(const Expect& e, const RecordOptions& o = {}, bool shipped = true) {
  INFO(e.file);
  const auto path = shipped ? record(e.file) : shared_record(e.file);
  const Motion m = runsafe::read_record(path, o);
  CHECK(runsafe::detect_record_format(path) == e.format);
  CHECK(m.provenance().format == e.format);
  CHECK(m.dt() == Approx(e.dt).epsilon(1e-12));
  CHECK(m.size() == e.npts);
  if (e.signed_pga)
    CHECK(signed_peak(m, e.unit) == Approx(e.pga).margin(e.tol));
  else
    CHECK(std::abs(signed_peak(m, e.unit)) == Approx(e.pga).margin(e.tol));
  CHECK(m.provenance().sha256 == runsafe::sha256_file(path));
  CHECK(m.provenance().source == path.string());
}

/// Parses `text` with `format`, expecting an InputError on `line` whose message contains `what`.
void expect_error(const std::string& text, const std::string& format, std::size_t line,
                  const std::string& what, RecordOptions o = {}) {
  INFO(format << " input:\n" << text);
  o.format = format;
  try {
    runsafe::parse_record(text, "bad.rec", o);
    FAIL("accepted a malformed " << format << " input");
  } catch (const InputError& err) {
    INFO(err.what());
    CHECK(err.file() == "bad.rec");
    CHECK(err.line() == line);
    CHECK(std::string(err.what()).find(what) != std::string::npos);
    CHECK(std::string(err.what()).find(fmt::format("bad.rec{}", line ? ":" + std::to_string(line) : "")) == 0);
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// PEER AT2
// ---------------------------------------------------------------------------------------------

TEST_CASE("PEER AT2: NGA-West2 and old headers reproduce the README table") {
  const std::array<Expect, 7> recs = {{
      {"chinohills2008_peer_ngawest2/RSN8883_14383980_13849090.AT2", "peer-at2", 0.005, 16396,
       AccelUnit::g, 0.0957, 5e-5, false},
      {"chinohills2008_peer_ngawest2/RSN8883_14383980_13849360.AT2", "peer-at2", 0.005, 16396,
       AccelUnit::g, 0.1598, 5e-5, false},
      {"chinohills2008_peer_ngawest2/RSN8884_14383980_13873090.AT2", "peer-at2", 0.005, 16596,
       AccelUnit::g, 0.2605, 5e-5, false},
      {"chinohills2008_peer_ngawest2/RSN8884_14383980_13873360.AT2", "peer-at2", 0.005, 16596,
       AccelUnit::g, 0.1309, 5e-5, false},
      {"kobe1995_nishiakashi_090_peer/NIS090.AT2", "peer-at2", 0.01, 4096, AccelUnit::g, -0.5027,
       5e-5, true},
      {"elcentro1940_rsn6_peer/RSN6_IMPVALL.I_I-ELC180-hor1.AT2", "peer-at2", 0.01, 5372,
       AccelUnit::g, 0.2808, 5e-5, false},
      {"elcentro1940_rsn6_peer/RSN6_IMPVALL.I_I-ELC270-hor2.AT2", "peer-at2", 0.01, 5346,
       AccelUnit::g, 0.2107, 5e-5, false},
  }};
  for (const auto& e : recs) check_record(e);
}

TEST_CASE("PEER AT2: RSN1044 (not redistributable) reproduces the README table") {
  RUNSAFE_REQUIRE_SHARED();
  check_record({"northridge1994_rsn1044_peer/RSN1044_DirRot2.AT2", "peer-at2", 0.02, 2000,
                AccelUnit::g, 0.6972, 5e-5, false},
               {}, false);
  // A rotated PEER record states no azimuth: a component request is refused, not guessed.
  RecordOptions ns;
  ns.component = "NS";
  CHECK_THROWS_WITH(
      runsafe::read_record(shared_record("northridge1994_rsn1044_peer/RSN1044_DirRot2.AT2"), ns),
      Catch::Contains("the file does not state its component"));
}

TEST_CASE("PEER AT2: metadata from line 2 and samples in m/s2 with g = 9.80665") {
  const Motion m =
      runsafe::read_record(record("chinohills2008_peer_ngawest2/RSN8883_14383980_13849090.AT2"));
  CHECK(m.provenance().station == "Anaheim - Lakeview & Riverdale");
  CHECK(m.provenance().component == "90");
  CHECK(m.provenance().event == "14383980, 7/29/2008");
  // First value of the file: 8.6900441E-08 g.
  CHECK(m.samples()[0] == Approx(8.6900441e-08 * 9.80665).epsilon(1e-12));
  const Motion old = runsafe::read_record(record("kobe1995_nishiakashi_090_peer/NIS090.AT2"));
  CHECK(old.provenance().station == "NISHI-AKASHI");
  CHECK(old.provenance().component == "090 (CUE)");
  CHECK(old.provenance().event == "KOBE 01/16/95 2046");
  CHECK(old.provenance().notes.find("old header") != std::string::npos);
}

TEST_CASE("PEER AT2: component option is checked against the file's azimuth") {
  RecordOptions o;
  o.component = "NS";
  CHECK(
      runsafe::read_record(record("chinohills2008_peer_ngawest2/RSN8883_14383980_13849360.AT2"), o)
          .size() == 16396);
  try {
    runsafe::read_record(record("chinohills2008_peer_ngawest2/RSN8883_14383980_13849090.AT2"), o);
    FAIL("NS accepted for an azimuth-90 record");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("holds '90' (EW)") != std::string::npos);
  }
}

namespace {
const std::string kAt2Head =
    "PEER NGA STRONG MOTION DATABASE RECORD\n"
    "Synthetic, 1/1/2000, Test Station, 360\n"
    "ACCELERATION TIME SERIES IN UNITS OF G\n";
}

TEST_CASE("PEER AT2: synthetic files in both header styles") {
  const Motion a = runsafe::parse_record(kAt2Head + "NPTS=      7, DT=   .0200 SEC\n"
                                                    "  .1E-01 -.2E-01  .3E-01  .4E-01  .5E-01\n"
                                                    " -.6E+00  .7E-01\n",
                                         "syn.AT2");
  CHECK(a.provenance().format == "peer-at2");
  CHECK(a.size() == 7);
  CHECK(a.dt() == 0.02);
  CHECK(a.pga() == Approx(0.6 * 9.80665));
  // Old style, CRLF line ends, numbers run together in fixed-width columns.
  const Motion b = runsafe::parse_record(
      "PEER NGA STRONG MOTION DATABASE RECORD\r\nKOBE 01/16/95 2046, X, 000\r\n"
      "ACCELERATION TIME HISTORY IN UNITS OF G\r\n3    0.0100    NPTS, DT\r\n"
      "  0.1E-03-0.2E-03  0.3E-03\r\n",
      "old.AT2");
  CHECK(b.size() == 3);
  CHECK(b.dt() == 0.01);
  CHECK(b.samples()[1] == Approx(-0.2e-3 * 9.80665));
}

TEST_CASE("PEER AT2: malformed inputs are rejected with file, line and reason") {
  const std::string good4 = "NPTS=      4, DT=   .0100 SEC\n";
  expect_error(kAt2Head + good4 + " .1 .2 .3\n", "peer-at2", 5, "file ends after 3 values; NPTS = 4");
  expect_error(kAt2Head + good4 + " .1 .2 .3 .4\n .5\n", "peer-at2", 6,
               "more values than NPTS = 4 (line 4): value 5");
  expect_error(kAt2Head + good4 + " .1 .2\n .3 abc\n", "peer-at2", 6,
               "value 2 on the line: expected a number, got \"abc\"");
  expect_error(kAt2Head + "NPTS=      4\n .1 .2 .3 .4\n", "peer-at2", 4, "missing time step");
  expect_error(kAt2Head + "NPTS=      4, DT=  0.0 SEC\n .1 .2 .3 .4\n", "peer-at2", 4,
               "DT: expected a time step > 0");
  expect_error(kAt2Head + "NPTS=   x4, DT=  0.01 SEC\n .1 .2 .3 .4\n", "peer-at2", 4,
               "NPTS: expected an integer >= 2, got \"x4\"");
  expect_error(kAt2Head + "4 0.01\n .1 .2 .3 .4\n", "peer-at2", 4,
               "expected \"NPTS= n, DT= dt SEC\" or \"n dt NPTS, DT\"");
  expect_error("PEER NGA STRONG MOTION DATABASE RECORD\nx, y, z\n", "peer-at2", 2,
               "file ends in the header");
  expect_error("PEER NGA STRONG MOTION DATABASE RECORD\nx, y, 090\n"
               "VELOCITY TIME SERIES IN UNITS OF CM/SEC\nNPTS= 2, DT= .01 SEC\n1 2\n",
               "peer-at2", 3, "expected an acceleration record");
  expect_error(kAt2Head + good4 + " .1 .2 .3 1e999\n", "peer-at2", 5, "expected a number");
  RecordOptions gal;
  gal.unit = AccelUnit::gal;
  expect_error(kAt2Head + good4 + " .1 .2 .3 .4\n", "peer-at2", 3, "the file gives values in g",
               gal);
}

// ---------------------------------------------------------------------------------------------
// NIED K-NET / KiK-net
// ---------------------------------------------------------------------------------------------

namespace {
/// The "Max. Acc. (gal)" value as printed in the file's header (read here independently).
std::string header_max_acc(const std::filesystem::path& p) {
  std::FILE* f = std::fopen(p.string().c_str(), "rb");
  REQUIRE(f);
  char buf[256];
  std::string out;
  while (std::fgets(buf, sizeof buf, f)) {
    const std::string l(buf);
    if (l.rfind("Max. Acc. (gal)", 0) == 0) {
      out = l.substr(15);
      out.erase(0, out.find_first_not_of(' '));
      out.erase(out.find_last_not_of(" \r\n") + 1);
      break;
    }
  }
  std::fclose(f);
  return out;
}
}  // namespace

// NIED K-NET/KiK-net files may not be redistributed (data/records/README.md): ../shared only.
TEST_CASE("K-NET/KiK-net: README table, header Max. Acc. to 3 decimals, metadata") {
  RUNSAFE_REQUIRE_SHARED();
  struct K {
    const char* file;
    std::size_t npts;
    double pga_gal;  // README
    double tol;
    const char* station;
    const char* comp;
  };
  const std::array<K, 7> recs = {{
      {"knet_aomori2018_aom008/AOM0081801241951.NS", 13800, 36.19, 0.005, "AOM008", "NS"},
      {"knet_aomori2018_aom008/AOM0081801241951.EW", 13800, 30.25, 0.005, "AOM008", "EW"},
      {"knet_aomori2018_aom008/AOM0081801241951.UD", 13800, 18.63, 0.005, "AOM008", "UD"},
      {"knet_obspy_akt013_1996/test.knet", 5900, 4.383, 0.0005, "AKT013", "EW"},
      {"kiknet_tohoku2011_tkyh12/TKYH121103111446.NS2", 30000, 157.2, 0.05, "TKYH12", "NS"},
      {"kiknet_tohoku2011_tkyh12/TKYH121103111446.EW2", 30000, 105.9, 0.05, "TKYH12", "EW"},
      {"kiknet_tohoku2011_tkyh12/TKYH121103111446.UD2", 30000, 65.46, 0.005, "TKYH12", "UD"},
  }};
  for (const auto& k : recs) {
    check_record({k.file, "knet", 0.01, k.npts, AccelUnit::gal, k.pga_gal, k.tol, false}, {},
                 false);
    const auto path = shared_record(k.file);
    const Motion m = runsafe::read_record(path);
    CHECK(fmt::format("{:.3f}", m.pga() * 100.0) == header_max_acc(path));
    CHECK(m.provenance().station == k.station);
    CHECK(m.provenance().component == k.comp);
    CHECK(m.provenance().event.find("origin ") == 0);
    CHECK(m.provenance().notes.find("mean") != std::string::npos);
    // The mean is removed: the samples average to zero.
    double s = 0.0;
    for (double x : m.samples()) s += x;
    CHECK(std::abs(s / static_cast<double>(m.size())) < 1e-9);
  }
  const Motion m = runsafe::read_record(shared_record("knet_aomori2018_aom008/AOM0081801241951.NS"));
  CHECK(m.provenance().event == "origin 2018/01/24 19:51:00, M6.2");
  const Motion kik = runsafe::read_record(shared_record("kiknet_tohoku2011_tkyh12/TKYH121103111446.NS2"));
  CHECK(kik.provenance().notes.find("KiK-net ASCII, Dir. 4 (surface)") == 0);
}

TEST_CASE("K-NET: without mean removal the raw scaled counts are kept") {
  RUNSAFE_REQUIRE_SHARED();
  RecordOptions o;
  o.nied_remove_mean = false;
  const auto path = shared_record("knet_aomori2018_aom008/AOM0081801241951.NS");
  const Motion raw = runsafe::read_record(path, o);
  // First count of the file: 2579; scale 7845/8223790 gal.
  CHECK(raw.samples()[0] == Approx(2579.0 * 7845.0 / 8223790.0 * 0.01).epsilon(1e-12));
  CHECK(raw.provenance().notes.find("NOT removed") != std::string::npos);
}

namespace {
std::string knet_text(const std::string& scale = "3920(gal)/6170801", const std::string& dur = "1",
                      const std::string& fs = "4Hz", const std::string& dir = "N-S") {
  return "Origin Time       2000/01/01 00:00:00\n"
         "Lat.              35.0\nLong.             135.0\nDepth. (km)       10\nMag.              5.0\n"
         "Station Code      TST001\nStation Lat.      35.1\nStation Long.     135.1\n"
         "Station Height(m) 5\nRecord Time       2000/01/01 00:00:10\n"
         "Sampling Freq(Hz) " + fs + "\nDuration Time(s)  " + dur + "\nDir.              " + dir +
         "\nScale Factor      " + scale + "\nMax. Acc. (gal)   0.001\n"
         "Last Correction   2000/01/01 00:00:10\nMemo.             \n";
}
}  // namespace

TEST_CASE("K-NET: synthetic file: scale, mean removal, dt from the sampling frequency") {
  const Motion m = runsafe::parse_record(knet_text("100(gal)/10") + "  1  2  3  6\n", "syn.NS");
  CHECK(m.provenance().format == "knet");
  CHECK(m.dt() == 0.25);
  // counts × 10 gal = 10, 20, 30, 60; mean 30 -> -20, -10, 0, 30 gal.
  const auto v = m.samples_in(AccelUnit::gal);
  REQUIRE(v.size() == 4);
  CHECK(v[0] == Approx(-20.0));
  CHECK(v[3] == Approx(30.0));
  RecordOptions ew;
  ew.component = "EW";
  expect_error(knet_text() + "1 2 3 4\n", "knet", 0, "holds 'NS'", ew);
}

TEST_CASE("K-NET: malformed inputs are rejected with file, line and reason") {
  expect_error(knet_text() + "1 2 3\n", "knet", 18, "file ends after 3 values; Duration Time(s) x "
                                                     "Sampling Freq = 4 expected");
  expect_error(knet_text() + "1 2 3 4\n5\n", "knet", 19, "more values than Duration Time(s) x "
                                                         "Sampling Freq = 4");
  expect_error(knet_text() + "1 2\n3 4.5\n", "knet", 19,
               "value 2 on the line: expected an integer count, got \"4.5\"");
  expect_error(knet_text("") + "1 2 3 4\n", "knet", 14, "\"Scale Factor\" has no value");
  expect_error(knet_text("3920/6170801") + "1 2 3 4\n", "knet", 14,
               "expected \"<num>(gal)/<den>\"");
  expect_error(knet_text("3920(gal)/0") + "1 2 3 4\n", "knet", 14, "with numbers > 0");
  expect_error(knet_text("3920(gal)/1", "1", "fast") + "1 2 3 4\n", "knet", 11,
               "Sampling Freq(Hz): expected e.g. \"100Hz\"");
  expect_error(knet_text("3920(gal)/1", "-1") + "1 2 3 4\n", "knet", 12,
               "Duration Time(s): expected a duration > 0");
  expect_error(knet_text("3920(gal)/1", "1", "4Hz", "X-Y") + "1 2 3 4\n", "knet", 13,
               "Dir.: expected N-S, E-W, U-D or 1-6");
  std::string no_scale = knet_text();
  no_scale.replace(no_scale.find("Scale Factor"), 12, "Scale Fudge ");
  expect_error(no_scale + "1 2 3 4\n", "knet", 14, "expected header line \"Scale Factor  <value>\"");
  expect_error(knet_text().substr(0, 120), "knet", 6, "file ends in the header");
}

// ---------------------------------------------------------------------------------------------
// JMA csv
// ---------------------------------------------------------------------------------------------

TEST_CASE("JMA csv: README table, components, metadata") {
  struct J {
    const char* file;
    const char* comp;
    double pga_gal;
    const char* station;
    const char* time;
  };
  const std::array<J, 4> recs = {{
      {"jmacsv_tottori2000_yonago/AA06EA01.csv", "NS", -280.2, "EA0", "2000 10 06 13 30 10"},
      {"jmacsv_tottori2000_yonago/AA06EA01.csv", "EW", 219.1, "EA0", "2000 10 06 13 30 10"},
      {"jmacsv_kumamoto2016_uki/Q4149CF2.csv", "NS", 327.0, "9CF", "2016 04 14 21 26 20"},
      {"jmacsv_kumamoto2016_uki/Q4149CF2.csv", "EW", -280.8, "9CF", "2016 04 14 21 26 20"},
  }};
  for (const auto& j : recs) {
    RecordOptions o;
    o.component = j.comp;
    check_record({j.file, "jma-csv", 0.01, 30000, AccelUnit::gal, j.pga_gal, 0.05, true}, o);
    const Motion m = runsafe::read_record(record(j.file), o);
    CHECK(m.provenance().component == j.comp);
    CHECK(m.provenance().station == j.station);
    CHECK(m.provenance().event == std::string("initial time ") + j.time);
  }
  // Default component is NS.
  const Motion d = runsafe::read_record(record("jmacsv_tottori2000_yonago/AA06EA01.csv"));
  CHECK(d.provenance().component == "NS");
  CHECK(signed_peak(d, AccelUnit::gal) == Approx(-280.2).margin(0.05));
  // Unknown component: clear error.
  RecordOptions bad;
  bad.component = "XY";
  try {
    runsafe::read_record(record("jmacsv_tottori2000_yonago/AA06EA01.csv"), bad);
    FAIL("unknown component accepted");
  } catch (const InputError& e) {
    CHECK(e.line() == 7);
    CHECK(std::string(e.what()).find("component 'XY' is not in the file (columns: NS, EW, UD)") !=
          std::string::npos);
  }
}

namespace {
// Shift-JIS bytes in the site name, CRLF line ends, as JMA writes them.
const std::string kJmaHead =
    "SITE CODE= XY1\x8b\x9e\x93\x73      ,35.0,135.0, 10,6.0,36805.5,  3.62,  6.15\r\n"
    " LAT.=   35.0\r\n LON.=  135.0\r\n";
const std::string kJmaRate = " SAMPLING RATE= 50Hz \r\n";
const std::string kJmaUnit = " UNIT  = gal(cm/s/s) \r\n";
const std::string kJmaTail = "INITIAL TIME = 2000 10 06 13 30 10\r\n NS,EW,UD\r\n";
}  // namespace

TEST_CASE("JMA csv: synthetic file with Shift-JIS header bytes") {
  RecordOptions ud;
  ud.component = "ud";
  const Motion m = runsafe::parse_record(
      kJmaHead + kJmaRate + kJmaUnit + kJmaTail + "1.0,2.0,3.0\r\n-4.0,5.0,-6.5\r\n", "syn.csv", ud);
  CHECK(m.provenance().format == "jma-csv");
  CHECK(m.dt() == 0.02);
  CHECK(m.provenance().station == "XY1");
  CHECK(m.samples_in(AccelUnit::gal)[1] == Approx(-6.5));
}

TEST_CASE("JMA csv: malformed inputs are rejected with file, line and reason") {
  const std::string ok = kJmaHead + kJmaRate + kJmaUnit + kJmaTail;
  expect_error(ok + "1,2,3\r\n4,5\r\n", "jma-csv", 9, "expected 3 comma-separated values (NS,EW,UD), got 2");
  expect_error(ok + "1,2,3\r\n4,x5,6\r\n", "jma-csv", 9, "EW: expected a finite number, got \"x5\"");
  expect_error(kJmaHead + kJmaUnit + kJmaTail + "1,2,3\r\n4,5,6\r\n", "jma-csv", 6,
               "no \"SAMPLING RATE= <n>Hz\" line");
  expect_error(kJmaHead + " SAMPLING RATE= 0Hz\r\n" + kJmaUnit + kJmaTail + "1,2,3\r\n", "jma-csv", 4,
               "SAMPLING RATE: expected e.g. \"100Hz\"");
  expect_error(kJmaHead + kJmaRate + " UNIT  = furlong\r\n" + kJmaTail + "1,2,3\r\n", "jma-csv", 5,
               "UNIT: expected gal(cm/s/s)");
  expect_error(kJmaHead + kJmaRate + kJmaTail + "1,2,3\r\n4,5,6\r\n", "jma-csv", 6,
               "no \"UNIT = gal(cm/s/s)\" line");
  expect_error(kJmaHead + kJmaRate + kJmaUnit, "jma-csv", 5, "no column line");
  expect_error(ok + "1,2,3\r\n", "jma-csv", 8, "expected at least 2 data rows after line 7, found 1");
}

// ---------------------------------------------------------------------------------------------
// COSMOS V2
// ---------------------------------------------------------------------------------------------

TEST_CASE("COSMOS V2: dt from real header #62, cm/s2, header peak reproduced") {
  const char* f = "cosmos_v2_anchorage2018_akbmr/AKBMR--n.1000hyfh.BNZ.--.acc.V2c";
  check_record({f, "cosmos-v2", 0.005, 42000, AccelUnit::gal, -6.852, 0.0005, true});
  const Motion m = runsafe::read_record(record(f));
  // Text line 11: "Max =   -6.852 cm/sec2 at   76.215 sec"; real header #64 -6.851512.
  const auto v = m.samples_in(AccelUnit::gal);
  std::size_t imax = 0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (std::abs(v[i]) > std::abs(v[imax])) imax = i;
  CHECK(fmt::format("{:.3f}", v[imax]) == "-6.852");
  CHECK(v[imax] == Approx(-6.851512).margin(5e-7));
  CHECK(static_cast<double>(imax) * m.dt() == Approx(76.215).margin(1e-9));
  CHECK(m.provenance().station == "BMR");
  CHECK(m.provenance().component == "UD");
  CHECK(m.provenance().event.find("Point MacKenzie") != std::string::npos);
  RecordOptions ns, ud;
  ns.component = "NS";
  ud.component = "UD";
  CHECK(runsafe::read_record(record(f), ud).size() == 42000);
  CHECK_THROWS_WITH(
      runsafe::read_record(record(f), ns),
      Catch::EndsWith("cosmos-v2: component 'NS' requested, but this single-component "
                      "file holds 'UD'"));
}

namespace {
/// A small COSMOS V2 file: 4 text lines, 3 integer and 65 real header values, 1 comment.
std::string cosmos_text(const std::string& dt_ms = "10.000000", const std::string& npts = "5",
                        const std::string& data = "   1.000000e+00   2.000000e+00\n   3.000000e+00"
                                                  "  -4.000000e+00\n   5.000000e+00\n",
                        const std::string& units = "units=cm/sec2(04)") {
  std::string s =
      "Corrected acceleration    (Format v01.20 with 4 text lines)\n"
      "Record of Synthetic Earthquake\nline 3\nline 4\n"
      "   3 Integer-header values follow on   1 lines, Format= (10I8)\n"
      "       2       1       4\n"
      "  65 Real-header values follow on  13 lines, Format= (5F15.6)\n";
  for (int i = 1; i <= 65; ++i) {
    std::string v = fmt::format("{:15.6f}", i == 62 ? 0.0 : -999.0);
    if (i == 62) v = fmt::format("{:>15}", dt_ms);
    s += v;
    if (i % 5 == 0) s += "\n";
  }
  s += "   1 Comment line(s) follow, each starting with a \"|\":\n"
       "|<SCNL>SYN.HNN.XX.--\n";
  s += "     " + npts + " acceleration pts, approx    0 secs, " + units + ",Format=(2E15.6)\n";
  s += data;
  s += "End-of-data for Chan HNN acceleration\n";
  return s;
}
}  // namespace

TEST_CASE("COSMOS V2: synthetic file") {
  const Motion m = runsafe::parse_record(cosmos_text(), "syn.V2c");
  CHECK(m.provenance().format == "cosmos-v2");
  CHECK(m.dt() == 0.01);
  CHECK(m.size() == 5);
  CHECK(m.samples_in(AccelUnit::gal)[3] == Approx(-4.0));
  CHECK(m.provenance().component == "NS");
}

TEST_CASE("COSMOS V2: malformed inputs are rejected with file, line and reason") {
  // Real header #62 sits on line 20 (header starts at line 8, 5 values a line).
  expect_error(cosmos_text("-999.000000"), "cosmos-v2", 0, "real header #62 (sampling interval, msec) "
                                                           "is -999; the time step is unknown");
  expect_error(cosmos_text("10.000000", "6"), "cosmos-v2", 26,
               "expected 2 acceleration value(s) on this line (format 2x15 columns, line 23), got 1");
  expect_error(cosmos_text("10.000000", "4"), "cosmos-v2", 26,
               "more values than the 4 points announced on line 23");
  expect_error(cosmos_text("10.000000", "3"), "cosmos-v2", 25, "expected 1 acceleration value(s)");
  expect_error(cosmos_text("10.000000", "2"), "cosmos-v2", 25,
               "more values than the 2 points announced on line 23");
  expect_error(cosmos_text("10.000000", "5", "   1.000000e+00   2.000000e+00\n   3.0000x0e+00  -4.000000e+00\n   5.000000e+00\n"),
               "cosmos-v2", 25, "acceleration value 3: expected a finite number, got \"3.0000x0e+00\"");
  expect_error(cosmos_text("10.000000", "5", "   1.000000e+00   2.000000e+00\n"), "cosmos-v2", 25,
               "data ends after 2 of 5 acceleration values");
  std::string cut = cosmos_text();
  cut.resize(cut.find("   3.000000e+00"));
  expect_error(cut, "cosmos-v2", 24, "file ends after 2 of 5 acceleration values");
  expect_error(cosmos_text("10.000000", "5", "", "units=furlong/fortnight2(99)"), "cosmos-v2", 23,
               "units: expected cm/sec2, m/sec2 or g");
  std::string vel = cosmos_text();
  vel.replace(0, 22, "Corrected velocity    ");
  expect_error(vel, "cosmos-v2", 1, "expected a \"Corrected acceleration\" file");
  std::string bad_real = cosmos_text();
  bad_real.replace(bad_real.find("Real-header"), 11, "Fake-header");
  expect_error(bad_real, "cosmos-v2", 7, "expected \"<n> Real-header values follow");
}

// ---------------------------------------------------------------------------------------------
// plain text, pySLAMMER csv, eqsig txt
// ---------------------------------------------------------------------------------------------

TEST_CASE("plain: README table (shipped records)") {
  RecordOptions gal;
  gal.unit = AccelUnit::gal;
  check_record({"elcentro1940_ns_jp/ELCNNS.OUT", "plain", 0.02, 2048, AccelUnit::gal, 341.7, 0.05,
                false}, gal);
  check_record({"kobe1995_jma_kobe_ns/kob.ns", "plain", 0.02, 2551, AccelUnit::gal, -818.0, 0.05,
                true}, gal);
  check_record({"kobe1995_jr_takatori_ns/takatori.NS", "plain", 0.01, 4096, AccelUnit::gal, 605.5,
                0.05, false}, gal);
  check_record({"kobe1995_jr_nishiakashi_ns/nisiakas.NS", "plain", 0.01, 4096, AccelUnit::gal,
                -473.7, 0.05, true}, gal);
  check_record({"kobe1995_jr_takarazuka_ns/takarazu.NS", "plain", 0.01, 4096, AccelUnit::gal,
                -683.6, 0.05, true}, gal);
  check_record({"kobe1995_osakagas_fukiai_ns/G_FUKIAI.ns", "plain", 0.01, 8168, AccelUnit::gal,
                -686.5, 0.05, true}, gal);
  check_record({"tokachioki1968_hachinohe_ns/HACHNS.dat", "plain", 0.01, 3600, AccelUnit::gal,
                225.0, 0.05, false}, gal);
  // Start times as in the files (t = dt for the two Japanese-practice files).
  CHECK(runsafe::read_record(record("tokachioki1968_hachinohe_ns/HACHNS.dat"), gal).t0() ==
        Approx(0.01));
}

TEST_CASE("plain and pySLAMMER csv: README table (records that may not be redistributed)") {
  RUNSAFE_REQUIRE_SHARED();
  RecordOptions g, mps2;
  g.unit = AccelUnit::g;
  mps2.unit = AccelUnit::mps2;
  check_record({"elcentro1940_ns_osm/elcentro_NS_trunc.dat", "plain", 0.02, 1560, AccelUnit::mps2,
                3.128, 0.0005, false},
               mps2, false);
  check_record({"elcentro1940_ns_osm/elcentro_NS_full.dat", "plain", 0.02, 2688, AccelUnit::g,
                0.3487, 0.00005, false},
               g, false);
  check_record({"impvalley1979_osm_seismosignal/Imperial_Valley.dat", "plain", 0.02, 1889,
                AccelUnit::mps2, 5.997, 0.0005, false},
               mps2, false);
  // pySLAMMER csv: the unit comes from "# Time (s),Acceleration (g's)" without any option.
  check_record({"kobe1995_takatori_090_peer/Kobe_1995_TAK-090.csv", "plain", 0.01, 4015,
                AccelUnit::g, 0.6155, 0.00005, false},
               {}, false);
  check_record({"chichi1999_tcu068_ew/Chi-Chi_1999_TCU068-090.csv", "plain", 0.005, 13102,
                AccelUnit::g, 0.5660, 0.00005, false},
               {}, false);
  const Motion m = runsafe::read_record(shared_record("kobe1995_takatori_090_peer/Kobe_1995_TAK-090.csv"));
  CHECK(m.provenance().notes.find("values in g (from the header comment on line 2)") == 0);
}

TEST_CASE("eqsig txt: README table, refuses without a unit") {
  RecordOptions mps2;
  mps2.unit = AccelUnit::mps2;
  check_record({"eqsig_test_motion/test_motion_dt0p01.txt", "eqsig-txt", 0.01, 4684,
                AccelUnit::mps2, 1.41, 0.005, false}, mps2);
  mps2.component = "EW";
  CHECK(runsafe::read_record(record("eqsig_test_motion/test_motion_dt0p01.txt"), mps2)
            .provenance()
            .notes.find("component 'EW' as given by the caller") != std::string::npos);
  try {
    runsafe::read_record(record("eqsig_test_motion/test_motion_dt0p01.txt"));
    FAIL("eqsig read without a unit");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("the file states no unit") != std::string::npos);
  }
}

TEST_CASE("plain: unit from the header comment, no silent default, explicit unit wins") {
  const std::string csv = "# Time Series: synthetic\n# Time (s),Acceleration (g's)\n0.0,0.5\n0.01,-1.0\n";
  const Motion h = runsafe::parse_record(csv, "s.csv");
  CHECK(h.pga() == Approx(9.80665));
  CHECK(h.provenance().unit == "g");
  CHECK(h.provenance().unit_origin == "header");
  RecordOptions gal;
  gal.unit = AccelUnit::gal;
  const Motion o = runsafe::parse_record(csv, "s.csv", gal);
  CHECK(o.pga() == Approx(0.01));
  CHECK(o.provenance().unit == "gal");
  CHECK(o.provenance().unit_origin == "option");
  // A file without a unit is refused, naming the choices (it used to be read as gal silently).
  CHECK_THROWS_WITH(runsafe::parse_record("0 1\n0.01 2\n", "d.txt"),
                    Catch::Contains("d.txt: the file states no unit of its values") &&
                        Catch::Contains("gal, m/s2 or g"));
  CHECK(runsafe::parse_record("0 1\n0.01 2\n", "d.txt", gal).pga() == Approx(0.02));
  CHECK(runsafe::parse_record("# t [s], acc [m/s2]\n0 1\n0.01 2\n", "m.txt").pga() == Approx(2.0));
}

TEST_CASE("plain and eqsig: malformed inputs are rejected with file, line and reason") {
  expect_error("0 1\n0.01 2\n0.02 x\n", "plain", 3, "column 2: expected a finite number, got \"x\"");
  expect_error("0 1\n0.01 2\n0.02\n", "plain", 3, "expected 2 fields as on line 1, got 1");
  // dt is (t_last - t_first)/(n - 1) = 0.025 s: the first sample off that grid is on line 2.
  expect_error("0 1\n0.01 2\n0.05 3\n", "plain", 2, "time step is not uniform");
  expect_error("1\n2\n3\n", "plain", 0, "the time step must be given");
  RecordOptions g;
  g.unit = AccelUnit::g;
  expect_error("rec\n3 0.01\n1\n2\n", "eqsig-txt", 4, "file ends after 2 values; npts = 3", g);
  expect_error("rec\n2 0.01\n1\n2\n3\n", "eqsig-txt", 5, "more values than npts = 2", g);
  expect_error("rec\n2 0\n1\n2\n", "eqsig-txt", 2, "dt: expected a time step > 0", g);
  expect_error("rec\n2 0.01\n1\nz\n", "eqsig-txt", 4, "value 2: expected a finite number", g);
}

TEST_CASE("dispatcher: detection, unknown format, unreadable file") {
  CHECK(runsafe::detect_record_format_bytes(kAt2Head + "NPTS= 2, DT= .01 SEC\n1 2\n") == "peer-at2");
  CHECK(runsafe::detect_record_format_bytes(knet_text()) == "knet");
  CHECK(runsafe::detect_record_format_bytes(kJmaHead) == "jma-csv");
  CHECK(runsafe::detect_record_format_bytes(cosmos_text()) == "cosmos-v2");
  CHECK(runsafe::detect_record_format_bytes("rec\n2 0.01\n1\n2\n") == "eqsig-txt");
  CHECK(runsafe::detect_record_format_bytes("0 1\n0.01 2\n") == "plain");
  const auto f = runsafe::record_formats();
  CHECK(f == std::vector<std::string>{"peer-at2", "knet", "jma-csv", "cosmos-v2", "eqsig-txt", "plain"});
  RecordOptions o;
  o.format = "sac";
  CHECK_THROWS_WITH(runsafe::parse_record("x", "x.sac", o),
                    Catch::Contains("unknown record format 'sac' (supported: auto, peer-at2"));
  CHECK_THROWS_AS(runsafe::read_record("/nonexistent/record.AT2"), InputError);
}

// ---------------------------------------------------------------------------------------------
// CLI: runsafe spectrum FILE --format X --component NS
// ---------------------------------------------------------------------------------------------

namespace {
/// Runs a command, returns its exit status and stdout.
std::pair<int, std::string> run_cli(const std::string& args) {
  const std::string cmd = fmt::format("\"{}\" {} 2>&1", RUNSAFE_CLI, args);
  std::FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}
}  // namespace

TEST_CASE("CLI: spectrum reads an AT2 with --format and --component") {
  const auto at2 = record("chinohills2008_peer_ngawest2/RSN8883_14383980_13849360.AT2");
  auto [rc, out] = run_cli(fmt::format("spectrum \"{}\" --format peer-at2 --component NS --json", at2.string()));
  INFO(out);
  CHECK(rc == 0);
  CHECK(out.find("\"format\": \"peer-at2\"") != std::string::npos);
  CHECK(out.find("\"samples\": 16396") != std::string::npos);
  CHECK(out.find(runsafe::sha256_file(at2)) != std::string::npos);
}

TEST_CASE("CLI: spectrum reads a K-NET file with --format and --component") {
  RUNSAFE_REQUIRE_SHARED();
  const auto knet = shared_record("knet_aomori2018_aom008/AOM0081801241951.NS");
  auto [rc2, out2] = run_cli(fmt::format("spectrum \"{}\" --format knet --component NS", knet.string()));
  INFO(out2);
  CHECK(rc2 == 0);
  // PGA printed to 3 decimals in gal: the header's Max. Acc.
  CHECK(out2.find("PGA          36.185 gal") != std::string::npos);
  CHECK(out2.find("13800 samples, dt = 0.01 s") != std::string::npos);

  // Wrong component of a single-component file: input error (exit 3) naming the file.
  auto [rc3, out3] = run_cli(fmt::format("spectrum \"{}\" --format knet --component EW", knet.string()));
  INFO(out3);
  CHECK(rc3 == 3);
  CHECK(out3.find("holds 'NS'") != std::string::npos);
  CHECK(out3.find(knet.string()) != std::string::npos);
}

TEST_CASE("fuzz seed corpus: every seed is a valid record of its format") {
  // The seeds in tests/fuzz/corpus/<format>/ are synthetic; a broken seed would only fuzz errors.
  const auto root = runsafe::test::source_path("tests/fuzz/corpus");
  std::size_t n = 0;
  for (const auto& dir : std::filesystem::directory_iterator(root)) {
    const std::string fmt_name = dir.path().filename().string();
    // Only the record formats (the corpus also seeds the batch, trace and YAML fuzzers).
    const auto formats = runsafe::record_formats();
    if (fmt_name != "auto" && std::find(formats.begin(), formats.end(), fmt_name) == formats.end()) continue;
    for (const auto& f : std::filesystem::directory_iterator(dir.path())) {
      INFO(f.path().string());
      RecordOptions o;
      o.format = fmt_name;
      if (fmt_name == "eqsig-txt" || f.path().filename() == "eqsig.txt") o.unit = AccelUnit::mps2;
      if (f.path().filename() == "one_col.txt") o.dt = 0.01;
      // Plain seeds without a unit comment need the unit from the caller (no silent default).
      if (f.path().filename() == "one_col.txt" || f.path().filename() == "two_col.txt") o.unit = AccelUnit::gal;
      // parse_record, like the fuzzer: some synthetic seeds use a dt outside read_record's
      // plausible range (K-NET at 4 Hz), which read_record refuses by design.
      const std::string bytes = runsafe::test::read_file(f.path());
      CHECK_NOTHROW(runsafe::parse_record(bytes, f.path().string(), o));
      if (fmt_name != "auto" && fmt_name != "plain")
        CHECK(runsafe::detect_record_format(f.path()) == fmt_name);
      ++n;
    }
  }
  CHECK(n >= 10);
}

// ---- Memory: a record is read with one copy of its bytes and its samples written once. ----
// Every allocation of this executable is counted (live bytes and their peak, by the allocator's
// usable size), so the test measures what a reader holds at its peak, not the process's RSS.
// The sanitizers replace operator new themselves: there the counter is left out (a real skip).
#ifndef RUNSAFE_SANITIZE_BUILD
namespace {
std::atomic<std::size_t> g_live{0}, g_peak{0};
void* counted(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  const std::size_t live = g_live += malloc_usable_size(p);
  std::size_t peak = g_peak.load();
  while (live > peak && !g_peak.compare_exchange_weak(peak, live)) {
  }
  return p;
}
void uncounted(void* p) noexcept {
  if (!p) return;
  g_live -= malloc_usable_size(p);
  std::free(p);
}
}  // namespace

void* operator new(std::size_t n) { return counted(n); }
void* operator new[](std::size_t n) { return counted(n); }
void operator delete(void* p) noexcept { uncounted(p); }
void operator delete[](void* p) noexcept { uncounted(p); }
void operator delete(void* p, std::size_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::size_t) noexcept { uncounted(p); }

namespace {
// Peak bytes held above the level at the start while `f` runs.
template <class F>
std::size_t peak_bytes(F&& f) {
  const std::size_t base = g_live.load();
  g_peak = base;
  f();
  return g_peak.load() - base;
}
}  // namespace
#endif

TEST_CASE("records are read with one copy of the bytes, samples written once (allocation count)", "[records][memory]") {
#ifdef RUNSAFE_SANITIZE_BUILD
  RUNSAFE_SKIP("the sanitizers replace operator new, so this build cannot count allocations; the Release suite runs it");
#else
  const std::size_t n = 200000;
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("runsafe_mem_{}", ::getpid());
  std::filesystem::create_directories(dir);
  // A two-column plain record and a design-motion CSV of n samples each.
  std::string plain = "# t [s], acc [gal]\n", design = fmt::format(
      "# runsafe design motion\n# format: runsafe-motion-csv/1\n# units: time s, acceleration gal\n# dt: 0.01\n"
      "# samples: {}\nt_s,acc_gal\n", n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 100.0 * std::sin(0.01 * static_cast<double>(i));
    plain += fmt::format("{:.2f} {:.6f}\n", 0.01 * static_cast<double>(i), a);
    design += fmt::format("{:.2f},{:.6f}\n", 0.01 * static_cast<double>(i), a);
  }
  const auto pfile = dir / "rec.txt", dfile = dir / "G_L1_1.csv";
  std::ofstream(pfile, std::ios::binary) << plain;
  std::ofstream(dfile, std::ios::binary) << design;
  const std::size_t samples = n * sizeof(double);
  // What a reader needs: the file's bytes once, the samples once (the time column too for a
  // two-column file), and small change for names and messages. Reading through a string stream
  // (the former plain-text reader) holds the bytes 3-4 times and fails this bound.
  const std::size_t slack = 256u << 10;
  std::size_t got = 0;
  got = peak_bytes([&] {
    const Motion m = runsafe::read_record(pfile, {});
    CHECK(m.size() == n);
  });
  INFO("plain record: peak " << got << " bytes for a file of " << plain.size() << " bytes, " << n << " samples");
  CHECK(got <= plain.size() + 2 * samples + slack);
  got = peak_bytes([&] {
    const Motion m = runsafe::read_motion_csv(dfile);
    CHECK(m.size() == n);
  });
  INFO("design-motion CSV: peak " << got << " bytes for a file of " << design.size() << " bytes");
  CHECK(got <= design.size() + samples + slack);
  std::filesystem::remove_all(dir);
#endif
}
