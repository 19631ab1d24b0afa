// Strong-motion record readers: every third-party record (dt, npts, PGA, metadata against the
// source's own table, data/records/README.md) and a corpus of malformed inputs written here (never
// copies of the records), each with the expected message and line. Shipped records
// (data/records/) always run; records that may not be redistributed are read from ../shared and
// their cases are CTest skips without it.
// This file: PEER AT2 and NIED K-NET / KiK-net; JMA csv, COSMOS V2, plain text, pySLAMMER csv,
// eqsig txt and the dispatcher are in records/jma_cosmos_plain.cpp, the CLI, the fuzz seed corpus
// and the allocation count in records/cli_corpus_memory.cpp; shared checks in records/record_checks.hpp.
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
#include "records/record_checks.hpp"  // with its using-declarations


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

