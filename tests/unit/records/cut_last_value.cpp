// A record cut inside its last value and given a line break again (an editor adds one) still
// holds its declared count: K-NET's "2906" cut to "29", COSMOS's "2.438520e-04" cut to "2.438",
// JMA's "-0.562" cut to "-0.56", eqsig's "-3.15E-05" cut to "-3.1" were all read. Every
// line-based reader now refuses a last value that lacks what all other values share (an exponent,
// a count of digits after the point, its fixed-width column: records/last_value.hpp). Each real
// record of these formats, cut at every place inside its last value, is refused at that line,
// and reads whole; free-format data with a short last value still read.
#include <charconv>

#include "record_checks.hpp"

#include "runsafe/messages.hpp"

namespace {

/// Where the last value of a real record's data is: [begin, end) and its 1-based line.
struct LastValue {
  std::size_t begin = 0, end = 0, line = 0;
};

// The last line made of number characters only (COSMOS's "End-of-data ..." line follows its
// data), and the last value on it.
LastValue last_value_of(const std::string& t) {
  std::vector<std::pair<std::size_t, std::size_t>> lines;
  for (std::size_t s = 0; s < t.size();) {
    const auto nl = t.find('\n', s);
    const std::size_t e = nl == std::string::npos ? t.size() : nl;
    lines.emplace_back(s, e);
    s = e + 1;
  }
  const auto separator = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == ','; };
  for (std::size_t k = lines.size(); k-- > 0;) {
    const auto [s, e] = lines[k];
    const std::string line = t.substr(s, e - s);
    if (line.find_first_of("0123456789") == std::string::npos ||
        line.find_first_not_of(" \t\r,0123456789.+-Ee") != std::string::npos)
      continue;
    std::size_t end = e;
    while (separator(t[end - 1])) --end;
    std::size_t begin = end;
    while (begin > s && !separator(t[begin - 1])) --begin;
    return {begin, end, k + 1};
  }
  FAIL("no data line");
  return {};
}

bool is_number(std::string_view v) {
  double x = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
  return r.ec == std::errc() && r.ptr == v.data() + v.size();
}

/// `file` reads whole, and every cut inside its last value (then `eol`) is refused at its line:
/// as cut when what is left is still a number, else by the reader's own number check.
void check_every_cut(const std::filesystem::path& file, RecordOptions o, bool with_eol = true) {
  INFO(file.string());
  const std::string t = runsafe::test::read_file(file);
  CHECK_NOTHROW(runsafe::parse_record(t, file.string(), o));
  const LastValue v = last_value_of(t);
  REQUIRE(v.end - v.begin >= 2);
  const std::string eol = !with_eol ? "" : t.find("\r\n") != std::string::npos ? "\r\n" : "\n";
  for (std::size_t keep = 1; keep < v.end - v.begin; ++keep) {
    const std::string kept = t.substr(v.begin, keep);
    INFO("last value cut to \"" << kept << "\"");
    try {
      runsafe::parse_record(t.substr(0, v.begin + keep) + eol, "cut.rec", o);
      FAIL("accepted a file cut inside its last value");
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(e.line() == v.line);
      if (is_number(kept)) CHECK_THAT(e.what(), Catch::Contains("the file looks cut inside its last value"));
    }
  }
}

/// "    1000 " fields of K-NET's data: eight counts to a line, each right-aligned in 8 columns and a blank.
std::string knet_counts(std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    s += fmt::format("{:>8} ", 1000 + 37 * static_cast<int>(i % 11));
    if (i % 8 == 7 || i + 1 == n) s += "\n";
  }
  return s;
}

}  // namespace

TEST_CASE("every PEER, COSMOS, JMA and eqsig record cut inside its last value is refused at that line",
          "[records]") {
  for (const char* f : {"elcentro1940_rsn6_peer/RSN6_IMPVALL.I_I-ELC180-hor1.AT2",
                        "elcentro1940_rsn6_peer/RSN6_IMPVALL.I_I-ELC270-hor2.AT2",
                        "kobe1995_nishiakashi_090_peer/NIS090.AT2",
                        "chinohills2008_peer_ngawest2/RSN8883_14383980_13849090.AT2",
                        "chinohills2008_peer_ngawest2/RSN8884_14383980_13873360.AT2",
                        "cosmos_v2_anchorage2018_akbmr/AKBMR--n.1000hyfh.BNZ.--.acc.V2c",
                        "jmacsv_tottori2000_yonago/AA06EA01.csv", "jmacsv_kumamoto2016_uki/Q4149CF2.csv"})
    check_every_cut(record(f), {});
  RecordOptions m;
  m.unit = AccelUnit::mps2;
  // eqsig writes no final line break: its cut file has none either; with one, refused as well.
  check_every_cut(record("eqsig_test_motion/test_motion_dt0p01.txt"), m, false);
  check_every_cut(record("eqsig_test_motion/test_motion_dt0p01.txt"), m, true);
}

TEST_CASE("every K-NET/KiK-net record (../shared) cut inside its last value is refused at that line",
          "[records]") {
  RUNSAFE_REQUIRE_SHARED();
  for (const char* f : {"knet_aomori2018_aom008/AOM0081801241951.NS", "knet_aomori2018_aom008/AOM0081801241951.EW",
                        "knet_aomori2018_aom008/AOM0081801241951.UD", "knet_obspy_akt013_1996/test.knet",
                        "kiknet_tohoku2011_tkyh12/TKYH121103111446.NS2",
                        "kiknet_tohoku2011_tkyh12/TKYH121103111446.EW2",
                        "kiknet_tohoku2011_tkyh12/TKYH121103111446.UD2",
                        "northridge1994_rsn1044_peer/RSN1044_DirRot2.AT2"})
    check_every_cut(shared_record(f), {});
}

TEST_CASE("K-NET: a count cut inside and given a line break ends before its column: refused, in Japanese too",
          "[records]") {
  // 5 s at 4 Hz: 20 counts, the last line holds four.
  const std::string whole = knet_text("3920(gal)/6170801", "5") + knet_counts(20);
  CHECK(runsafe::parse_record(whole, "k.NS").size() == 20);
  // "1296" (the 20th count) cut to "12": ends at column 33, its column ends at 35.
  const std::string cut = whole.substr(0, whole.rfind("1296") + 2) + "\n";
  expect_error(cut, "knet", 20,
               "K-NET: the last value \"12\" ends at column 33, while every other value in its place on a line ends at "
               "column 35 (fixed-width columns, e.g. \"1000\"): the file looks cut inside its last value (truncated "
               "file?)");
  // Counts written free-format (one blank between them): a short last one is not a cut it can see.
  std::string free;
  for (int i = 0; i < 20; ++i)
    free += (i == 19 ? "123" : i % 3 == 0 ? "7" : i % 3 == 1 ? "12345" : "-88") + std::string(i % 8 == 7 ? "\n" : " ");
  free += "\n";
  CHECK(runsafe::parse_record(knet_text("3920(gal)/6170801", "5") + free, "free.NS").size() == 20);
  try {
    runsafe::parse_record(cut, "k_cut.NS");
    FAIL("accepted the cut file");
  } catch (const InputError& e) {
    const std::string ja = runsafe::translate_message(e.what(), runsafe::Language::ja);
    INFO(ja);
    CHECK_THAT(ja, Catch::StartsWith("k_cut.NS:20: K-NET：最後の値 \"12\" は 33 桁目で終わる") &&
                       !Catch::Contains("(英語)"));
  }
}

TEST_CASE("COSMOS V2, JMA csv, eqsig, PEER: a last value cut inside is refused by the shape or column the others share",
          "[records]") {
  // COSMOS: values in E and F notation in the declared (2E15.6) fields, so no shape is common: the
  // declared field decides. 17 values, two a line: the last, "1.700000e-02", alone on line 32.
  std::string data;
  for (int i = 0; i < 17; ++i)
    data += (i % 2 ? fmt::format("{:15.6f}", 0.001 * (i + 1)) : fmt::format("{:15.6e}", 0.001 * (i + 1))) +
            (i % 2 || i == 16 ? "\n" : "");
  const std::string cosmos = cosmos_text("10.000000", "17", data);
  CHECK(runsafe::parse_record(cosmos, "c.V2c").size() == 17);
  const std::string cut_cosmos = cosmos.substr(0, cosmos.rfind("1.700000e-02") + 5) + "\n";  // "1.700"
  expect_error(cut_cosmos, "cosmos-v2", 32,
               "COSMOS V2: the last value \"1.700\" ends at column 8, while its field of the format (2E15.6) (line 23) "
               "ends at column 15, as every other value in its place on a line does (e.g. \"1.500000e-02\"): the file "
               "looks cut inside its last value (truncated file?)");

  // JMA csv: every value with three decimals; the last row's last field cut, CRLF kept.
  std::string rows;
  for (int i = 0; i < 20; ++i)
    rows += fmt::format("{:.3f},{:.3f},{:.3f}\r\n", 0.25 * i - 2.0, 0.125 * i, i == 19 ? -0.562 : 0.001 * i);
  const std::string jma = kJmaHead + kJmaRate + kJmaUnit + kJmaTail;
  CHECK(runsafe::parse_record(jma + rows, "j.csv").size() == 20);
  expect_error(jma + rows.substr(0, rows.size() - 3) + "\r\n", "jma-csv", 27,
               "JMA csv: the last value \"-0.56\" has 2 digit(s) after the point, while every other value has 3 (e.g. "
               "\"2.375\"): the file looks cut inside its last value (truncated file?)");
  // Whichever column is read: the file is cut.
  RecordOptions ew;
  ew.component = "EW";
  expect_error(jma + rows.substr(0, rows.size() - 3) + "\r\n", "jma-csv", 27, "looks cut inside its last value", ew);
  // Decimals of differing counts: nothing to measure a short last value by.
  std::string free_rows;
  for (int i = 0; i < 20; ++i) free_rows += fmt::format("{},{},{}\r\n", 0.25 * i, 0.5, i == 19 ? 0.1 : 0.125);
  CHECK(runsafe::parse_record(jma + free_rows, "free.csv").size() == 20);

  // eqsig txt (no final line break): E-notation values, the last cut inside its mantissa.
  std::string eq = "motion\n20 0.01\n";
  for (int i = 0; i < 20; ++i) eq += fmt::format("{:.2E}", 1.0e-5 * (i + 1) * (i % 2 ? -1 : 1)) + (i < 19 ? "\n" : "");
  RecordOptions m;
  m.unit = AccelUnit::mps2;
  CHECK(runsafe::parse_record(eq, "e.txt", m).size() == 20);
  expect_error(eq.substr(0, eq.size() - 5), "eqsig-txt", 22,
               "eqsig txt: the last value \"-2.0\" has no exponent, while every other value is in E-notation (e.g. "
               "\"1.90E-04\"): the file looks cut inside its last value (truncated file?)",
               m);
  // A handful of values of mixed notation (the fuzz seed) says nothing of a writer's format: read.
  CHECK(runsafe::parse_record("m\n4 0.01\n2.42E-07\n-1.46E-07\n3.0e-3\n-0.5\n", "seed.txt", m).size() == 4);

  // PEER AT2 of plain decimals whose digits after the point differ but which sit in fixed-width
  // columns (a %12.5g writer): the column shows the cut.
  std::string at2 = kAt2Head + "NPTS=     20, DT=   .0100 SEC\n";
  for (int i = 0; i < 20; ++i) at2 += fmt::format("{:12.5g}", i % 2 ? 0.0012345 : 0.12345) + (i % 5 == 4 ? "\n" : "");
  CHECK(runsafe::parse_record(at2, "p.AT2").size() == 20);
  expect_error(at2.substr(0, at2.size() - 3) + "\n", "peer-at2", 8,
               "PEER AT2: the last value \"0.00123\" ends at column 58, while every other value in its place on a line "
               "ends at column 60 (fixed-width columns, e.g. \"0.12345\"): the file looks cut inside its last value "
               "(truncated file?)");
  // Free format (differing counts of digits, one blank between values): a cut last value looks
  // like any other and is read (docs/security.md says so).
  std::string free_at2 = kAt2Head + "NPTS=     20, DT=   .0100 SEC\n";
  for (int i = 0; i < 20; ++i) free_at2 += std::string(i % 2 ? ".125" : ".5") + (i % 5 == 4 ? "\n" : " ");
  CHECK(runsafe::parse_record(free_at2.substr(0, free_at2.size() - 3) + "\n", "free.AT2").size() == 20);
}
