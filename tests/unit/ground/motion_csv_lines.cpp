// The design-motion CSV's data lines: the fast path for lines in the generator's own form
// (plain_data_line in motion_file.cpp) gives the samples, bits and errors of the general path.
// The reference below is that general path as it read every line before the fast path existed:
// a line split at '\n', one '\r' off, blank lines skipped, split at the first comma, each field
// trimmed, one '+' dropped and read by std::from_chars.
#include <catch2/catch.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fmt/format.h>
#include <iomanip>
#include <string>
#include <vector>

#include "runsafe/error.hpp"
#include "../../../kernel/src/ground/motion_file_internal.hpp"

using namespace runsafe;

namespace {

constexpr double kDt = 0.01;
const std::string kFile = "lines.csv";

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool reference_field(std::string_view s, double& v) {
  s = trimmed(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(v);
}

struct Reference {
  std::vector<double> samples;
  std::string error;  // the InputError's text, empty if the rows are read
};

// The rows of `rows` (the text after the column header, which is on line `header_lines`).
Reference reference_rows(const std::string& rows, std::size_t header_lines) {
  Reference r;
  std::size_t pos = 0, lineno = header_lines;
  while (pos < rows.size()) {
    std::size_t nl = rows.find('\n', pos);
    if (nl == std::string::npos) nl = rows.size();
    std::string_view line(rows.data() + pos, nl - pos);
    pos = nl + 1;
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (trimmed(line).empty()) continue;
    const auto comma = line.find(',');
    double t = 0.0, v = 0.0;
    if (comma == std::string_view::npos || !reference_field(line.substr(0, comma), t) ||
        !reference_field(line.substr(comma + 1), v)) {
      r.error = InputError(kFile, lineno, fmt::format("expected 't_s,acc_gal' numbers, got \"{}\"", line)).what();
      return r;
    }
    const double tk = kDt * static_cast<double>(r.samples.size());
    if (std::abs(t - tk) > 1e-6 + 1e-6 * kDt) {
      r.error = InputError(kFile, lineno,
                           fmt::format("time {} s does not match sample {} at dt = {} s (expected {} s)", t,
                                       r.samples.size(), kDt, tk))
                    .what();
      return r;
    }
    r.samples.push_back(v);
  }
  return r;
}

struct Random {
  std::uint64_t x = 0x9E3779B97F4A7C15ull;
  std::uint64_t next() {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return x;
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
};

// A plain decimal of 1-24 digits, 0-24 of them after the point, maybe negative: inside and past
// the fast path's bounds (19 digits, 2^53, 22 after the point).
std::string plain_decimal(Random& r) {
  std::string s = r.below(2) ? "-" : "";
  const int n = 1 + r.below(24), point = r.below(n + 1);
  for (int k = 0; k < n; ++k) {
    if (k == n - point && point > 0) s += (k == 0 ? "0." : ".");
    s += static_cast<char>('0' + r.below(10));
  }
  return s;
}

std::string value_field(Random& r) {
  switch (r.below(10)) {
    case 0: return "+" + plain_decimal(r);
    case 1: return " " + plain_decimal(r) + "\t";
    case 2: return fmt::format("{:e}", static_cast<double>(r.below(2000000) - 1000000) / 997.0);
    case 3: return fmt::format("{:.4f}", static_cast<double>(r.below(2000000) - 1000000) / 10000.0);
    default: return plain_decimal(r);
  }
}

std::string time_field(Random& r, std::size_t k) {
  const double t = kDt * static_cast<double>(k);
  switch (r.below(12)) {
    case 0: return fmt::format("{}", t);
    case 1: return fmt::format("+{:.6f}", t);
    case 2: return fmt::format(" {:.6f}", t);
    case 3: return fmt::format("{:e}", t);
    default: return fmt::format("{:.6f}", t);
  }
}

std::string line_end(Random& r) {
  switch (r.below(16)) {
    case 0: return "\r\n";
    case 1: return "\n\n";
    case 2: return "\n  \t\n";
    case 3: return "\r\r\n";
    default: return "\n";
  }
}

constexpr std::size_t kHeaderLines = 5;  // the column header is line 5
std::string with_header(const std::string& rows, std::size_t samples) {
  return fmt::format("# format: runsafe-motion-csv/1\n# units: time s, acceleration gal\n# dt: {}\n# samples: {}\n"
                     "t_s,acc_gal\n{}",
                     kDt, samples, rows);
}

// parse_motion_csv of the rows against the reference: the same samples to the bit, or the same error.
void check_rows(const std::string& rows) {
  const Reference ref = reference_rows(rows, kHeaderLines);
  const std::string text = with_header(rows, std::max<std::size_t>(ref.samples.size(), 2));
  std::string error;
  std::vector<double> got;
  try {
    const Motion m = parse_motion_csv(text, kFile);
    got.assign(m.samples().begin(), m.samples().end());
  } catch (const InputError& e) {
    error = e.what();
  }
  if (!ref.error.empty() || ref.samples.size() < 2) {
    if (!ref.error.empty() && error != ref.error)
      FAIL("rows:\n" << rows << "\nerror: " << error << "\nexpected: " << ref.error);
    return;
  }
  if (!error.empty()) FAIL("rows:\n" << rows << "\nunexpected error: " << error);
  // Motion stores m/s²: compare against the reference's gal converted the same way.
  const Motion expected(std::vector<double>(ref.samples), kDt, AccelUnit::gal, 0.0, {});
  const auto want = expected.samples();
  if (got.size() != want.size()) FAIL("rows:\n" << rows << "\n" << got.size() << " samples, expected " << want.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    if (std::memcmp(&got[i], &want[i], sizeof(double)) != 0)
      FAIL(std::setprecision(17) << "rows:\n" << rows << "\nsample " << i << ": " << got[i] << ", expected " << want[i]);
}

}  // namespace

TEST_CASE("design-motion CSV lines: the fast path's samples are the general path's, to the bit") {
  Random r;
  for (int text = 0; text < 400; ++text) {
    std::string rows;
    const std::size_t n = 2 + static_cast<std::size_t>(r.below(60));
    for (std::size_t k = 0; k < n; ++k) rows += time_field(r, k) + "," + value_field(r) + line_end(r);
    if (r.below(4) == 0) rows.pop_back();  // the last line without its '\n'
    check_rows(rows);
  }
  // The generator's own form, as in the shipped files: every line on the fast path.
  std::string rows;
  for (std::size_t k = 0; k < 5000; ++k)
    rows += fmt::format("{:.6f},{:.4f}\n", kDt * static_cast<double>(k),
                        static_cast<double>(r.below(20000001) - 10000000) / 10000.0);
  check_rows(rows);
  check_rows(rows.substr(0, rows.size() - 1));
}

TEST_CASE("design-motion CSV lines: an error after fast-path lines names its own line and text") {
  Random r;
  int errors = 0;
  const char* bad_values[] = {"1.2.3", "1.", ".5", "-", "--1", "+-1", "1e", "0x10", "12a", "inf", "nan", "", " ",
                              "1,2", "1e999", "12345678901234567890123456789e999"};
  for (int text = 0; text < 300; ++text) {
    std::string rows;
    const std::size_t n = 3 + static_cast<std::size_t>(r.below(40)), bad = static_cast<std::size_t>(r.below(static_cast<int>(n)));
    for (std::size_t k = 0; k < n; ++k) {
      std::string t = fmt::format("{:.6f}", kDt * static_cast<double>(k));
      std::string v = fmt::format("{:.4f}", static_cast<double>(r.below(2000000) - 1000000) / 10000.0);
      if (k == bad) {
        switch (r.below(4)) {
          case 0: v = bad_values[r.below(static_cast<int>(std::size(bad_values)))]; break;
          case 1: t = fmt::format("{:.6f}", kDt * static_cast<double>(k + 1)); break;  // a time off by a step
          case 2: t = bad_values[r.below(static_cast<int>(std::size(bad_values)))]; break;
          default: v += "#"; break;
        }
      }
      rows += (r.below(8) == 0 ? t + "," + v + "\r\n" : t + "," + v + "\n");
    }
    errors += reference_rows(rows, kHeaderLines).error.empty() ? 0 : 1;
    check_rows(rows);
  }
  CHECK(errors > 250);  // "1." and ".5" are numbers to from_chars: the fast path leaves them to it
}
