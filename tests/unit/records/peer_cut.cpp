// A PEER AT2 file cut inside its last value and then given a line break again (an editor adds
// one) still holds NPTS numbers: the cut "-.1790158E-03" of El Centro's last sample became
// "-.179015", a sample about 1000x too large, and the record was assessed (review 2026-12-24,
// R-D9 residual). The last value is refused when its shape differs from every other value's: no
// exponent or fewer exponent digits where all others are in E-notation, fewer digits after the
// point where all others share one count (records/last_value.hpp; the other formats and fixed-width
// columns: cut_last_value.cpp). Every shipped PEER record still reads.
#include "record_checks.hpp"

#include "runsafe/messages.hpp"

namespace {
const char* const kElCentro = "elcentro1940_rsn6_peer/RSN6_IMPVALL.I_I-ELC180-hor1.AT2";

// The shipped El Centro file cut after `keep` characters of its last value, then "\n".
std::string cut_el_centro(std::size_t keep) {
  const std::string t = runsafe::test::read_file(record(kElCentro));
  const auto at = t.rfind("-.1790158E-03");
  REQUIRE(at != std::string::npos);
  return t.substr(0, at + keep) + "\n";
}
}  // namespace

TEST_CASE("PEER AT2: a file cut inside its last value, then given a line break, is refused at that line",
          "[records]") {
  // Cut inside the mantissa: no exponent left (read as -0.179015 g before).
  expect_error(cut_el_centro(8), "peer-at2", 1079,
               "PEER AT2: the last value \"-.179015\" has no exponent, while every other value is in E-notation "
               "(e.g. \"-.1788528E-03\"): the file looks cut inside its last value (truncated file?)");
  // Cut inside the exponent: "-.1790158E-0" still parses (exponent 0).
  expect_error(cut_el_centro(12), "peer-at2", 1079,
               "the last value \"-.1790158E-0\" has 1 exponent digit(s), while every other value has at least 2");
  // The whole value: read, and it is the file's last sample.
  const Motion whole = runsafe::parse_record(cut_el_centro(13), "whole.AT2");
  CHECK(whole.size() == 5372);
  CHECK(whole.samples().back() == Approx(-.1790158E-03 * 9.80665).epsilon(1e-12));
  // Fixed-point values all with one count of digits after the point (16 of them, the fewest a rule
  // takes): a shorter last one is refused.
  const std::string head = kAt2Head + "NPTS=     20, DT=   .0100 SEC\n";
  std::string fixed;
  for (int i = 0; i < 4; ++i) fixed += "  0.001250 -0.002500  0.003750 -0.005000\n";
  expect_error(head + fixed + " 0.001250  0.002500  0.003750\n -0.0050\n", "peer-at2", 10,
               "the last value \"-0.0050\" has 4 digit(s) after the point, while every other value has 6");
  // Free-format values (counts that differ, integers, E-notation with mixed exponent widths) read.
  for (const char* values : {" .1 .25 .3 .4\n", " 1 2 3 4\n", " 1.5E-3 2.5E-12 3.5E-3 4.5E-3\n", " .1 .2 .3 .4\n",
                             "  0.001250 -0.002500  0.003750 -0.005000\n"}) {
    INFO(values);
    std::string text = head;
    for (int i = 0; i < 5; ++i) text += values;
    CHECK(runsafe::parse_record(text, "free.AT2").size() == 20);
  }
  // The message under --lang ja is the catalogue's.
  try {
    runsafe::parse_record(cut_el_centro(8), "elc_cut.AT2");
    FAIL("accepted the cut file");
  } catch (const InputError& e) {
    const std::string ja = runsafe::translate_message(e.what(), runsafe::Language::ja);
    INFO(ja);
    CHECK_THAT(ja, Catch::StartsWith("elc_cut.AT2:1079：") && !Catch::Contains("(英語)"));
  }
}

TEST_CASE("PEER AT2: every shipped PEER record reads under the last-value check", "[records]") {
  for (const char* f : {kElCentro, "elcentro1940_rsn6_peer/RSN6_IMPVALL.I_I-ELC270-hor2.AT2",
                        "kobe1995_nishiakashi_090_peer/NIS090.AT2",
                        "chinohills2008_peer_ngawest2/RSN8883_14383980_13849090.AT2",
                        "chinohills2008_peer_ngawest2/RSN8883_14383980_13849360.AT2",
                        "chinohills2008_peer_ngawest2/RSN8884_14383980_13873090.AT2",
                        "chinohills2008_peer_ngawest2/RSN8884_14383980_13873360.AT2"}) {
    INFO(f);
    CHECK(runsafe::read_record(record(f)).size() > 1000);
  }
}
