// COSMOS V2 (corrected acceleration) reader, COSMOS strong-motion data format v01.20.
//
//   Corrected acceleration    (Format v01.20 with 13 text lines)      <- n text lines
//   ...
//    100 Integer-header values follow on  10 lines, Format= (10I8)
//    100 Real-header values follow on  20 lines, Format= (5F15.6)
//      6 Comment line(s) follow, each starting with a "|":
//      42000 acceleration pts, approx  210 secs, units=cm/sec2(04),Format=(1E15.6)
//   <values in the Fortran fixed-width format given>
//   End-of-data for ...
// The time step is real header #62 (sampling interval, msec); #64/#65 are the peak and its time.
#include <algorithm>
#include <cmath>

#include "last_value.hpp"
#include "runsafe/hash.hpp"
#include "text_scan.hpp"

namespace runsafe::records_detail {
namespace {

constexpr double kUnknown = -999.0;  // COSMOS "unknown/unspecified" value

struct FortranFormat {
  std::size_t per_line = 0;
  std::size_t width = 0;
};

/// Parses "(10I8)", "(5F15.6)", "(1E15.6)".
std::optional<FortranFormat> parse_fortran_format(std::string_view s) {
  const auto l = s.find('('), r = s.find(')', l == std::string_view::npos ? 0 : l);
  if (l == std::string_view::npos || r == std::string_view::npos) return std::nullopt;
  std::string_view f = trim(s.substr(l + 1, r - l - 1));
  std::size_t i = 0;
  while (i < f.size() && f[i] >= '0' && f[i] <= '9') ++i;
  const auto n = i ? to_int(f.substr(0, i)) : std::optional<long long>(1);
  if (!n || i >= f.size()) return std::nullopt;
  const char letter = static_cast<char>(upper(f.substr(i, 1))[0]);
  if (letter != 'I' && letter != 'F' && letter != 'E' && letter != 'G' && letter != 'D')
    return std::nullopt;
  std::size_t j = i + 1;
  while (j < f.size() && f[j] >= '0' && f[j] <= '9') ++j;
  const auto w = to_int(f.substr(i + 1, j - i - 1));
  if (!w || *w <= 0 || *w > 100 || *n <= 0 || *n > 1000) return std::nullopt;
  return FortranFormat{static_cast<std::size_t>(*n), static_cast<std::size_t>(*w)};
}

/// The header states the record's duration twice besides NPTS and DT: real header #63 (length
/// of the series, sec) and the data header's "approx <n> secs". A slip of the time step (#62) or
/// of the point count makes NPTS x DT disagree with both, whatever the record's content: the one
/// time-step check that does not rest on what earthquakes look like (issue 23 item 1). An
/// unknown (-999) or absent statement is not checked. Tolerance: 5 % (the statements are rounded;
/// "approx" to whole seconds, hence also 1 s), far inside the factor 2 of the smallest slip.
void check_stated_duration(long long npts, double dt_ms, double length_s, const std::string& data_header_upper,
                           const std::string& name, std::size_t data_head) {
  const double n_dt = static_cast<double>(npts) * dt_ms / 1000.0;
  auto agrees = [&](double stated, double abs_tol) {
    return std::abs(n_dt - stated) <= std::max(0.05 * stated, abs_tol + dt_ms / 1000.0);
  };
  const auto disagree = [&](const std::string& where, double stated) {
    return InputError(name, data_head,
                      fmt::format("COSMOS: {} points x {:g} s (real header #62, {:g} msec) = {:g} s, but {} says {:g} s: "
                                  "the time step or the point count is wrong (a record whose time step slipped "
                                  "gives a wrong verdict)",
                                  npts, dt_ms / 1000.0, dt_ms, n_dt, where, stated));
  };
  if (length_s != kUnknown && length_s > 0.0 && std::isfinite(length_s) && !agrees(length_s, 0.0))
    throw disagree("real header #63 (length of the series)", length_s);
  const auto ap = data_header_upper.find("APPROX");
  const auto se = data_header_upper.find("SEC", ap == std::string::npos ? 0 : ap);
  if (ap != std::string::npos && se != std::string::npos) {
    const auto t = tokens(std::string_view(data_header_upper).substr(ap + 6, se - ap - 6));
    const auto approx = t.size() == 1 ? to_double(t[0]) : std::nullopt;
    if (approx && *approx > 0.0 && !agrees(*approx, 1.0))
      throw disagree(fmt::format("the data header (\"approx {:g} secs\", line {})", *approx, data_head), *approx);
  }
}

/// Leading integer of a trimmed line ("  100 Integer-header values ...").
std::optional<long long> leading_int(std::string_view line) {
  const auto t = tokens(line);
  if (t.empty()) return std::nullopt;
  return to_int(t[0]);
}

/// Reads `count` values laid out `fmt.per_line` to a line in fields of `fmt.width` characters
/// (whitespace-separated tokens are accepted as well). `what` names the block in messages.
std::vector<double> read_block(LineCursor& c, std::size_t count, const FortranFormat& fmt_,
                               const std::string& name, std::string_view what, std::size_t head_line) {
  std::vector<double> v;
  // Counts come from the file: never trusted beyond what the bytes left can hold (a value takes
  // at least one character), so the samples are written once without regrowth.
  v.reserve(std::min<std::size_t>(count, c.remaining_bytes() + 1));
  std::string_view line;
  while (v.size() < count) {
    if (!c.next(line))
      throw InputError(name, c.line(),
                       fmt::format("COSMOS: file ends after {} of {} {} values (line {}); truncated "
                                   "file?",
                                   v.size(), count, what, head_line));
    if (upper(line).find("END-OF-DATA") != std::string::npos)
      throw InputError(name, c.line(),
                       fmt::format("COSMOS: data ends after {} of {} {} values (\"End-of-data\" "
                                   "here; count from line {})",
                                   v.size(), count, what, head_line));
    const std::size_t want = std::min(fmt_.per_line, count - v.size());
    std::vector<double> got;
    bool fixed_ok = true;
    for (std::size_t k = 0; k < want; ++k) {
      const std::size_t at = k * fmt_.width;
      const auto field = at < line.size() ? trim(line.substr(at, fmt_.width)) : std::string_view{};
      const auto x = to_double(field);
      if (!x) {
        fixed_ok = false;
        break;
      }
      got.push_back(*x);
    }
    if (fixed_ok && trim(line.substr(std::min(line.size(), want * fmt_.width))).empty()) {
      v.insert(v.end(), got.begin(), got.end());
      continue;
    }
    // Not in fixed columns: accept whitespace-separated numbers, exactly `want` of them.
    const auto t = tokens(line);
    if (t.size() != want)
      throw InputError(name, c.line(),
                       fmt::format("COSMOS: expected {} {} value(s) on this line (format {}x{} "
                                   "columns, line {}), got {} field(s)",
                                   want, what, fmt_.per_line, fmt_.width, head_line, t.size()));
    for (std::size_t k = 0; k < t.size(); ++k)
      v.push_back(number_or_throw(t[k], name, c.line(), fmt::format("{} value {}", what, v.size() + 1)));
  }
  return v;
}

}  // namespace

bool looks_like_cosmos_v2(std::string_view bytes) {
  LineCursor c(bytes);
  std::string_view l;
  if (!c.next(l)) return false;
  const std::string u = upper(l);
  return u.find("(FORMAT V") != std::string::npos && u.find("TEXT LINES") != std::string::npos;
}

Motion parse_cosmos_v2(std::string_view bytes, const std::string& name, const RecordOptions& o) {
  LineCursor c(bytes);
  std::string_view line;
  if (!c.next(line)) throw InputError(name, 1, "COSMOS: empty file");
  const std::string u1 = upper(line);
  const auto fpos = u1.find("(FORMAT V");
  const auto wpos = u1.find(" WITH ");
  if (fpos == std::string::npos || wpos == std::string::npos || u1.find("TEXT LINES") == std::string::npos)
    throw InputError(name, 1,
                     fmt::format("COSMOS: expected \"<type>  (Format v01.20 with 13 text lines)\", "
                                 "got \"{}\"",
                                 printable(trim(line))));
  if (!starts_with(u1, "CORRECTED ACCELERATION"))
    throw InputError(name, 1,
                     fmt::format("COSMOS V2: expected a \"Corrected acceleration\" file, got \"{}\"",
                                 printable(trim(std::string_view(line).substr(0, fpos)))));
  const auto ntext_tok = tokens(std::string_view(u1).substr(wpos + 6));
  const auto ntext = ntext_tok.empty() ? std::nullopt : to_int(ntext_tok[0]);
  if (!ntext || *ntext < 1 || *ntext > 1000)
    throw InputError(name, 1, "COSMOS: expected the number of text lines (\"with <n> text lines\")");
  std::vector<std::string> text{std::string(line)};
  for (long long k = 1; k < *ntext; ++k) {
    if (!c.next(line))
      throw InputError(name, c.line(),
                       fmt::format("COSMOS: file ends in the text header ({} lines expected)", *ntext));
    text.emplace_back(line);
  }

  // Integer and real headers: "<n> Integer-header values follow on <m> lines, Format= (10I8)".
  auto header_block = [&](std::string_view kind) {
    if (!c.next(line))
      throw InputError(name, c.line() + 1, fmt::format("COSMOS: file ends before the {} header", kind));
    const std::size_t at = c.line();
    const std::string u = upper(line);
    const auto n = leading_int(line);
    const auto f = parse_fortran_format(line.substr(std::min(line.size(), u.find("FORMAT"))));
    if (u.find(upper(kind)) == std::string::npos || !n || *n < 1 || *n > 10000 || !f)
      throw InputError(name, at,
                       fmt::format("COSMOS: expected \"<n> {}-header values follow on <m> lines, "
                                   "Format= (<k><I|F><w>)\", got \"{}\"",
                                   kind, printable(trim(line))));
    return read_block(c, static_cast<std::size_t>(*n), *f, name, fmt::format("{}-header", kind), at);
  };
  header_block("Integer");
  const std::vector<double> real = header_block("Real");

  // Comments.
  if (!c.next(line) || upper(line).find("COMMENT") == std::string::npos || !leading_int(line))
    throw InputError(name, c.line(), "COSMOS: expected \"<n> Comment line(s) follow\"");
  const long long ncomment = *leading_int(line);
  std::string scnl;
  for (long long k = 0; k < ncomment; ++k) {
    if (!c.next(line))
      throw InputError(name, c.line(), fmt::format("COSMOS: file ends in the {} comment lines", ncomment));
    const auto s = line.find("<SCNL>");
    if (s != std::string_view::npos) {
      const auto t = tokens(line.substr(s + 6));
      if (!t.empty()) scnl = std::string(t[0]);
    }
  }

  // Data header: "42000 acceleration pts, approx 210 secs, units=cm/sec2(04),Format=(1E15.6)".
  if (!c.next(line)) throw InputError(name, c.line() + 1, "COSMOS: file ends before the data header");
  const std::size_t data_head = c.line();
  const std::string ud = upper(line);
  const auto npts = leading_int(line);
  const auto ffmt = parse_fortran_format(line.substr(std::min(line.size(), ud.find("FORMAT"))));
  if (!npts || ud.find("PTS") == std::string::npos || !ffmt)
    throw InputError(name, data_head,
                     fmt::format("COSMOS: expected \"<n> acceleration pts, ..., units=<u>(<code>), "
                                 "Format=(<k>E<w>.<d>)\", got \"{}\"",
                                 printable(trim(line))));
  if (ud.find("ACCELERATION") == std::string::npos)
    throw InputError(name, data_head, "COSMOS: expected acceleration values (\"acceleration pts\")");
  if (*npts < 2 || *npts > 100000000)
    throw InputError(name, data_head, fmt::format("COSMOS: expected at least 2 points, got {}", *npts));
  const auto upos = ud.find("UNITS=");
  if (upos == std::string::npos)
    throw InputError(name, data_head, "COSMOS: the data header gives no \"units=\"");
  std::string_view utext = std::string_view(line).substr(upos + 6);
  utext = utext.substr(0, std::min(utext.find('('), utext.find(',')));
  AccelUnit unit{};
  try {
    unit = parse_accel_unit(trim(utext));
  } catch (const Error&) {
    throw InputError(name, data_head,
                     fmt::format("COSMOS: units: expected cm/sec2, m/sec2 or g, got \"{}\"",
                                 printable(trim(utext))));
  }
  check_unit(unit, o, name, data_head, "COSMOS V2");

  // dt from real header #62 (msec), as the format defines; the text header is not trusted.
  if (real.size() < 65)
    throw InputError(name, 0,
                     fmt::format("COSMOS: the real header has {} values; #62 (sampling interval) "
                                 "is needed",
                                 real.size()));
  const double dt_ms = real[61];
  if (dt_ms == kUnknown || !(dt_ms > 0.0))
    throw InputError(name, 0,
                     fmt::format("COSMOS: real header #62 (sampling interval, msec) is {}; the time "
                                 "step is unknown",
                                 dt_ms));

  check_stated_duration(*npts, dt_ms, real[62], ud, name, data_head);

  const std::size_t data_begin = c.offset();
  std::vector<double> a =
      read_block(c, static_cast<std::size_t>(*npts), *ffmt, name, "acceleration", data_head);
  // Fortran right-aligns each value in its field of the declared format: a last value cut and given
  // a line break again ends before its field's end (last_value.hpp), an E or F value also shows it
  // in its shape.
  {
    DeclaredFields fields;
    fields.width = ffmt->width;
    fields.line = data_head;
    const std::string_view f = std::string_view(line).substr(std::min(line.size(), ud.find("FORMAT")));
    const auto l = f.find('('), r = f.find(')');
    if (l != std::string_view::npos && r != std::string_view::npos && r > l) fields.format = f.substr(l, r - l + 1);
    check_last_value(bytes, data_begin, c.offset(), ValueSeparators::blanks, "COSMOS V2", name, fields);
  }
  // After the values: "End-of-data", another section header, or the end of the file.
  while (c.next(line)) {
    if (trim(line).empty()) continue;
    const std::string u = upper(line);
    if (u.find("END-OF-DATA") != std::string::npos || u.find(" PTS") != std::string::npos) break;
    throw InputError(name, c.line(),
                     fmt::format("COSMOS: more values than the {} points announced on line {} "
                                 "(expected \"End-of-data\")",
                                 *npts, data_head));
  }

  Provenance p;
  p.source = name;
  p.format = "cosmos-v2";
  p.sha256 = sha256_hex(bytes);
  // SEED channel from "<SCNL>STA.CHA.NET.LOC": last letter Z/N/E gives the direction.
  if (!scnl.empty()) {
    const auto d1 = scnl.find('.');
    const auto d2 = scnl.find('.', d1 == std::string::npos ? scnl.size() : d1 + 1);
    if (d1 != std::string::npos && d2 != std::string::npos) {
      const std::string cha = upper(scnl.substr(d1 + 1, d2 - d1 - 1));
      p.station = printable(scnl.substr(0, d1), 20);
      if (!cha.empty()) {
        const char last = cha.back();
        p.component = last == 'Z' ? "UD" : last == 'N' ? "NS" : last == 'E' ? "EW" : printable(cha, 8);
      }
    }
  }
  if (text.size() >= 2) p.event = printable(trim(text[1]), 120);
  p.notes = fmt::format("COSMOS V2 {}, values in {}, dt = real header #62 = {} ms",
                        printable(trim(std::string_view(text[0]).substr(fpos)), 40), unit_name(unit),
                        dt_ms);
  if (real[63] != kUnknown)
    p.notes += fmt::format("; header peak {} at {} s (real #64/#65)", real[63], real[64]);
  return Motion(std::move(a), dt_ms / 1000.0, unit, 0.0, std::move(p));
}

}  // namespace runsafe::records_detail
