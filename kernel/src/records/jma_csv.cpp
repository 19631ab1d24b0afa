// JMA strong-motion csv reader ("主な地震の強震観測データ" files).
//
// The header is Shift-JIS; the reader works on bytes and only needs its ASCII keys:
//   SITE CODE= <code><name in Shift-JIS>,<numbers...>
//    LAT.= ...            LON.= ...
//    SAMPLING RATE= 100Hz
//    UNIT  = gal(cm/s/s)
//   INITIAL TIME = 2016 04 14 21 26 20
//    NS,EW,UD             <- column names; data rows follow, one sample per row
#include <algorithm>

#include "last_value.hpp"
#include "runsafe/hash.hpp"
#include "text_scan.hpp"

namespace runsafe::records_detail {
namespace {

constexpr std::size_t kMaxHeaderLines = 20;

/// Value after "KEY=" when the trimmed, upper-cased line starts with `key`.
std::optional<std::string_view> keyed(std::string_view line, std::string_view key) {
  const std::string_view t = trim(line);
  if (upper(t.substr(0, key.size())) != key) return std::nullopt;
  const auto eq = t.find('=');
  if (eq == std::string_view::npos) return std::string_view{};
  return trim(t.substr(eq + 1));
}

std::vector<std::string_view> split_commas(std::string_view s) {
  std::vector<std::string_view> f;
  std::size_t i = 0;
  while (true) {
    const auto j = s.find(',', i);
    f.push_back(trim(s.substr(i, j == std::string_view::npos ? s.npos : j - i)));
    if (j == std::string_view::npos) break;
    i = j + 1;
  }
  return f;
}

bool is_component_line(std::string_view line) {
  const auto f = split_commas(line);
  if (f.empty()) return false;
  for (auto x : f) {
    const std::string u = upper(x);
    if (u != "NS" && u != "EW" && u != "UD") return false;
  }
  return true;
}

}  // namespace

bool looks_like_jma_csv(std::string_view bytes) {
  LineCursor c(bytes);
  std::string_view l;
  return c.next(l) && keyed(l, "SITE CODE").has_value();
}

Motion parse_jma_csv(std::string_view bytes, const std::string& name, const RecordOptions& o) {
  LineCursor c(bytes);
  std::string_view line;
  std::string site, initial_time;
  std::optional<double> fs;
  std::optional<AccelUnit> unit;
  std::size_t unit_line = 0;
  std::vector<std::string> columns;
  std::size_t columns_line = 0;
  while (columns.empty()) {
    if (!c.next(line) || c.line() > kMaxHeaderLines)
      throw InputError(name, c.line(),
                       fmt::format("JMA csv: no column line \" NS,EW,UD\" within the first {} lines "
                                   "(end of header expected)",
                                   kMaxHeaderLines));
    if (auto v = keyed(line, "SITE CODE")) {
      site = std::string(*v);
    } else if (auto v2 = keyed(line, "SAMPLING RATE")) {
      std::string t(*v2);
      if (t.size() > 2 && upper(t.substr(t.size() - 2)) == "HZ") t.resize(t.size() - 2);
      fs = to_double(trim(t));
      if (!fs || !(*fs > 0.0))
        throw InputError(name, c.line(),
                         fmt::format("JMA csv: SAMPLING RATE: expected e.g. \"100Hz\", got \"{}\"",
                                     printable(*v2)));
    } else if (auto v3 = keyed(line, "UNIT")) {
      std::string_view u = *v3;
      const auto par = u.find('(');
      if (par != std::string_view::npos) u = trim(u.substr(0, par));
      try {
        unit = parse_accel_unit(u);
      } catch (const Error&) {
        throw InputError(name, c.line(),
                         fmt::format("JMA csv: UNIT: expected gal(cm/s/s), got \"{}\"", printable(*v3)));
      }
      unit_line = c.line();
    } else if (auto v4 = keyed(line, "INITIAL TIME")) {
      initial_time = std::string(*v4);
    } else if (is_component_line(line)) {
      for (auto f : split_commas(line)) columns.push_back(upper(f));
      columns_line = c.line();
    }
  }
  if (!fs)
    throw InputError(name, columns_line,
                     "JMA csv: no \"SAMPLING RATE= <n>Hz\" line before the column line (time step "
                     "unknown)");
  if (!unit)
    throw InputError(name, columns_line,
                     "JMA csv: no \"UNIT = gal(cm/s/s)\" line before the column line");
  check_unit(*unit, o, name, unit_line, "JMA csv");

  const std::string want = o.component.empty() ? "NS" : upper(trim(o.component));
  const auto it = std::find(columns.begin(), columns.end(), want);
  if (it == columns.end()) {
    std::string have;
    for (const auto& col : columns) have += (have.empty() ? "" : ", ") + col;
    throw InputError(name, columns_line,
                     fmt::format("JMA csv: component '{}' is not in the file (columns: {})",
                                 printable(o.component.empty() ? want : o.component, 20), have));
  }
  const auto col = static_cast<std::size_t>(it - columns.begin());
  const std::size_t data_begin = c.offset();

  std::vector<double> a;
  a.reserve(bytes.size() / (2 * columns.size()) + 1);
  while (c.next(line)) {
    if (trim(line).empty()) continue;
    const auto f = split_commas(line);
    if (f.size() != columns.size())
      throw InputError(name, c.line(),
                       fmt::format("JMA csv: expected {} comma-separated values ({}), got {}",
                                   columns.size(), columns.size() == 3 ? "NS,EW,UD" : "as on line " +
                                   std::to_string(columns_line), f.size()));
    for (std::size_t k = 0; k < f.size(); ++k) {
      const double v = number_or_throw(f[k], name, c.line(), columns[k]);
      if (k == col) a.push_back(v);
    }
  }
  if (a.size() < 2)
    throw InputError(name, c.line(),
                     fmt::format("JMA csv: expected at least 2 data rows after line {}, found {}",
                                 columns_line, a.size()));
  // JMA writes every value with one count of decimals ("-0.562"): a last row cut inside its last
  // field and given a line break again has a shorter one (last_value.hpp), whichever column is
  // read. The format has no count, so a cut at a row's end cannot be seen.
  check_last_value(bytes, data_begin, bytes.size(), ValueSeparators::blanks_commas, "JMA csv", name);

  Provenance p;
  p.source = name;
  p.format = "jma-csv";
  p.sha256 = sha256_hex(bytes);
  p.component = want;
  // Station: the ASCII site code before the Shift-JIS name.
  const auto comma = site.find(',');
  std::string code;
  for (char ch : site.substr(0, comma)) {
    if ((ch >= '0' && ch <= '9') || (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z'))
      code += ch;
    else
      break;
  }
  p.station = code;
  p.event = initial_time.empty() ? std::string() : "initial time " + printable(initial_time, 40);
  p.notes = fmt::format("JMA csv column {} of {}, values in {}, {} Hz; no mean removal", want,
                        columns.size(), unit_name(*unit), *fs);
  if (comma != std::string::npos)
    p.notes += fmt::format("; SITE CODE line fields: {}", printable(site.substr(comma + 1), 80));
  return Motion(std::move(a), 1.0 / *fs, *unit, 0.0, std::move(p));
}

}  // namespace runsafe::records_detail
