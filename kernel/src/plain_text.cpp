#include "runsafe/plain_text.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <cmath>
#include <fmt/format.h>

#include "read_file.hpp"
#include "runsafe/error.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/confine.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/text.hpp"

namespace runsafe {

namespace {

bool is_comment(std::string_view s) {
  const auto p = s.find_first_not_of(" \t\r");
  if (p == std::string_view::npos) return true;
  const char c = s[p];
  return c == '#' || c == '%' || (c == '/' && p + 1 < s.size() && s[p + 1] == '/');
}

// Into `f` (reused from line to line: no allocation per sample).
void split_fields(std::string_view s, std::vector<std::string_view>& f) {
  f.clear();
  std::size_t i = 0;
  auto sep = [](char c) { return c == ',' || c == ';' || c == ' ' || c == '\t' || c == '\r'; };
  while (i < s.size()) {
    while (i < s.size() && sep(s[i]) && s[i] != ',' && s[i] != ';') ++i;
    if (i >= s.size()) break;
    std::size_t j = i;
    while (j < s.size() && !sep(s[j])) ++j;
    f.push_back(s.substr(i, j - i));
    // consume trailing blanks and at most one comma/semicolon
    while (j < s.size() && (s[j] == ' ' || s[j] == '\t' || s[j] == '\r')) ++j;
    if (j < s.size() && (s[j] == ',' || s[j] == ';')) ++j;
    i = j;
  }
}

// With a declared decimal comma: fields are separated by ';', tabs or blanks (a ',' is the
// decimal mark), into `f` as above.
void split_fields_decimal_comma(std::string_view s, std::vector<std::string_view>& f) {
  f.clear();
  std::size_t i = 0;
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (i < s.size()) {
    while (i < s.size() && blank(s[i]) && s[i] != '\t') ++i;
    if (i >= s.size()) break;
    std::size_t j = i;
    while (j < s.size() && !blank(s[j]) && s[j] != ';') ++j;
    f.push_back(s.substr(i, j - i));
    while (j < s.size() && (s[j] == ' ' || s[j] == '\r')) ++j;
    if (j < s.size() && (s[j] == ';' || s[j] == '\t')) ++j;
    i = j;
  }
}

double parse_number(std::string_view tok, const std::string& name, std::size_t line, std::size_t col,
                    char decimal = '.', std::string* scratch = nullptr) {
  const std::string_view original = tok;
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if (decimal == ',' && scratch && tok.find(',') != std::string_view::npos) {
    scratch->assign(tok);
    std::replace(scratch->begin(), scratch->end(), ',', '.');
    tok = *scratch;
  }
  double v = 0.0;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (r.ec != std::errc() || r.ptr != tok.data() + tok.size() || !std::isfinite(v))
    throw InputError(name, line,
                     fmt::format("column {}: expected a finite number, got \"{}\"{}", col + 1,
                                 printable_excerpt(original, 24),  // never a file's line verbatim
                                 decimal == ',' ? " (with the decimal comma declared, fields are separated by ';', "
                                                  "tabs or blanks)"
                                                : ""));
  return v;
}

bool is_number(std::string_view tok) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  double v = 0.0;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size();
}

std::string ascii_lower(std::string_view s) {
  std::string o(s);
  for (char& c : o)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return o;
}

// The names of a header row, split on its own delimiter (names may hold blanks: "Time (s)").
std::vector<std::string> header_names(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
  const char d = line.find(';') != std::string_view::npos    ? ';'
                 : line.find('\t') != std::string_view::npos ? '\t'
                 : line.find(',') != std::string_view::npos  ? ','
                                                             : ' ';
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos <= line.size()) {
    std::size_t e = line.find(d, pos);
    if (e == std::string_view::npos) e = line.size();
    std::string_view n = line.substr(pos, e - pos);
    while (!n.empty() && (n.front() == ' ' || n.front() == '"')) n.remove_prefix(1);
    while (!n.empty() && (n.back() == ' ' || n.back() == '"')) n.remove_suffix(1);
    if (!(d == ' ' && n.empty())) out.emplace_back(n);
    pos = e + 1;
  }
  return out;
}

// A column name that says "time": t, t_s, t [s], time, Time (s), sec, zeit, 時間/時刻.
bool time_like(const std::string& name) {
  const std::string l = ascii_lower(name);
  if (l.find("time") != std::string::npos || l.find("zeit") != std::string::npos || l.find("sec") == 0 ||
      name.find("時") != std::string::npos)
    return true;
  return !l.empty() && l[0] == 't' && (l.size() == 1 || !(l[1] >= 'a' && l[1] <= 'z'));
}

// A unit written into a column name: "acc_m_s2", "a_gal", "acc (g)", "acc [cm/s2]", "ACC_MPS2". A
// bare "_g" is not a unit ("acc_g" may mean ground acceleration): only in brackets.
std::optional<AccelUnit> unit_in_name(const std::string& name) {
  std::string l = ascii_lower(name);
  for (char& c : l)
    if (c == '(' || c == ')' || c == '[' || c == ']') c = ' ';
  // The bracketed forms, as in a comment line.
  for (const char* open : {"(", "["}) {
    const auto i = name.find(open);
    if (i == std::string::npos) continue;
    const auto j = name.find(*open == '(' ? ')' : ']', i + 1);
    if (j == std::string::npos) continue;
    std::string inner = ascii_lower(name.substr(i + 1, j - i - 1));
    while (!inner.empty() && inner.front() == ' ') inner.erase(inner.begin());
    while (!inner.empty() && inner.back() == ' ') inner.pop_back();
    if (inner.size() > 2 && inner.compare(inner.size() - 2, 2, "'s") == 0) inner.resize(inner.size() - 2);
    try {
      return parse_accel_unit(inner);
    } catch (const Error&) {
    }
  }
  // The underscore forms at the end of the name.
  struct Suffix {
    const char* text;
    AccelUnit unit;
  };
  static const Suffix kSuffixes[] = {{"_m_s2", AccelUnit::mps2}, {"_m/s2", AccelUnit::mps2}, {"_mps2", AccelUnit::mps2},
                                     {"_ms2", AccelUnit::mps2},  {"_cm_s2", AccelUnit::gal}, {"_cm/s2", AccelUnit::gal},
                                     {"_gal", AccelUnit::gal}};
  while (!l.empty() && l.back() == ' ') l.pop_back();
  for (const auto& x : kSuffixes) {
    const std::string suf = x.text;
    if (l.size() > suf.size() && l.compare(l.size() - suf.size(), suf.size(), suf) == 0) {
      // "_cm_s2" ends in "_m_s2" too: the longer suffix decides.
      if (suf == "_m_s2" && l.size() >= 6 && l.compare(l.size() - 6, 6, "_cm_s2") == 0) continue;
      return x.unit;
    }
  }
  return std::nullopt;
}

// Decimal commas in a data line that are not declared: a ',' between two digits together with
// another separator (';', a tab, or a blank between fields): "0,01;12,5", "0,01\t12,5", "0,01 12,5".
bool undeclared_decimal_commas(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
  bool digit_comma = false, other_sep = false;
  for (std::size_t i = 1; i + 1 < line.size(); ++i) {
    const char c = line[i];
    const bool prev = line[i - 1] != ' ' && line[i - 1] != '\t' && line[i - 1] != ';' && line[i - 1] != ',';
    if (c == ',' && line[i - 1] >= '0' && line[i - 1] <= '9' && line[i + 1] >= '0' && line[i + 1] <= '9')
      digit_comma = true;
    if ((c == ';' || c == '\t' || c == ' ') && prev) other_sep = true;
  }
  return digit_comma && other_sep;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// Unit named in a comment line next to "acc..." as "(g's)", "(gal)", "[m/s2]"; nullopt if none.
std::optional<AccelUnit> unit_in_comment(std::string_view line) {
  std::string s;
  for (std::size_t i = 0; i < line.size(); ++i) {
    // "²" (UTF-8 C2 B2) -> "2", lower-case ASCII
    if (static_cast<unsigned char>(line[i]) == 0xC2 && i + 1 < line.size() &&
        static_cast<unsigned char>(line[i + 1]) == 0xB2) {
      s += '2';
      ++i;
      continue;
    }
    const char c = line[i];
    s += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  }
  const auto acc = s.find("acc");
  if (acc == std::string::npos) return std::nullopt;
  for (std::size_t i = acc; i < s.size(); ++i) {
    if (s[i] != '(' && s[i] != '[') continue;
    const char close = s[i] == '(' ? ')' : ']';
    const auto j = s.find(close, i + 1);
    if (j == std::string::npos) break;
    std::string inner = s.substr(i + 1, j - i - 1);
    while (!inner.empty() && inner.front() == ' ') inner.erase(inner.begin());
    while (!inner.empty() && inner.back() == ' ') inner.pop_back();
    if (inner.size() > 2 && inner.compare(inner.size() - 2, 2, "'s") == 0) inner.resize(inner.size() - 2);
    try {
      return parse_accel_unit(inner);
    } catch (const Error&) {
      // not a unit, e.g. "(s)" or "(NS)": keep looking
    }
    i = j;
  }
  return std::nullopt;
}

// The lines of a text as std::getline gives them (the last may lack its '\n'), viewed in place.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t nl = text_.find('\n', pos_);
    if (nl == std::string_view::npos) nl = text_.size();
    line = text_.substr(pos_, nl - pos_);
    pos_ = nl + 1;
    return true;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace

Motion parse_plain_text(std::string_view text, const std::string& name, const PlainTextOptions& options) {
  if (options.decimal != '.' && options.decimal != ',')
    throw Error(fmt::format("{}: decimal mark must be '.' or ',', got '{}'", name, options.decimal));
  const bool dc = options.decimal == ',';
  // Lines ending with a bare CR (classic Mac OS) make the whole file one line to this reader:
  // say so, rather than count its columns or report that it holds no samples.
  if (const auto cr = text.find('\r');
      cr != std::string_view::npos && cr + 1 < text.size() && text.find('\n') == std::string_view::npos)
    throw InputError(name, 1,
                     "the lines end with a bare carriage return (CR, no line feed): the file reads as one "
                     "line; convert it to LF or CRLF line ends");
  // One vector per column, sized once for the most samples the text can hold (one per line):
  // the samples are written once and moved into the motion.
  const std::size_t max_lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  std::vector<double> t, a;
  a.reserve(max_lines);
  std::optional<AccelUnit> comment_unit;
  std::size_t comment_unit_line = 0;
  std::string unit_note;  // where the unit came from, when not a comment line
  std::size_t ncols = 0, lineno = 0, first_line = 0, header_line = 0;
  std::vector<std::string> header;  // the header row's names (empty: none)
  std::string header_text;          // for messages
  std::size_t acol = 0, tcol = 0;
  bool with_time = false;
  Lines lines(text);
  std::string_view line;
  std::vector<std::string_view> f;
  std::string scratch;
  auto split = [&](std::string_view l) { dc ? split_fields_decimal_comma(l, f) : split_fields(l, f); };
  // A column chosen by number or name; `what` is "acceleration" or "time".
  auto column_of = [&](int index, const std::string& cname, const char* what) -> std::optional<std::size_t> {
    if (index >= 0) {
      if (static_cast<std::size_t>(index) >= ncols)
        throw InputError(name, first_line,
                         fmt::format("{} column {} requested, the file has {} column{}", what, index + 1, ncols,
                                     ncols == 1 ? "" : "s"));
      return static_cast<std::size_t>(index);
    }
    if (cname.empty()) return std::nullopt;
    if (header.empty())
      throw InputError(name, first_line,
                       fmt::format("{} column \"{}\" requested by name, but the file has no header row (its first "
                                   "line is numbers): choose the column by its number (1 to {})",
                                   what, printable_excerpt(cname, 40), ncols));
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == cname) return i;
    for (std::size_t i = 0; i < header.size(); ++i)
      if (ascii_lower(header[i]) == ascii_lower(cname)) return i;
    throw InputError(name, header_line,
                     fmt::format("{} column \"{}\" is not in the header row (its columns: {})", what,
                                 printable_excerpt(cname, 40), printable_excerpt(joined(header), 120)));
  };
  while (lines.next(line)) {
    ++lineno;
    if (is_comment(line)) {
      if (options.detect_unit && ncols == 0 && !comment_unit) {
        comment_unit = unit_in_comment(line);
        if (comment_unit) comment_unit_line = lineno;
      }
      continue;
    }
    if (ncols == 0 && header.empty()) {
      // The first line that is not a comment: a header row when none of its fields is a number.
      split(line);
      // A header row of names: no field a number, and letters somewhere ("0,00,1,5" is not one).
      bool names = !f.empty(), letters = false;
      for (const auto& x : f) names = names && !is_number(x);
      for (char c : line)
        letters = letters || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || static_cast<unsigned char>(c) >= 0x80;
      names = names && letters;
      if (names) {
        for (char c : line)
          if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') || c == '\x7f')
            throw InputError(name, lineno,
                             fmt::format("expected numbers or a header row of column names, got \"{}\" (control "
                                         "characters)",
                                         printable_excerpt(line, 24)));
        header = header_names(line);
        header_line = lineno;
        header_text = printable_excerpt(line, 80);
        if (options.detect_unit && !comment_unit)
          if ((comment_unit = unit_in_comment(line))) comment_unit_line = lineno;
        continue;
      }
    }
    if (ncols == 0) {
      if (!dc && undeclared_decimal_commas(line))
        throw InputError(name, lineno,
                         fmt::format("decimal commas found (\"{}\": ',' between digits, fields separated by "
                                     "'{}'): read the file with the decimal comma declared",
                                     printable_excerpt(line, 40),
                                     line.find(';') != std::string_view::npos    ? ";"
                                     : line.find('\t') != std::string_view::npos ? "tab"
                                                                                 : "blank"));
      split(line);
      ncols = f.size();
      first_line = lineno;
      if (!header.empty() && header.size() != ncols)
        throw InputError(name, header_line,
                         fmt::format("header row \"{}\" names {} column{}, but line {} has {} field{}{}", header_text,
                                     header.size(), header.size() == 1 ? "" : "s", lineno, ncols,
                                     ncols == 1 ? "" : "s",
                                     // a comma-separated file read with the decimal comma declared
                                     dc ? " (with the decimal comma declared, fields are separated by ';', tabs or "
                                          "blanks)"
                                        : ""));
      const auto chosen_a = column_of(options.column, options.column_name, "acceleration");
      const auto chosen_t = column_of(options.time_column, options.time_column_name, "time");
      if (chosen_t && options.dt)
        throw InputError(name, first_line, "both a time column and a time step were given: give one of them");
      with_time = chosen_t.has_value() || (ncols >= 2 && !options.dt);
      tcol = chosen_t.value_or(0);
      // Which column is the acceleration: the chosen one; else the only one or the second of
      // two; a header must name the first of two as a time for that.
      if (chosen_a) {
        acol = *chosen_a;
      } else if (ncols == 1 ||
                 (ncols == 2 && (!chosen_t || *chosen_t == 0) && (header.empty() || time_like(header[0])))) {
        acol = ncols - 1;
      } else {
        std::string names;
        if (!header.empty()) {
          // Two columns whose first is not named as a time: perhaps two accelerations.
          const bool no_time = ncols == 2 && !time_like(header[0]) && !chosen_t;
          for (std::size_t i = 0; i < header.size(); ++i)
            if (no_time || !(with_time && i == tcol)) names = names.empty() ? header[i] : names;
          throw InputError(name, header_line,
                           fmt::format("header row \"{}\" found ({} columns{}): choose the acceleration column by "
                                       "its name, e.g. {}{}",
                                       header_text, header.size(),
                                       ncols == 2 ? ", the first not named as a time" : "",
                                       printable_excerpt(names, 40),
                                       no_time     ? ", and give the time step or choose the time column"
                                       : with_time ? " (the time is read from the first column unless another is "
                                                     "chosen)"
                                                   : ""));
        }
        throw InputError(name, lineno,
                         fmt::format("{} columns found (\"{}\"): expected 1 (acceleration, with a given time step) "
                                     "or 2 (time, acceleration); choose the acceleration column by its number "
                                     "(1 to {})",
                                     ncols, printable_excerpt(line, 40), ncols));
      }
      if (with_time && acol == tcol)
        throw InputError(name, first_line,
                         fmt::format("column {} is both the time and the acceleration column: choose the other "
                                     "one{}",
                                     acol + 1, options.dt ? "" : " (or give the time step instead of a time column)"));
      if (!header.empty() && options.detect_unit && !comment_unit)
        if (const auto u = unit_in_name(header[acol])) {
          comment_unit = u;
          comment_unit_line = header_line;
          unit_note = fmt::format("values in {} (from the column name \"{}\" on line {})", unit_name(*u),
                                  printable_excerpt(header[acol], 40), header_line);
        }
      if (with_time) t.reserve(max_lines);
    } else {
      split(line);
    }
    if (f.size() != ncols)
      throw InputError(name, lineno,
                       fmt::format("expected {} fields as on line {}, got {}", ncols, first_line,
                                   f.size()));
    a.push_back(parse_number(f[acol], name, lineno, acol, options.decimal, &scratch));
    if (with_time) t.push_back(parse_number(f[tcol], name, lineno, tcol, options.decimal, &scratch));
  }
  if (a.size() < 2)
    throw InputError(name, 0, fmt::format("expected at least 2 samples, found {}", a.size()));
  // The line of sample i (for a message only: found again by walking the lines).
  auto line_of = [&](std::size_t i) {
    Lines again(text);
    std::string_view l;
    std::size_t n = 0, k = 0;
    while (again.next(l)) {
      ++n;
      if (is_comment(l) || n == header_line) continue;
      if (k++ == i) return n;
    }
    return n;
  };
  double dt = 0.0, t0 = 0.0;
  if (!t.empty()) {
    t0 = t.front();
    dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    if (!(dt > 0.0)) throw InputError(name, first_line, "time column must increase");
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double expect = t0 + dt * static_cast<double>(i);
      if (std::abs(t[i] - expect) > 1e-3 * dt)
        throw InputError(name, line_of(i),
                         fmt::format("time step is not uniform: sample {} has t = {} s, expected {} s "
                                     "(dt = {} s)",
                                     i + 1, t[i], expect, dt));
    }
  } else {
    if (!options.dt)
      throw InputError(name, 0, "one-column record: the time step must be given");
    dt = *options.dt;
  }
  Provenance p;
  p.source = name;
  p.format = "plain";
  p.sha256 = sha256_hex(text);
  const AccelUnit unit = comment_unit ? *comment_unit : options.unit;
  p.notes = !unit_note.empty() ? unit_note
            : comment_unit       ? fmt::format("values in {} (from the header {} on line {})", unit_name(unit),
                                               comment_unit_line == header_line ? "row" : "comment", comment_unit_line)
                         : fmt::format("values in {}{}", unit_name(unit),
                                       options.detect_unit ? " (default; no unit in the file)" : "");
  Motion m(std::move(a), dt, unit, t0, std::move(p));  // validates dt and the samples first
  if (!comment_unit && options.detect_unit && options.unit_required)
    throw InputError(name, 0,
                     fmt::format("the file states no unit of its values (no header comment such as "
                                 "\"# t [s], acc [gal]\"{}); give the unit: gal, m/s2 or g",
                                 header.empty() ? std::string()
                                                : fmt::format(", and no unit in the column name \"{}\"",
                                                              printable_excerpt(header[acol], 40))));
  return m;
}

Motion read_plain_text(const std::filesystem::path& file, const PlainTextOptions& options) {
  require_regular_file(file, kMaxRecordBytes, "record");
  note_input_file(file);  // no output of this run may replace it
  std::string text;
  const detail::ReadStatus status = detail::read_file(file, text, kMaxRecordBytes);
  if (status == detail::ReadStatus::open_failed) throw InputError(file.string(), 0, "cannot open the record file");
  if (status != detail::ReadStatus::ok) throw InputError(file.string(), 0, detail::read_status_text(status));
  return parse_plain_text(text, file.string(), options);
}

}  // namespace runsafe
