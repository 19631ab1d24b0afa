#pragma once
// What the record-reader cases (test_records.cpp and the records/ files split from it) share:
// the check of a record against its table row, the check of a located input error, and the
// synthetic file texts of the formats (the dispatcher case uses all of them).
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

/// Peak of |a| in `unit` and its signed value.
inline double signed_peak(const Motion& m, AccelUnit unit) {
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
inline void check_record(const Expect& e, const RecordOptions& o = {}, bool shipped = true) {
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
inline void expect_error(const std::string& text, const std::string& format, std::size_t line,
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

inline const std::string kAt2Head =
    "PEER NGA STRONG MOTION DATABASE RECORD\n"
    "Synthetic, 1/1/2000, Test Station, 360\n"
    "ACCELERATION TIME SERIES IN UNITS OF G\n";

inline std::string knet_text(const std::string& scale = "3920(gal)/6170801", const std::string& dur = "1",
                      const std::string& fs = "4Hz", const std::string& dir = "N-S") {
  return "Origin Time       2000/01/01 00:00:00\n"
         "Lat.              35.0\nLong.             135.0\nDepth. (km)       10\nMag.              5.0\n"
         "Station Code      TST001\nStation Lat.      35.1\nStation Long.     135.1\n"
         "Station Height(m) 5\nRecord Time       2000/01/01 00:00:10\n"
         "Sampling Freq(Hz) " + fs + "\nDuration Time(s)  " + dur + "\nDir.              " + dir +
         "\nScale Factor      " + scale + "\nMax. Acc. (gal)   0.001\n"
         "Last Correction   2000/01/01 00:00:10\nMemo.             \n";
}

// Shift-JIS bytes in the site name, CRLF line ends, as JMA writes them.
inline const std::string kJmaHead =
    "SITE CODE= XY1\x8b\x9e\x93\x73      ,35.0,135.0, 10,6.0,36805.5,  3.62,  6.15\r\n"
    " LAT.=   35.0\r\n LON.=  135.0\r\n";
inline const std::string kJmaRate = " SAMPLING RATE= 50Hz \r\n";
inline const std::string kJmaUnit = " UNIT  = gal(cm/s/s) \r\n";
inline const std::string kJmaTail = "INITIAL TIME = 2000 10 06 13 30 10\r\n NS,EW,UD\r\n";

/// A small COSMOS V2 file: 4 text lines, 3 integer and 65 real header values, 1 comment.
inline std::string cosmos_text(const std::string& dt_ms = "10.000000", const std::string& npts = "5",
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
