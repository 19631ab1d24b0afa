// NIED K-NET / KiK-net ASCII reader (.NS/.EW/.UD, KiK-net .NS1/.NS2 ...).
//
// 17 header lines "Key<spaces>Value" (Origin Time, Lat., Long., Depth. (km), Mag., Station Code,
// Station Lat., Station Long., Station Height(m), Record Time, Sampling Freq(Hz), Duration
// Time(s), Dir., Scale Factor, Max. Acc. (gal), Last Correction, Memo.), then integer counts,
// eight to a line. acc [gal] = counts × num / den from "Scale Factor  num(gal)/den". NIED's own
// "Max. Acc." is the peak after removing the record mean, so the reader removes it by default.
#include <algorithm>
#include <cmath>

#include "last_value.hpp"
#include "runsafe/hash.hpp"
#include "text_scan.hpp"

namespace runsafe::records_detail {
namespace {

struct Key {
  const char* label;  // as printed by NIED, matched at the start of the line
  bool required;
};

// Order of the header lines in every NIED ASCII file.
constexpr Key kKeys[] = {
    {"Origin Time", true},      {"Lat.", false},           {"Long.", false},
    {"Depth. (km)", false},     {"Mag.", false},           {"Station Code", true},
    {"Station Lat.", false},    {"Station Long.", false},  {"Station Height(m)", false},
    {"Record Time", false},     {"Sampling Freq(Hz)", true}, {"Duration Time(s)", true},
    {"Dir.", true},             {"Scale Factor", true},    {"Max. Acc. (gal)", false},
    {"Last Correction", false}, {"Memo.", false},
};
constexpr std::size_t kHeaderLines = sizeof(kKeys) / sizeof(kKeys[0]);

/// Component from "Dir.": K-NET "N-S"/"E-W"/"U-D"; KiK-net 1-3 borehole, 4-6 surface.
std::string component_of(std::string_view dir, std::string& where) {
  const std::string u = upper(dir);
  if (u == "N-S" || u == "NS") return "NS";
  if (u == "E-W" || u == "EW") return "EW";
  if (u == "U-D" || u == "UD") return "UD";
  if (u.size() == 1 && u[0] >= '1' && u[0] <= '6') {
    const int d = u[0] - '0';
    where = d <= 3 ? "borehole" : "surface";
    return d % 3 == 1 ? "NS" : d % 3 == 2 ? "EW" : "UD";
  }
  return {};
}

}  // namespace

bool looks_like_knet(std::string_view bytes) {
  LineCursor c(bytes);
  std::string_view l;
  if (!c.next(l) || !starts_with(l, "Origin Time")) return false;
  for (int k = 0; k < 5 && c.next(l);) ++k;  // Lat. .. Station Code
  return starts_with(l, "Station Code");
}

namespace {
// The reading itself; parse_knet adds the last-value check. Two functions, as in peer_at2.cpp: the
// call after the reading loop in the same function cost that loop ~13 instructions a value (GCC 12,
// callgrind on a 30,000-count KiK-net file). `data_begin`: where the counts start.
Motion read_knet(std::string_view bytes, const std::string& name, const RecordOptions& o, std::size_t& data_begin) {
  LineCursor c(bytes);
  std::string value[kHeaderLines];
  std::string_view line;
  for (std::size_t k = 0; k < kHeaderLines; ++k) {
    if (!c.next(line))
      throw InputError(name, c.line() + 1,
                       fmt::format("K-NET: file ends in the header; expected line {} \"{}\"", k + 1,
                                   kKeys[k].label));
    if (!starts_with(line, kKeys[k].label))
      throw InputError(name, c.line(),
                       fmt::format("K-NET: expected header line \"{}  <value>\", got \"{}\"",
                                   kKeys[k].label, printable(trim(line))));
    value[k] = std::string(trim(line.substr(std::string_view(kKeys[k].label).size())));
    if (kKeys[k].required && value[k].empty())
      throw InputError(name, c.line(), fmt::format("K-NET: \"{}\" has no value", kKeys[k].label));
  }
  data_begin = c.offset();
  const auto& origin = value[0];
  const auto& station = value[5];

  // Sampling frequency "100Hz".
  std::string fs_text = value[10];
  if (fs_text.size() > 2 && upper(fs_text.substr(fs_text.size() - 2)) == "HZ")
    fs_text.resize(fs_text.size() - 2);
  const auto fs = to_double(trim(fs_text));
  if (!fs || !(*fs > 0.0))
    throw InputError(name, 11,
                     fmt::format("K-NET: Sampling Freq(Hz): expected e.g. \"100Hz\", got \"{}\"",
                                 printable(value[10])));
  const auto duration = to_double(value[11]);
  if (!duration || !(*duration > 0.0))
    throw InputError(name, 12,
                     fmt::format("K-NET: Duration Time(s): expected a duration > 0 [s], got \"{}\"",
                                 printable(value[11])));
  const double expect_d = std::round(*duration * *fs);
  if (expect_d > 1e9)
    throw InputError(name, 12, "K-NET: Duration Time(s) x Sampling Freq is implausibly large");
  const auto expect_n = static_cast<std::size_t>(expect_d);

  std::string kik_where;
  const std::string comp = component_of(value[12], kik_where);
  if (comp.empty())
    throw InputError(name, 13,
                     fmt::format("K-NET: Dir.: expected N-S, E-W, U-D or 1-6 (KiK-net), got \"{}\"",
                                 printable(value[12])));

  // Scale factor "7845(gal)/8223790".
  const std::string& sf = value[13];
  const auto gal = sf.find("(gal)/");
  if (gal == std::string::npos)
    throw InputError(name, 14,
                     fmt::format("K-NET: Scale Factor: expected \"<num>(gal)/<den>\", got \"{}\"",
                                 printable(sf)));
  const auto num = to_double(trim(std::string_view(sf).substr(0, gal)));
  const auto den = to_double(trim(std::string_view(sf).substr(gal + 6)));
  // Both > 0 (a negative denominator would silently negate the record) and a finite quotient.
  if (!num || !den || !(*den > 0.0) || !(*num > 0.0) || !std::isfinite(*num / *den) || !(*num / *den > 0.0))
    throw InputError(name, 14,
                     fmt::format("K-NET: Scale Factor: expected \"<num>(gal)/<den>\" with numbers > 0 "
                                 "and a finite quotient, got \"{}\"",
                                 printable(sf)));
  const double scale = *num / *den;
  std::optional<double> header_max;
  if (!value[14].empty()) {
    header_max = to_double(value[14]);
    if (!header_max)
      throw InputError(name, 15,
                       fmt::format("K-NET: Max. Acc. (gal): expected a number, got \"{}\"",
                                   printable(value[14])));
  }

  // Data: integer counts.
  std::vector<double> a;
  a.reserve(std::min(expect_n, bytes.size() / 2 + 1));
  std::size_t last_data_line = c.line();
  while (c.next(line)) {
    const auto t = tokens(line);
    if (t.empty()) continue;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const auto v = to_int(t[k]);
      if (!v)
        throw InputError(name, c.line(),
                         fmt::format("K-NET: value {} on the line: expected an integer count, got "
                                     "\"{}\"",
                                     k + 1, printable(t[k])));
      if (a.size() == expect_n)
        throw InputError(name, c.line(),
                         fmt::format("K-NET: more values than Duration Time(s) x Sampling Freq = {} "
                                     "(lines 11-12): value {} found",
                                     expect_n, a.size() + 1));
      a.push_back(static_cast<double>(*v) * scale);
    }
    last_data_line = c.line();
  }
  if (a.size() < expect_n)
    throw InputError(name, last_data_line,
                     fmt::format("K-NET: file ends after {} values; Duration Time(s) x Sampling Freq "
                                 "= {} expected (truncated file?)",
                                 a.size(), expect_n));

  double mean = 0.0;
  for (double x : a) mean += x;
  mean /= static_cast<double>(a.size() ? a.size() : 1);
  if (o.nied_remove_mean)
    for (double& x : a) x -= mean;
  double peak = 0.0;
  for (double x : a) peak = std::max(peak, std::abs(x));

  check_unit(AccelUnit::gal, o, name, 14, "K-NET");
  Provenance p;
  p.source = name;
  p.format = "knet";
  p.sha256 = sha256_hex(bytes);
  p.station = printable(station, 40);
  p.component = comp;
  p.event = fmt::format("origin {}{}", printable(origin, 40),
                        value[4].empty() ? "" : ", M" + printable(value[4], 10));
  p.notes = fmt::format("{} ASCII, Dir. {}{}; counts x {}/{} gal; ", kik_where.empty() ? "K-NET" : "KiK-net",
                        printable(value[12], 8), kik_where.empty() ? "" : " (" + kik_where + ")",
                        printable(trim(std::string_view(sf).substr(0, gal)), 20),
                        printable(trim(std::string_view(sf).substr(gal + 6)), 20));
  p.notes += o.nied_remove_mean
                 ? fmt::format("record mean {:.4f} gal removed (NIED convention for Max. Acc.)", mean)
                 : fmt::format("record mean {:.4f} gal NOT removed", mean);
  if (header_max)
    p.notes += fmt::format("; header Max. Acc. {} gal, as read {:.3f} gal", printable(value[14], 20), peak);
  p.notes += fmt::format("; record time {}", printable(value[9], 40));
  return Motion(std::move(a), 1.0 / *fs, AccelUnit::gal, 0.0, std::move(p));
}

}  // namespace

Motion parse_knet(std::string_view bytes, const std::string& name, const RecordOptions& o) {
  std::size_t data_begin = 0;
  Motion m = read_knet(bytes, name, o, data_begin);
  // The counts are right-aligned in fixed-width columns (eight to a line): a last value cut and
  // given a line break again ends before its column (last_value.hpp).
  check_last_value(bytes, data_begin, bytes.size(), ValueSeparators::blanks, "K-NET", name);
  return m;
}

}  // namespace runsafe::records_detail
