// PEER NGA strong-motion database .AT2 reader (acceleration in g).
//
// Four header lines, then free-format values, five to a line:
//   1  PEER NGA STRONG MOTION DATABASE RECORD
//   2  event, date, station, component          (comma separated; free text)
//   3  ACCELERATION TIME SERIES IN UNITS OF G    (old files: "TIME HISTORY")
//   4  NPTS=  16396, DT=   .0050 SEC             (NGA-West2)  or  "4096 0.0100 NPTS, DT" (old)
#include <algorithm>

#include "text_scan.hpp"
#include "runsafe/hash.hpp"

namespace runsafe::records_detail {
namespace {

/// Number that follows `key` (e.g. "NPTS=") in the upper-cased line, if any.
std::optional<std::string_view> value_after(std::string_view up_line, std::string_view original,
                                            std::string_view key) {
  const auto p = up_line.find(key);
  if (p == std::string_view::npos) return std::nullopt;
  std::size_t i = p + key.size();
  while (i < original.size() && is_blank_char(original[i])) ++i;
  std::size_t j = i;
  while (j < original.size() && original[j] != ',' && !is_blank_char(original[j])) ++j;
  return original.substr(i, j - i);
}

/// How a value is written: its exponent's digits (-1: none) and its digits after the point (-1: no
/// point). A file cut inside its last value and given a line break again (an editor adds one)
/// still holds NPTS numbers; only the last one's shape shows the cut ("-.1790158E-03" ->
/// "-.179015", a sample about 1000x too large).
struct ValueShape {
  int exponent_digits = -1;
  int fraction_digits = -1;
};
ValueShape shape_of(std::string_view v) {
  // One pass (it runs for every value of the file): digits after the point, then after the 'E'.
  ValueShape s;
  int* counting = nullptr;
  for (const char c : v) {
    if (c >= '0' && c <= '9') {
      if (counting) ++*counting;
    } else if (c == '.') {
      s.fraction_digits = 0;
      counting = &s.fraction_digits;
    } else if (c == 'e' || c == 'E') {
      s.exponent_digits = 0;
      counting = &s.exponent_digits;
    }
  }
  return s;
}

/// What the values before the last have in common (the evidence a last value is measured by).
struct ShapeEvidence {
  std::size_t values = 0;
  bool all_exponent = true, no_exponent = true;
  int fewest_exponent_digits = 1 << 20;
  int fraction_digits = -2;  // the count all share; -3 once two differ
  std::string_view example;  // the value before the last, for the message
  void add(const ValueShape& s, std::string_view text) {
    ++values;
    all_exponent = all_exponent && s.exponent_digits >= 0;
    no_exponent = no_exponent && s.exponent_digits < 0;
    if (s.exponent_digits >= 0) fewest_exponent_digits = std::min(fewest_exponent_digits, s.exponent_digits);
    fraction_digits = fraction_digits == -2 || fraction_digits == s.fraction_digits ? s.fraction_digits : -3;
    example = text;
  }
  /// Why `last` (its text `text`) looks cut: the whole message, or empty.
  std::string cut(const ValueShape& last, std::string_view text) const {
    if (values == 0) return {};
    std::string why;
    if (all_exponent && last.exponent_digits < 0)
      why = "has no exponent, while every other value is in E-notation";
    else if (all_exponent && last.exponent_digits < fewest_exponent_digits)
      why = fmt::format("has {} exponent digit(s), while every other value has at least {}", last.exponent_digits,
                        fewest_exponent_digits);
    else if (no_exponent && fraction_digits >= 1 && last.fraction_digits < fraction_digits)
      why = fmt::format("has {} digit(s) after the point, while every other value has {}",
                        std::max(last.fraction_digits, 0), fraction_digits);
    if (why.empty()) return {};
    return fmt::format("PEER AT2: the last value \"{}\" {} (e.g. \"{}\"): the file looks cut inside its last value "
                       "(truncated file?)",
                       printable(text), why, printable(example));
  }
};

/// Whether a sign at tok[i] starts a new number of a token holding Fortran-style numbers run
/// together: it follows a digit or '.'.
inline bool starts_number(std::string_view tok, std::size_t i) {
  return (tok[i] == '-' || tok[i] == '+') && ((tok[i - 1] >= '0' && tok[i - 1] <= '9') || tok[i - 1] == '.');
}

/// Where a token holding Fortran-style numbers run together ("-1.2E-03-4.5E-03") is cut: a sign
/// that follows a digit or '.' starts a new number. Calls `piece` with each number's text.
template <class Piece>
void for_each_piece(std::string_view tok, Piece&& piece) {
  std::size_t start = 0;
  for (std::size_t i = 1; i <= tok.size(); ++i) {
    const bool cut = i == tok.size() || starts_number(tok, i);
    if (!cut) continue;
    piece(tok.substr(start, i - start));
    start = i;
  }
}

/// The numbers of a token, one or run together, cut as for_each_piece cuts (its own loop: with
/// for_each_piece here GCC 12 compiled the reading loop ~25 instructions a value longer, callgrind).
/// Returns false if a piece is not a number.
bool split_values(std::string_view tok, std::vector<double>& out) {
  if (const auto v = to_double(tok)) {
    out.push_back(*v);
    return true;
  }
  std::size_t start = 0;
  for (std::size_t i = 1; i <= tok.size(); ++i) {
    const bool cut = i == tok.size() || starts_number(tok, i);
    if (!cut) continue;
    const auto v = to_double(tok.substr(start, i - start));
    if (!v) return false;
    out.push_back(*v);
    start = i;
  }
  return true;
}

/// Refuses a last value cut by a truncation (see ValueShape). The others are looked at only when
/// the last value has no exponent or one of fewer than two digits (every E-notation writer gives
/// two: Fortran's E15.7, C's %E), so a whole file is walked again only then.
[[gnu::noinline]] void check_last_value(std::string_view bytes, const std::string& name) {
  // The last line with a value, found from the end (the reading loop keeps no more state).
  std::size_t end = bytes.size();
  while (end > 0 && (is_blank_char(bytes[end - 1]) || bytes[end - 1] == '\n')) --end;
  const std::size_t nl = end == 0 ? std::string_view::npos : bytes.rfind('\n', end - 1);
  const std::size_t begin = nl == std::string_view::npos ? 0 : nl + 1;
  const auto t = tokens(bytes.substr(begin, end - begin));
  if (t.empty()) return;
  std::string_view last;
  for_each_piece(t.back(), [&](std::string_view p) { last = p; });
  const ValueShape shape = shape_of(last);
  if (shape.exponent_digits >= 2) return;
  ShapeEvidence others;
  std::string_view previous;
  LineCursor c(bytes);
  std::string_view line;
  for (int k = 0; k < 4; ++k) c.next(line);  // the header
  while (c.next(line))
    for (const auto tok : tokens(line))
      for_each_piece(tok, [&](std::string_view p) {
        if (!previous.empty()) others.add(shape_of(previous), previous);
        previous = p;
      });
  if (const std::string why = others.cut(shape, last); !why.empty()) {
    // Counted here (only on a refusal), from the start of the file.
    const std::size_t line_no = 1 + static_cast<std::size_t>(std::count(bytes.data(), last.data(), '\n'));
    throw InputError(name, line_no, why);
  }
}

}  // namespace

bool looks_like_peer_at2(std::string_view bytes) {
  LineCursor c(bytes);
  std::string_view l1, l2, l3, l4;
  if (!c.next(l1) || !c.next(l2) || !c.next(l3) || !c.next(l4)) return false;
  const std::string u1 = upper(l1), u3 = upper(l3), u4 = upper(l4);
  const bool peer = u1.find("PEER") != std::string::npos;
  const bool units = u3.find("UNITS OF") != std::string::npos;
  const bool npts = u4.find("NPTS") != std::string::npos && u4.find("DT") != std::string::npos;
  return npts && (peer || units);
}

namespace {
// The reading itself; parse_peer_at2 adds the last-value check. Two functions: a call after the
// reading loop in the same function cost that loop ~25 instructions a value (GCC 12, callgrind).
Motion read_peer_at2(std::string_view bytes, const std::string& name, const RecordOptions& o) {
  LineCursor c(bytes);
  std::string_view hdr[4];
  for (int k = 0; k < 4; ++k)
    if (!c.next(hdr[k]))
      throw InputError(name, c.line(),
                       fmt::format("PEER AT2: file ends in the header after {} line(s); expected 4 "
                                   "header lines (title, event, units, NPTS/DT)",
                                   c.line()));

  // Line 3: quantity and unit.
  const std::string u3 = upper(hdr[2]);
  if (u3.find("VELOCITY") != std::string::npos || u3.find("DISPLACEMENT") != std::string::npos)
    throw InputError(name, 3,
                     fmt::format("PEER AT2: expected an acceleration record, line 3 says \"{}\"",
                                 printable(trim(hdr[2]))));
  const auto up = u3.find("UNITS OF");
  if (up == std::string::npos)
    throw InputError(name, 3,
                     fmt::format("PEER AT2: expected \"ACCELERATION ... IN UNITS OF G\", got \"{}\"",
                                 printable(trim(hdr[2]))));
  const std::string unit_text(trim(std::string_view(u3).substr(up + 8)));
  AccelUnit unit = AccelUnit::g;
  if (unit_text != "G") {
    try {
      unit = parse_accel_unit(unit_text);
    } catch (const Error&) {
      throw InputError(name, 3,
                       fmt::format("PEER AT2: unknown unit \"{}\" (expected G)", printable(unit_text)));
    }
  }

  check_unit(unit, o, name, 3, "PEER AT2");

  // Line 4: NPTS and DT, new or old style.
  const std::string u4 = upper(hdr[3]);
  std::optional<long long> npts;
  std::optional<double> dt;
  std::string npts_tok, dt_tok;
  if (u4.find("NPTS=") != std::string::npos) {
    if (auto s = value_after(u4, hdr[3], "NPTS=")) npts_tok = std::string(*s);
    if (auto s = value_after(u4, hdr[3], "DT=")) dt_tok = std::string(*s);
    if (dt_tok.empty())
      throw InputError(name, 4, "PEER AT2: missing time step: expected \"DT= <seconds> SEC\" on line 4");
  } else {
    const auto t = tokens(hdr[3]);
    if (t.size() < 2 || u4.find("NPTS") == std::string::npos || u4.find("DT") == std::string::npos)
      throw InputError(name, 4,
                       fmt::format("PEER AT2: expected \"NPTS= n, DT= dt SEC\" or \"n dt NPTS, DT\" "
                                   "on line 4, got \"{}\"",
                                   printable(trim(hdr[3]))));
    npts_tok = std::string(t[0]);
    dt_tok = std::string(t[1]);
  }
  npts = to_int(npts_tok);
  if (!npts || *npts < 2)
    throw InputError(name, 4,
                     fmt::format("PEER AT2: NPTS: expected an integer >= 2, got \"{}\"",
                                 printable(npts_tok)));
  dt = to_double(dt_tok);
  if (!dt || !(*dt > 0.0))
    throw InputError(name, 4,
                     fmt::format("PEER AT2: DT: expected a time step > 0 [s], got \"{}\"",
                                 printable(dt_tok)));

  // Data.
  std::vector<double> a;
  a.reserve(safe_reserve(*npts, bytes.size(), 2));
  std::string_view line;
  std::size_t last_data_line = 4;
  while (c.next(line)) {
    const auto t = tokens(line);
    if (t.empty()) continue;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const std::size_t before = a.size();
      if (!split_values(t[k], a))
        throw InputError(name, c.line(),
                         fmt::format("PEER AT2: value {} on the line: expected a number, got \"{}\"",
                                     k + 1, printable(t[k])));
      if (a.size() > static_cast<std::size_t>(*npts))
        throw InputError(name, c.line(),
                         fmt::format("PEER AT2: more values than NPTS = {} (line 4): value {} found",
                                     *npts, before + 1));
    }
    last_data_line = c.line();
  }
  if (a.size() < static_cast<std::size_t>(*npts))
    throw InputError(name, last_data_line,
                     fmt::format("PEER AT2: file ends after {} values; NPTS = {} (line 4) expected "
                                 "(truncated file?)",
                                 a.size(), *npts));

  Provenance p;
  p.source = name;
  p.format = "peer-at2";
  p.sha256 = sha256_hex(bytes);
  // Line 2: "event..., station, component" (free text; split on commas when there are 3+ parts).
  std::vector<std::string> parts;
  {
    std::string_view s = hdr[1];
    std::size_t i = 0;
    while (true) {
      const auto j = s.find(',', i);
      parts.emplace_back(trim(s.substr(i, j == std::string_view::npos ? s.npos : j - i)));
      if (j == std::string_view::npos) break;
      i = j + 1;
    }
  }
  if (parts.size() >= 3) {
    p.component = printable(parts.back(), 40);
    p.station = printable(parts[parts.size() - 2], 80);
    std::string ev;
    for (std::size_t k = 0; k + 2 < parts.size(); ++k) ev += (k ? ", " : "") + parts[k];
    p.event = printable(ev, 120);
  } else {
    p.event = printable(trim(hdr[1]), 120);
  }
  p.notes = fmt::format("PEER AT2 ({} header), {} values in {}, dt = {} s from line 4",
                        u4.find("NPTS=") != std::string::npos ? "NGA-West2" : "old", a.size(),
                        unit_name(unit), *dt);
  return Motion(std::move(a), *dt, unit, 0.0, std::move(p));
}

}  // namespace

Motion parse_peer_at2(std::string_view bytes, const std::string& name, const RecordOptions& o) {
  Motion m = read_peer_at2(bytes, name, o);
  check_last_value(bytes, name);
  return m;
}

}  // namespace runsafe::records_detail
