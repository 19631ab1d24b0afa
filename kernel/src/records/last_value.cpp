// The last-value check of the line-based record readers (last_value.hpp).
#include "last_value.hpp"

#include <algorithm>
#include <climits>
#include <optional>
#include <vector>

#include "text_scan.hpp"

namespace runsafe::records_detail {
namespace {

/// How a value is written: its exponent's digits (-1: none) and its digits after the point (-1:
/// no point).
struct ValueShape {
  int exponent_digits = -1;
  int fraction_digits = -1;
};

ValueShape shape_of(std::string_view v) {
  // One pass: digits after the point, then after the 'E'.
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

/// A value of a data line and the column after its last character (its 0-based end in the line).
struct Value {
  std::string_view text;
  std::size_t end = 0;
};

bool is_separator(char c, ValueSeparators s) {
  return is_blank_char(c) || (s == ValueSeparators::blanks_commas && c == ',');
}

/// Calls f(value, place) for each value of `line` (no terminator), `place` counted from 0.
template <class F>
void for_each_value(std::string_view line, ValueSeparators sep, F&& f) {
  std::size_t i = 0, place = 0;
  while (i < line.size()) {
    while (i < line.size() && is_separator(line[i], sep)) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && !is_separator(line[j], sep)) ++j;
    if (sep != ValueSeparators::peer) {
      f(Value{line.substr(i, j - i), j}, place++);
    } else {
      std::size_t start = i;
      for (std::size_t k = i + 1; k <= j; ++k)
        if (k == j || starts_number(line, k)) {
          f(Value{line.substr(start, k - start), k}, place++);
          start = k;
        }
    }
    i = j;
  }
}

/// The last line of bytes[begin, end) that holds a value, without its terminator; `end` moves to
/// its start. Empty when there is none.
std::string_view line_before(std::string_view bytes, std::size_t begin, std::size_t& end, ValueSeparators sep) {
  while (end > begin) {
    std::size_t e = end;
    if (bytes[e - 1] == '\n') --e;
    const std::size_t nl = e > begin ? bytes.rfind('\n', e - 1) : std::string_view::npos;
    const std::size_t s = nl == std::string_view::npos || nl < begin ? begin : nl + 1;
    std::string_view line = bytes.substr(s, e - s);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    end = s;
    bool any = false;
    for_each_value(line, sep, [&](const Value&, std::size_t) { any = true; });
    if (any) return line;
  }
  return {};
}

/// Fewest other values a rule needs: agreement of a handful (a synthetic file mixing notations)
/// says nothing of a writer's format; a record has thousands.
constexpr std::size_t kMinEvidence = 16;

/// What all values but the last have in common. A rule stays open while every value agrees.
struct Evidence {
  std::size_t values = 0;
  bool all_exponent = true, no_exponent = true;
  int fewest_exponent_digits = INT_MAX;
  int fraction_digits = -2;  // the count all share; -3 once two differ
  bool columns = true;
  std::vector<std::size_t> ends;  // per place on a line, the column its values end at (0: none yet)
  std::size_t width = 0;          // a declared field width: place k ends at (k + 1) * width

  void add(const Value& v, std::size_t place) {
    ++values;
    const ValueShape s = shape_of(v.text);
    all_exponent = all_exponent && s.exponent_digits >= 0;
    no_exponent = no_exponent && s.exponent_digits < 0;
    if (s.exponent_digits >= 0) fewest_exponent_digits = std::min(fewest_exponent_digits, s.exponent_digits);
    fraction_digits = fraction_digits == -2 || fraction_digits == s.fraction_digits ? s.fraction_digits : -3;
    if (!columns) return;
    if (ends.size() <= place) ends.resize(place + 1, 0);
    if (ends[place] == 0) ends[place] = width ? (place + 1) * width : v.end;
    columns = ends[place] == v.end;
  }
  /// Whether a rule the last value could break (the fast path's findings) still holds.
  bool open(bool exponent, bool fraction, bool column) const {
    return (exponent && all_exponent) || (fraction && no_exponent && (fraction_digits == -2 || fraction_digits >= 1)) ||
           (column && columns);
  }
  std::size_t end_of(std::size_t place) const { return place < ends.size() ? ends[place] : 0; }
};

}  // namespace

void check_last_value(std::string_view bytes, std::size_t begin, std::size_t end, ValueSeparators sep,
                      std::string_view fmt_name, const std::string& name, const DeclaredFields& declared) {
  std::size_t at = std::min(end, bytes.size());
  const std::string_view last_line = line_before(bytes, begin, at, sep);
  if (last_line.empty()) return;
  Value last, before;  // the last value and the one before it on its line
  std::size_t place = 0;
  for_each_value(last_line, sep, [&](const Value& v, std::size_t k) {
    before = last;
    last = v;
    place = k;
  });
  // The line before: the value before the last if the last is first on its line, and the value in
  // the last one's place.
  const std::string_view prev_line = line_before(bytes, begin, at, sep);
  std::optional<Value> in_place;
  for_each_value(prev_line, sep, [&](const Value& v, std::size_t k) {
    if (place == 0) before = v;
    if (k == place) in_place = v;
  });
  if (before.text.empty()) return;  // a single value: nothing to measure it by
  const ValueShape l = shape_of(last.text), b = shape_of(before.text);
  const bool exponent_short = b.exponent_digits >= 0 && l.exponent_digits < b.exponent_digits;
  const bool fraction_short =
      b.exponent_digits < 0 && l.exponent_digits < 0 && b.fraction_digits >= 1 && l.fraction_digits < b.fraction_digits;
  const bool column_short = in_place && last.end < in_place->end;
  if (!exponent_short && !fraction_short && !column_short) return;

  // The last value shows less than a neighbour: do all the others agree?
  Evidence others;
  others.width = declared.width;
  LineCursor c(bytes.substr(begin, std::min(end, bytes.size()) - begin));
  std::string_view line;
  // Only the rules the neighbours showed the last value could break are followed (an E-notation
  // file not in columns stops at its second line).
  while (others.open(exponent_short, fraction_short, column_short) && c.next(line))
    for_each_value(line, sep, [&](const Value& v, std::size_t k) {
      if (v.text.data() != last.text.data()) others.add(v, k);
    });
  std::string why;
  const std::string value = printable(last.text);
  if (others.values < kMinEvidence) return;
  if (exponent_short && others.all_exponent && l.exponent_digits < 0)
    why = fmt::format("has no exponent, while every other value is in E-notation (e.g. \"{}\")", printable(before.text));
  else if (exponent_short && others.all_exponent && l.exponent_digits < others.fewest_exponent_digits)
    why = fmt::format("has {} exponent digit(s), while every other value has at least {} (e.g. \"{}\")",
                      l.exponent_digits, others.fewest_exponent_digits, printable(before.text));
  else if (fraction_short && others.no_exponent && others.fraction_digits >= 1 &&
           l.fraction_digits < others.fraction_digits)
    why = fmt::format("has {} digit(s) after the point, while every other value has {} (e.g. \"{}\")",
                      std::max(l.fraction_digits, 0), others.fraction_digits, printable(before.text));
  else if (column_short && others.columns && last.end < others.end_of(place) && declared.width)
    why = fmt::format("ends at column {}, while its field of the format {} (line {}) ends at column {}, as every "
                      "other value in its place on a line does (e.g. \"{}\")",
                      last.end, printable(declared.format), declared.line, others.end_of(place),
                      printable(in_place->text));
  else if (column_short && others.columns && last.end < others.end_of(place))
    why = fmt::format("ends at column {}, while every other value in its place on a line ends at column {} "
                      "(fixed-width columns, e.g. \"{}\")",
                      last.end, others.end_of(place), printable(in_place->text));
  if (why.empty()) return;
  // Counted here (only on a refusal), from the start of the file.
  const auto line_no = 1 + static_cast<std::size_t>(std::count(bytes.data(), last.text.data(), '\n'));
  throw InputError(name, line_no,
                   fmt::format("{}: the last value \"{}\" {}: the file looks cut inside its last value "
                               "(truncated file?)",
                               fmt_name, value, why));
}

}  // namespace runsafe::records_detail
