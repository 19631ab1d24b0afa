// Strong-motion record readers: every third-party record (dt, npts, PGA, metadata against the
// source's own table, data/records/README.md) and a corpus of malformed inputs written here (never
// copies of the records), each with the expected message and line. Shipped records
// (data/records/) always run; records that may not be redistributed are read from ../shared and
// their cases are CTest skips without it.
// This file: JMA csv, COSMOS V2, plain text, pySLAMMER csv, eqsig txt and the format dispatcher.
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
#include "record_checks.hpp"  // with its using-declarations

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

