// Batch output lines: a verdict's CSV and JSON fields rendered once (render_batch_verdict, for
// every row that shares it), and each row's CSV and JSON line around them. The runner that makes
// the verdicts is batch.cpp, the CSV reader batch_csv.cpp.
#include "batch_lines.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <fmt/format.h>

#include "runsafe/summary.hpp"
#include "runsafe/text.hpp"

namespace runsafe {

namespace {

std::string json_escape(std::string_view raw) {
  // Text that is not UTF-8 (a Shift-JIS file name, a Latin-1 id) is carried with \xHH escapes:
  // JSON must be UTF-8, and one such row must not abort the whole batch.
  const std::string valid = utf8_or_escaped(raw);
  const std::string_view s = valid;
  std::string o;
  o.reserve(s.size() + 2);
  for (unsigned char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\r': o += "\\r"; break;
      case '\t': o += "\\t"; break;
      default:
        if (c < 0x20) o += fmt::format("\\u{:04x}", c);
        else o += static_cast<char>(c);
    }
  }
  return o;
}
std::string jstr(std::string_view s) {
  std::string o = "\"";
  o += json_escape(s);
  o += '"';
  return o;
}
std::string jnum(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string("null"); }

std::string csv_field(const std::string& raw) {
  std::string s = utf8_or_escaped(raw);
  // A field starting with = + - @ (or a tab/CR) is a formula to a spreadsheet: neutralised with a
  // leading apostrophe (OWASP "CSV injection"); the JSON lines keep the text as it is.
  if (!s.empty() && (s[0] == '=' || s[0] == '+' || s[0] == '-' || s[0] == '@' || s[0] == '\t' || s[0] == '\r'))
    s.insert(s.begin(), '\'');
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
// A CSV number: the shortest text that reads back to `v`, or `significant` digits (batch --precision).
std::string cnum(double v, int significant) {
  if (!std::isfinite(v)) return {};
  return significant > 0 ? display_number(v, significant) : fmt::format("{}", v);
}

// A command line argument, quoted for a POSIX shell when needed.
std::string shell_arg(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                        "._-/+=:,") == std::string::npos)
    return s;
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

bool decided(const Verdict& v) {
  return v.status == VerdictStatus::pass || v.status == VerdictStatus::fail;
}

}  // namespace

void render_batch_verdict(BatchVerdict& bv, const BatchRow& row, int precision) {
  const Verdict& v = bv.verdict;
  const Trace& t = v.trace;
  const TraceRequest& r = t.request;
  const bool d = decided(v);
  // CSV: status,edition,ground_class,level,T_eq_s,index,response,limit,unit,utilisation,margin,
  //      request_sha256,edition_sha256,motion,message,indicative,indicative_reasons
  std::string reasons;
  for (const auto& x : v.indicative_reasons) reasons += (reasons.empty() ? "" : "; ") + x;
  std::string jreasons = "[";
  for (const auto& x : v.indicative_reasons) {  // (not "," + jstr(x): GCC 12's -Wrestrict false alarm)
    if (jreasons.size() > 1) jreasons += ',';
    jreasons += jstr(x);
  }
  jreasons += ']';
  // The verdict's plausibility warnings travel with every row (issue 23): a CSV column after
  // `note` and a JSONL member.
  std::string jwarnings = "[";
  for (const auto& x : v.warnings) {
    if (jwarnings.size() > 1) jwarnings += ',';
    jwarnings += jstr(x);
  }
  jwarnings += ']';
  std::string warnings;
  for (const auto& x : v.warnings) warnings += (warnings.empty() ? "" : "; ") + x;
  bv.csv_warnings = csv_field(warnings);
  bv.csv_fields = fmt::format(
      "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", to_string(v.status),
      csv_field(r.edition.empty() ? row.edition : r.edition),
      csv_field(r.ground_class.empty() ? row.ground_class : r.ground_class),
      csv_field(r.level.empty() ? row.level : r.level), jnum(row.teq_s), t.index.empty() ? std::string() : t.index,
      d ? cnum(v.response, precision) : "", d ? cnum(v.limit, precision) : "", d ? v.unit : "",
      d ? cnum(v.utilisation, precision) : "", d ? cnum(v.margin, precision) : "", t.request_sha256,
      t.edition_sha256, csv_field(row.motion), csv_field(v.message), d ? (v.indicative ? "yes" : "no") : "",
      csv_field(reasons));

  std::string files = "[";
  for (const auto& f : t.data_files) {
    if (files.size() > 1) files += ',';
    files += fmt::format("{{\"role\":{},\"name\":{},\"sha256\":{}}}", jstr(f.role), jstr(f.name), jstr(f.sha256));
  }
  files += ']';
  // The row's own edition field: an empty one replays through the default edition (defaults.yaml).
  std::string replay = row.edition.empty() ? fmt::format("runsafe check --teq {}", jnum(row.teq_s))
                                           : fmt::format("runsafe check --edition {} --teq {}",
                                                         shell_arg(row.edition), jnum(row.teq_s));
  if (r.user_motion || !row.motion.empty()) {
    replay += " --motion " + shell_arg(row.motion);
    // The site's class and the motion's level, as the row gave them (the trace records both).
    if (!r.ground_class.empty()) replay += " --ground " + shell_arg(r.ground_class);
    if (!r.level.empty()) replay += " --level " + shell_arg(r.level);
  } else
    replay += fmt::format(" --ground {} --level {}", shell_arg(r.ground_class), shell_arg(r.level));
  replay += " --json TRACE.json";
  // Each JSON line is read on its own by a program that shows its verdict, so it carries the
  // edition's title (what the limit rests on) as the C, Python and HTTP results do; rendered here
  // once per verdict. The CSV has the `indicative` columns and the stderr summary the titles.
  bv.json_fields = fmt::format(
      "\"status\":{},\"request\":{{\"edition\":{},\"ground_class\":{},\"level\":{},\"teq_s\":{},\"motion\":{}}},"
      "\"edition_title\":{},\"index\":{},\"response\":{},\"limit\":{},\"unit\":{},\"utilisation\":{},\"margin\":{},\"message\":{},"
      "\"indicative\":{},\"indicative_reasons\":{},\"warnings\":{},"
      "\"trace\":{{\"schema\":{},\"engine_version\":{},\"request_sha256\":{},\"edition_sha256\":{},"
      "\"plugin\":{{\"name\":{},\"version\":{},\"builtin\":{},\"sha256\":{}}},\"data_files\":{},"
      "\"motion_samples_sha256\":{},\"replay\":{}}}",
      jstr(to_string(v.status)), jstr(r.edition.empty() ? row.edition : r.edition),
      r.user_motion && r.ground_class.empty() ? "null" : jstr(r.ground_class.empty() ? row.ground_class : r.ground_class),
      r.user_motion && r.level.empty() ? "null" : jstr(r.level.empty() ? row.level : r.level), jnum(row.teq_s),
      row.motion.empty() ? "null" : jstr(row.motion), t.edition_title.empty() ? "null" : jstr(t.edition_title),
      t.index.empty() ? "null" : jstr(t.index),
      d ? jnum(v.response) : "null", d ? jnum(v.limit) : "null", d ? jstr(v.unit) : "null",
      d ? jnum(v.utilisation) : "null", d ? jnum(v.margin) : "null", jstr(v.message),
      d ? (v.indicative ? "true" : "false") : "null", jreasons, jwarnings, jstr(t.schema),
      jstr(t.engine_version), jstr(t.request_sha256), jstr(t.edition_sha256), jstr(t.plugin.name),
      jstr(t.plugin.version), t.plugin.builtin ? "true" : "false", jstr(t.plugin.sha256), files,
      r.user_motion ? jstr(r.motion_samples_sha256) : "null", jstr(replay));
}

namespace {
constexpr const char* kCsvColumns[] = {"line",           "id",       "status",  "edition",    "ground_class",
                                       "level",          "T_eq_s",   "index",   "response",   "limit",
                                       "unit",           "utilisation", "margin", "request_sha256",
                                       "edition_sha256", "motion",   "message", "indicative", "indicative_reasons",
                                       "note",           "warnings"};
}  // namespace

std::string batch_csv_carried_name(std::string_view column) {
  // Matched as the input's own columns are (case-insensitively): "Note" beside runsafe's "note"
  // would be as ambiguous to a reader as "note" twice is to a CSV tool.
  const auto same = [&](std::string_view name) {
    return name.size() == column.size() && std::equal(name.begin(), name.end(), column.begin(), [](char a, char b) {
             return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
           });
  };
  if (std::any_of(std::begin(kCsvColumns), std::end(kCsvColumns), same)) return "input_" + std::string(column);
  return std::string(column);
}

std::string batch_csv_header(const std::vector<std::string>& extra_columns) {
  std::string h;
  for (const char* c : kCsvColumns) {
    if (!h.empty()) h += ',';
    h += c;
  }
  for (const auto& c : extra_columns) {
    h += ',';
    h += csv_field(batch_csv_carried_name(c));
  }
  return h + "\n";
}

void append_batch_csv_line(std::string& o, const BatchResult& r) {
  const fmt::format_int line(r.line);
  o.append(line.data(), line.size());
  o += ',';
  const char c0 = r.id.empty() ? 'x' : r.id[0];
  if (r.id.find_first_of(",\"\n\r") == std::string::npos && c0 != '=' && c0 != '+' && c0 != '-' && c0 != '@' &&
      c0 != '\t')
    o += r.id;  // the hot path: nothing to quote or neutralise
  else
    o += csv_field(r.id);
  o += ',';
  if (r.entry)
    o += r.entry->csv_fields;
  else
    o += "invalid,,,,,,,,,,,,,," + csv_field(fmt::format("line {}: {}", r.line, r.message));
  if (!r.entry) o += ",,";
  o += ',';
  if (!r.note.empty()) o += csv_field(r.note);
  o += ',';
  if (r.entry) o += r.entry->csv_warnings;
  if (r.extra_names)
    for (std::size_t i = 0; i < r.extra_names->size(); ++i) {
      o += ',';
      if (r.extra && i < r.extra->size()) o += csv_field((*r.extra)[i]);
    }
  o += '\n';
}

void append_batch_json_line(std::string& o, const BatchResult& r) {
  const fmt::format_int line(r.line);
  o += "{\"line\":";
  o.append(line.data(), line.size());
  o += ",\"id\":\"";
  // The hot path: printable ASCII without '"' or '\\' is its own JSON text (json_escape would
  // return it unchanged), so it is appended without the two temporary strings.
  if (std::all_of(r.id.begin(), r.id.end(), [](char c) { return c >= 0x20 && c < 0x7f && c != '"' && c != '\\'; }))
    o += r.id;
  else
    o += json_escape(r.id);
  o += "\",";
  if (r.entry)
    o += r.entry->json_fields;
  else
    o += "\"status\":\"invalid\",\"message\":" + jstr(fmt::format("line {}: {}", r.line, r.message));
  if (!r.note.empty()) {
    o += ",\"note\":";
    o += jstr(r.note);
  }
  if (r.extra_names && !r.extra_names->empty() && r.extra && !r.extra->empty()) {
    o += ",\"columns\":{";
    for (std::size_t i = 0; i < r.extra_names->size() && i < r.extra->size(); ++i)
      o += fmt::format("{}{}:{}", i ? "," : "", jstr((*r.extra_names)[i]), jstr((*r.extra)[i]));
    o += '}';
  }
  o += "}\n";
}

std::string batch_csv_line(const BatchResult& r) {
  std::string o;
  append_batch_csv_line(o, r);
  return o;
}

std::string batch_json_line(const BatchResult& r) {
  std::string o;
  append_batch_json_line(o, r);
  return o;
}

}  // namespace runsafe
