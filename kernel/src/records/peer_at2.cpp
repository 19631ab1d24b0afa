// PEER NGA strong-motion database .AT2 reader (acceleration in g).
//
// Four header lines, then free-format values, five to a line:
//   1  PEER NGA STRONG MOTION DATABASE RECORD
//   2  event, date, station, component          (comma separated; free text)
//   3  ACCELERATION TIME SERIES IN UNITS OF G    (old files: "TIME HISTORY")
//   4  NPTS=  16396, DT=   .0050 SEC             (NGA-West2)  or  "4096 0.0100 NPTS, DT" (old)
#include <algorithm>

#include "last_value.hpp"
#include "runsafe/hash.hpp"
#include "text_scan.hpp"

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

/// The numbers of a token holding Fortran-style numbers run together ("-1.2E-03-4.5E-03"): a sign
/// that follows a digit or '.' starts a new number (starts_number, which the last-value check
/// cuts by too). Returns false if a piece is not a number.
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
  // A cut inside the last value (last_value.hpp): the data begin after the four header lines.
  LineCursor c(bytes);
  std::string_view line;
  for (int k = 0; k < 4; ++k) c.next(line);
  check_last_value(bytes, c.offset(), bytes.size(), ValueSeparators::peer, "PEER AT2", name);
  return m;
}

}  // namespace runsafe::records_detail
