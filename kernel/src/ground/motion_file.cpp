// The runsafe design-motion CSV: "# key: value" header lines, a column header, then t,a rows.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>

#include "runsafe/confine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/output_file.hpp"
#include "motion_file_internal.hpp"
#include "../read_file.hpp"

namespace runsafe {
namespace {

constexpr const char* kFormat = "runsafe-motion-csv/1";
constexpr const char* kColumns = "t_s,acc_gal";
constexpr const char* kUnits = "time s, acceleration gal";

constexpr bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Spaces, tabs and CRs off both ends. A plain loop: string_view's find_first_not_of(" \t\r")
// searches the set for every character, and a cold check trims 24,000 numbers of its three
// design motions.
std::string_view trim(std::string_view s) {
  const char* b = s.data();
  const char* e = b + s.size();
  while (b != e && is_blank(*b)) ++b;
  while (e != b && is_blank(e[-1])) --e;
  return {b, static_cast<std::size_t>(e - b)};
}

// Exact powers of ten: every one up to 1e22 is a double.
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

// A plain decimal "[-]digits[.digits]" of at most 19 digits whose integer m is at most 2^53, with
// at most 22 after the point: m and 10^k are exact doubles and one division rounds once, so
// m / 10^k is the correctly rounded value std::from_chars gives (Clinger's fast path). False for
// anything else, which from_chars then reads. Why: a cold check reads 24,000 such numbers and
// from_chars' general machinery costs several times this loop.
bool plain_decimal(const char* p, const char* e, double& v) {
  const bool negative = p != e && *p == '-';
  if (negative) ++p;
  std::uint64_t m = 0;
  int digits = 0;
  const char* const int_begin = p;
  for (; p != e && static_cast<unsigned>(*p - '0') < 10u; ++p, ++digits)
    m = m * 10u + static_cast<unsigned>(*p - '0');
  if (p == int_begin) return false;
  int frac = 0;
  if (p != e) {
    if (*p != '.') return false;
    const char* const frac_begin = ++p;
    for (; p != e && static_cast<unsigned>(*p - '0') < 10u; ++p, ++digits)
      m = m * 10u + static_cast<unsigned>(*p - '0');
    frac = static_cast<int>(p - frac_begin);
    if (frac == 0 || p != e) return false;
  }
  if (digits > 19 || m > (std::uint64_t{1} << 53) || frac > 22) return false;  // m did not wrap: ≤ 19 digits
  const double x = static_cast<double>(m) / kPow10[frac];
  v = negative ? -x : x;
  return true;
}

// One data line "t,a" in the form the generator writes: two plain decimals as plain_decimal
// takes them (no blanks, no '+'), one comma, then '\n', "\r\n" or the end of the text. On a
// match sets t and a to plain_decimal's values (so the bits the general path gives) and `next` to
// the start of the following line. False for any other line, which the general path then reads
// (blanks, '+', exponents, errors, long numbers: their messages and values stay its own). Why: a
// cold check reads the 12,000 lines of three design motions, and the general path's per-line
// search, trims and field views cost several times these two digit loops.
bool plain_data_line(const char* p, const char* end, double& t, double& a, const char*& next) {
  double v[2];
  for (int field = 0; field < 2; ++field) {
    const bool negative = p != end && *p == '-';
    if (negative) ++p;
    std::uint64_t m = 0;
    int digits = 0, frac = 0;
    for (; p != end && static_cast<unsigned>(*p - '0') < 10u; ++p, ++digits)
      m = m * 10u + static_cast<unsigned>(*p - '0');
    if (digits == 0) return false;
    if (p != end && *p == '.') {
      const char* const frac_begin = ++p;
      for (; p != end && static_cast<unsigned>(*p - '0') < 10u; ++p, ++digits)
        m = m * 10u + static_cast<unsigned>(*p - '0');
      frac = static_cast<int>(p - frac_begin);
      if (frac == 0) return false;
    }
    if (digits > 19 || m > (std::uint64_t{1} << 53) || frac > 22) return false;  // as plain_decimal
    const double x = static_cast<double>(m) / kPow10[frac];
    v[field] = negative ? -x : x;
    if (field == 0) {
      if (p == end || *p != ',') return false;
      ++p;
    }
  }
  if (p != end && *p == '\r') ++p;
  if (p != end) {
    if (*p != '\n') return false;
    ++p;
  }
  t = v[0];
  a = v[1];
  next = p;
  return true;
}

}  // namespace

bool parse_motion_number(std::string_view s, double& v) {
  const std::string_view t = trim(s);
  const char* b = t.data();
  const char* e = t.data() + t.size();
  if (b != e && *b == '+') ++b;
  if (plain_decimal(b, e, v)) return true;
  const auto r = std::from_chars(b, e, v);
  return b != e && r.ec == std::errc() && r.ptr == e && std::isfinite(v);
}

std::string MotionFileHeader::get(const std::string& key) const {
  for (const auto& [k, v] : fields)
    if (k == key) return v;
  return {};
}

Motion parse_motion_csv(std::string_view text, const std::string& fname, MotionFileHeader* header_out) {
  const std::size_t file_bytes = text.size();
  MotionFileHeader h;
  std::size_t lineno = 0, pos = 0;
  bool columns_seen = false;
  std::vector<double> a;
  double dt = 0.0;
  long long expected = -1;
  std::vector<std::pair<std::string, std::size_t>> field_lines;  // header key → its line
  const auto check_time = [&](double t, std::size_t line_number) {
    const double tk = dt * static_cast<double>(a.size());
    if (std::abs(t - tk) > 1e-6 + 1e-6 * dt)
      throw InputError(fname, line_number,
                       fmt::format("time {} s does not match sample {} at dt = {} s "
                                   "(expected {} s)",
                                   t, a.size(), dt, tk));
  };
  // Lines as std::getline gives them (the last one may lack its '\n'), viewed in place.
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    std::string_view line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!columns_seen) {
      if (!line.empty() && line.front() == '#') {
        const std::string_view body = trim(line.substr(1));
        const auto colon = body.find(':');
        if (colon != std::string_view::npos) {
          h.fields.emplace_back(std::string(trim(body.substr(0, colon))), std::string(trim(body.substr(colon + 1))));
          field_lines.emplace_back(h.fields.back().first, lineno);
        }
        continue;
      }
      // A header error names the field's own line (else the column header's, where it is missed).
      const auto at = [&](const char* key) {
        for (const auto& [k, l] : field_lines)
          if (k == key) return l;
        return lineno;
      };
      if (h.get("format") != kFormat)
        throw InputError(
            fname, at("format"),
            fmt::format("header field 'format' must be {}, got \"{}\"", kFormat, h.get("format")));
      if (h.get("units") != kUnits)
        throw InputError(
            fname, at("units"),
            fmt::format("header field 'units' must be \"{}\", got \"{}\"", kUnits, h.get("units")));
      if (!parse_motion_number(h.get("dt"), dt) || !(dt > 0.0))
        throw InputError(fname, at("dt"),
                         fmt::format("header field 'dt' must be a positive number of "
                                     "seconds, got \"{}\"",
                                     h.get("dt")));
      double n = 0.0;
      if (!parse_motion_number(h.get("samples"), n) || n < 2 || n != std::floor(n))
        throw InputError(fname, at("samples"),
                         fmt::format("header field 'samples' must be a whole number "
                                     "≥ 2, got \"{}\"",
                                     h.get("samples")));
      // Capped before the cast (1e300 would be undefined behaviour) and before any allocation:
      // no more samples than the file has bytes / 4 ("0,0\n" is the shortest data line).
      if (n > static_cast<double>(std::max<std::uintmax_t>(file_bytes / 4, 2)))
        throw InputError(fname, at("samples"),
                         fmt::format("header field 'samples' = {} is more than a file of {} bytes can hold",
                                     h.get("samples"), file_bytes));
      expected = static_cast<long long>(n);
      if (trim(line) != kColumns)
        throw InputError(
            fname, lineno,
            fmt::format("expected the column header '{}', got \"{}\"", kColumns, line));
      columns_seen = true;
      a.reserve(static_cast<std::size_t>(expected));
      // Its fresh heap pages made present at once (three motions: 21 pages on a cold check).
      detail::populate_for_writing(a.data(), a.capacity() * sizeof(double));
      continue;
    }
    double t = 0.0, v = 0.0;
    if (trim(line).empty()) continue;
    const auto comma = line.find(',');
    if (comma == std::string_view::npos || !parse_motion_number(line.substr(0, comma), t) ||
        !parse_motion_number(line.substr(comma + 1), v))
      throw InputError(fname, lineno,
                       fmt::format("expected 't_s,acc_gal' numbers, got \"{}\"", line));
    check_time(t, lineno);
    a.push_back(v);
    // The lines that follow in the generator's own form take the fast path (plain_data_line);
    // the first other line goes back to the loop above, with its line number.
    const char* const end = text.data() + text.size();
    for (const char* next = nullptr; pos < text.size() && plain_data_line(text.data() + pos, end, t, v, next);) {
      pos = static_cast<std::size_t>(next - text.data());
      ++lineno;
      check_time(t, lineno);
      a.push_back(v);
    }
  }
  if (!columns_seen) throw InputError(fname, lineno, "no column header 't_s,acc_gal' found");
  if (static_cast<long long>(a.size()) != expected)
    throw InputError(fname, lineno,
                     fmt::format("header says {} samples, the file has {}", expected, a.size()));
  Provenance p;
  p.source = fname;
  p.format = kFormat;
  p.notes = h.get("generator").empty() ? "" : "generated: " + h.get("generator");
  p.unit_origin = "header";  // the column header names the unit (t_s,acc_gal)
  if (header_out) *header_out = h;
  return Motion(std::move(a), dt, AccelUnit::gal, 0.0, std::move(p));
}

namespace {
std::string read_motion_bytes(const std::filesystem::path& file) {
  std::string text;
  const detail::ReadStatus status = detail::read_file(file, text, kMaxTraceBytes);
  if (status == detail::ReadStatus::open_failed)
    throw InputError(file.string(), 0, "cannot open the design-motion file");
  if (status != detail::ReadStatus::ok) throw InputError(file.string(), 0, detail::read_status_text(status));
  return text;
}
}  // namespace

bool motion_file_ok(const struct stat& st) {
  return S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) <= kMaxTraceBytes;
}

std::string read_motion_csv_bytes(const std::filesystem::path& file) {
  require_regular_file(file, kMaxTraceBytes, "design-motion");
  note_input_file(file);  // no output of this run may replace it
  return read_motion_bytes(file);
}

std::string read_motion_csv_bytes(const std::filesystem::path& file, const struct stat& checked) {
  // What require_regular_file and note_input_file would find by their own stat of the name.
  note_input_file_id(static_cast<unsigned long long>(checked.st_dev), static_cast<unsigned long long>(checked.st_ino));
  return read_motion_bytes(file);
}

Motion read_motion_csv(const std::filesystem::path& file, MotionFileHeader* header_out) {
  return parse_motion_csv(read_motion_csv_bytes(file), file.string(), header_out);
}

void write_motion_csv(const std::filesystem::path& file, const Motion& m,
                      const std::vector<std::pair<std::string, std::string>>& fields) {
  std::string out;
  out.reserve(m.size() * 24 + 1024);
  out += "# runsafe design motion\n";
  out += fmt::format("# format: {}\n# units: {}\n# dt: {}\n# samples: {}\n", kFormat, kUnits,
                     m.dt(), m.size());
  for (const auto& [k, v] : fields) {
    if (k.find(':') != std::string::npos || v.find('\n') != std::string::npos)
      throw Error(
          fmt::format("motion header field '{}': keys must not contain ':' and values no "
                      "line breaks",
                      k));
    out += fmt::format("# {}: {}\n", k, v);
  }
  out += kColumns;
  out += '\n';
  const auto s = m.samples();
  for (std::size_t k = 0; k < s.size(); ++k) {
    double g = s[k] * 100.0;  // m/s² → gal
    // Print -0.0000 as 0.0000 so the text does not depend on the sign of tiny values.
    std::string v = fmt::format("{:.4f}", g);
    if (v == "-0.0000") v = "0.0000";
    out += fmt::format("{:.6f},{}\n", m.dt() * static_cast<double>(k), v);
  }
  write_output_file(file, out);  // the shared writer: unique temp, lock, no clobbering
}

}  // namespace runsafe
