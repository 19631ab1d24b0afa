// Batch checks: strict CSV rows → verdicts, equal requests assessed once, outputs rendered once per
// distinct verdict so that large batches are limited by I/O rather than by formatting.
#include "runsafe/batch.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_set>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <iterator>
#include <fstream>
#include <sstream>

#include "runsafe/error.hpp"
#include "runsafe/summary.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/records.hpp"
#include "runsafe/units.hpp"
#include "runsafe/confine.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/text.hpp"

namespace runsafe {

namespace {

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string_view trim_view(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}
std::string trim(std::string_view s) { return std::string(trim_view(s)); }

// Splits one CSV line (RFC 4180 quotes; no embedded newlines). Returns false on a bad quote.
bool split_csv(std::string_view line, std::vector<std::string>& out, std::string& why) {
  if (line.find('"') == std::string_view::npos) {
    // The batch's hot path, a line without quotes: each field is the trimmed text between commas
    // (what the general loop below gives for it), assigned into the strings of the last row.
    std::size_t n = 0, b = 0;
    for (;;) {
      const std::size_t e = line.find(',', b);
      const std::string_view f = trim_view(line.substr(b, e == std::string_view::npos ? e : e - b));
      if (n == out.size()) out.emplace_back(f);
      else out[n].assign(f.data(), f.size());
      ++n;
      if (e == std::string_view::npos) break;
      b = e + 1;
    }
    out.resize(n);
    return true;
  }
  out.clear();
  std::string cur;
  bool quoted = false, was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          cur += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        cur += c;
      }
    } else if (c == '"') {
      if (!trim_view(cur).empty()) {
        why = fmt::format("column {}: a quote inside an unquoted field", out.size() + 1);
        return false;
      }
      cur.clear();
      quoted = was_quoted = true;
    } else if (c == ',') {
      out.push_back(was_quoted ? cur : trim(cur));
      cur.clear();
      was_quoted = false;
    } else if (was_quoted && c != ' ' && c != '\t' && c != '\r') {
      why = fmt::format("column {}: text after the closing quote", out.size() + 1);
      return false;
    } else if (!was_quoted) {
      cur += c;
    }
  }
  if (quoted) {
    why = fmt::format("column {}: unterminated quoted field", out.size() + 1);
    return false;
  }
  out.push_back(was_quoted ? cur : trim(cur));
  return true;
}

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

void render(BatchVerdict& bv, const BatchRow& row, int precision) {
  const Verdict& v = bv.verdict;
  const Trace& t = v.trace;
  const TraceRequest& r = t.request;
  const bool d = decided(v);
  // CSV: status,edition,ground_class,level,T_eq_s,index,response,limit,unit,utilisation,margin,
  //      request_sha256,edition_sha256,motion,message,indicative,indicative_reasons
  std::string reasons;
  for (const auto& x : v.indicative_reasons) reasons += (reasons.empty() ? "" : "; ") + x;
  std::string jreasons = "[";
  for (const auto& x : v.indicative_reasons) jreasons += (jreasons.size() > 1 ? "," : "") + jstr(x);
  jreasons += ']';
  // The verdict's plausibility warnings travel with every row (issue 23): a CSV column after
  // `note` and a JSONL member.
  std::string jwarnings = "[";
  for (const auto& x : v.warnings) jwarnings += (jwarnings.size() > 1 ? "," : "") + jstr(x);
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
  bv.json_fields = fmt::format(
      "\"status\":{},\"request\":{{\"edition\":{},\"ground_class\":{},\"level\":{},\"teq_s\":{},\"motion\":{}}},"
      "\"index\":{},\"response\":{},\"limit\":{},\"unit\":{},\"utilisation\":{},\"margin\":{},\"message\":{},"
      "\"indicative\":{},\"indicative_reasons\":{},\"warnings\":{},"
      "\"trace\":{{\"schema\":{},\"engine_version\":{},\"request_sha256\":{},\"edition_sha256\":{},"
      "\"plugin\":{{\"name\":{},\"version\":{},\"builtin\":{},\"sha256\":{}}},\"data_files\":{},"
      "\"motion_samples_sha256\":{},\"replay\":{}}}",
      jstr(to_string(v.status)), jstr(r.edition.empty() ? row.edition : r.edition),
      r.user_motion && r.ground_class.empty() ? "null" : jstr(r.ground_class.empty() ? row.ground_class : r.ground_class),
      r.user_motion && r.level.empty() ? "null" : jstr(r.level.empty() ? row.level : r.level), jnum(row.teq_s),
      row.motion.empty() ? "null" : jstr(row.motion), t.index.empty() ? "null" : jstr(t.index),
      d ? jnum(v.response) : "null", d ? jnum(v.limit) : "null", d ? jstr(v.unit) : "null",
      d ? jnum(v.utilisation) : "null", d ? jnum(v.margin) : "null", jstr(v.message),
      d ? (v.indicative ? "true" : "false") : "null", jreasons, jwarnings, jstr(t.schema),
      jstr(t.engine_version), jstr(t.request_sha256), jstr(t.edition_sha256), jstr(t.plugin.name),
      jstr(t.plugin.version), t.plugin.builtin ? "true" : "false", jstr(t.plugin.sha256), files,
      r.user_motion ? jstr(r.motion_samples_sha256) : "null", jstr(replay));
}

}  // namespace

namespace {

// The header and the rows of a batch CSV, one record at a time: shared by parse_batch_csv (the
// whole text) and BatchCsvReader (a file read block by block), so both give the same rows.
class BatchRecordParser {
 public:
  explicit BatchRecordParser(std::string fname) : fname_(std::move(fname)) {
    std::fill(std::begin(col_), std::end(col_), -1);
  }
  bool have_header() const noexcept { return have_header_; }
  // One record (a CSV row; a quoted field may span lines) that starts on line `line_no`.
  void record(std::string_view line, std::size_t line_no, BatchInput& in) {
    const std::string_view t = trim_view(line);
    if (t.empty() || t[0] == '#') return;
    if (!have_header_) {
      header(line, line_no, in);
      return;
    }
    // Built in place (no move of its strings per row); an invalid row is taken out again.
    BatchRow& r = in.rows.emplace_back();
    r.line = line_no;
    auto bad = [&](std::string msg) {
      in.invalid.push_back({line_no, std::move(r.id), std::move(msg), std::move(r.extra)});
      in.rows.pop_back();  // (r is not used after this)
    };
    const bool split = split_csv(line, f_, why_);
    if (split && f_.size() == ncols_)
      for (std::size_t i : extra_idx_) r.extra.push_back(f_[i]);
    if (!split) {
      // The fields before the one that broke are known: the id among them names the row (an
      // unterminated quote in a later column left it empty before).
      if (col_[c_id] >= 0 && static_cast<std::size_t>(col_[c_id]) < f_.size()) r.id = utf8_or_escaped(f_[col_[c_id]]);
      bad(why_);
    } else if (f_.size() != ncols_) {
      if (col_[c_id] >= 0 && static_cast<std::size_t>(col_[c_id]) < f_.size()) r.id = utf8_or_escaped(f_[col_[c_id]]);
      bad(fmt::format("expected {} fields (as in the header), got {}", ncols_, f_.size()));
    } else {
      // (Views of the split fields: no copy per field and row, the batch's hot path.)
      auto get = [&](int c) { return c >= 0 ? std::string_view(f_[static_cast<std::size_t>(c)]) : std::string_view(); };
      // Text that is not UTF-8 is carried escaped (it reaches traces and JSON); the motion column
      // keeps its bytes, since it names a file (shown escaped).
      r.id = utf8_or_escaped(get(col_[c_id]));
      r.ground_class = utf8_or_escaped(get(col_[c_ground]));
      r.level = utf8_or_escaped(get(col_[c_level]));
      r.edition = utf8_or_escaped(get(col_[c_edition]));
      r.motion = get(col_[c_motion]);
      r.motion_units = get(col_[c_units]);
      r.motion_column = get(col_[c_column]);
      r.motion_time_column = get(col_[c_time_column]);
      r.motion_decimal = get(col_[c_decimal]);
      // Spreadsheets write g3 / l1: ids are matched case-insensitively, and the row says so.
      std::string g = upper(r.ground_class), lv = upper(r.level);
      if (g != r.ground_class || lv != r.level) {
        std::vector<std::string> notes;
        if (g != r.ground_class) notes.push_back(fmt::format("ground class '{}' read as {}", r.ground_class, g));
        if (lv != r.level) notes.push_back(fmt::format("level '{}' read as {}", r.level, lv));
        r.note = fmt::format("{}", fmt::join(notes, "; "));
      }
      r.ground_class = std::move(g);
      r.level = std::move(lv);
      const std::string_view teq = get(col_[c_teq]);
      double v = 0.0;
      const auto res = std::from_chars(teq.data(), teq.data() + teq.size(), v);
      if (r.id.empty()) {
        bad("column id: empty (every row needs an id)");
      } else if (teq.empty() || res.ec != std::errc() || res.ptr != teq.data() + teq.size() ||
                 !std::isfinite(v) || !(v > 0.0)) {
        bad(fmt::format("column T_eq: expected a period in s > 0, got \"{}\"", printable_excerpt(teq)));
      } else if (r.ground_class.empty() && r.motion.empty()) {
        bad("column ground_class: empty (give a ground class such as G3, or a motion file)");
      } else {
        r.teq_s = v;
      }
    }
  }
  // At the end of the text: a file without a header line cannot be processed.
  void finish(std::size_t last_line) const {
    if (!have_header_)
      throw InputError(fname_, last_line, "no header line; expected id,T_eq,ground_class,level,edition[,motion]");
  }

 private:
  enum Col { c_id, c_teq, c_ground, c_level, c_edition, c_motion, c_units, c_column, c_time_column, c_decimal, c_count };
  void header(std::string_view line, std::size_t line_no, BatchInput& in) {
    if (!split_csv(line, f_, why_)) throw InputError(fname_, line_no, "header: " + why_);
    for (std::size_t i = 0; i < f_.size(); ++i) {
      const std::string h = lower(f_[i]);
      int which = -1;
      if (h == "id") which = c_id;
      else if (h == "t_eq" || h == "teq" || h == "teq_s" || h == "t_eq_s") which = c_teq;
      else if (h == "ground_class" || h == "ground" || h == "class" || h == "ground class") which = c_ground;
      else if (h == "level") which = c_level;
      else if (h == "edition") which = c_edition;
      else if (h == "motion" || h == "motion_file") which = c_motion;
      else if (h == "motion_units") which = c_units;
      else if (h == "motion_column") which = c_column;
      else if (h == "motion_time_column") which = c_time_column;
      else if (h == "motion_decimal") which = c_decimal;
      if (which < 0) {  // other columns (names, notes): not read, carried to the outputs
        extra_idx_.push_back(i);
        in.extra_columns.push_back(f_[i]);
        continue;
      }
      if (col_[which] >= 0)
        throw InputError(fname_, line_no, fmt::format("header: column '{}' appears twice", f_[i]));
      col_[which] = static_cast<int>(i);
    }
    ncols_ = f_.size();
    std::vector<std::string> missing;
    if (col_[c_id] < 0) missing.push_back("id");
    if (col_[c_teq] < 0) missing.push_back("T_eq");
    if (col_[c_ground] < 0 && col_[c_motion] < 0) missing.push_back("ground_class (or motion)");
    if (!missing.empty())
      throw InputError(fname_, line_no,
                       fmt::format("header: missing column(s) {}; expected id,T_eq,ground_class,level,"
                                   "edition[,motion]",
                                   fmt::join(missing, ", ")));
    have_header_ = true;
  }

  std::string fname_;
  int col_[c_count];
  std::size_t ncols_ = 0;
  std::vector<std::size_t> extra_idx_;
  bool have_header_ = false;
  std::vector<std::string> f_;
  std::string why_;
};

// Where the CSV record that starts at `pos` ends: at a newline outside quotes (RFC 4180: a
// quoted field may span lines, so a multi-line note is one row, never phantom rows). A quote
// never closed up to the end of the text makes the record its physical line alone (reported
// invalid as "unterminated quoted field"), and the rows after it are read as usual. Returns false
// if the record may continue past the end of `text` and `at_eof` is false (read more first).
struct RecordEnd {
  std::size_t end = 0;       // index of the terminating '\n' (or text.size())
  std::size_t newlines = 0;  // line breaks inside the record
};
bool find_record_end(std::string_view text, std::size_t pos, bool at_eof, RecordEnd& r) {
  {
    // The common case, a line without quotes: its end is the next newline (two memchr scans
    // instead of a loop over its bytes); a quote falls through to the loop below.
    const std::size_t rest = text.size() - std::min(pos, text.size());
    const char* b = text.data() + std::min(pos, text.size());
    const char* nl = static_cast<const char*>(std::memchr(b, '\n', rest));
    const std::size_t len = nl ? static_cast<std::size_t>(nl - b) : rest;
    if (!std::memchr(b, '"', len)) {
      if (nl) {
        r = {pos + len, 0};
        return true;
      }
      if (!at_eof) return false;
      r = {text.size(), 0};
      return true;
    }
  }
  std::size_t e = pos, newlines = 0;
  bool in_quotes = false;
  for (; e < text.size(); ++e) {
    const char c = text[e];
    if (c == '"') {
      in_quotes = !in_quotes;
    } else if (c == '\n') {
      if (!in_quotes) {
        r = {e, newlines};
        return true;
      }
      ++newlines;
    }
  }
  if (!at_eof) return false;
  if (in_quotes) {
    r = {std::min(text.find('\n', pos), text.size()), 0};
  } else {
    r = {e, newlines};
  }
  return true;
}

// Computes prepared response work on worker threads while the batch's own thread assesses and
// writes rows in order. The batch thread claims a job it needs that no worker has started and
// runs it itself, so no core waits for another's queue.
class ResponsePool {
 public:
  struct Job {
    ResponseWork work;
    std::atomic<int> state{0};  // 0 queued, 1 running, 2 done
  };
  explicit ResponsePool(unsigned workers) {
    for (unsigned i = 0; i < workers; ++i) threads_.emplace_back([this] { loop(); });
  }
  ~ResponsePool() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
    }
    work_cv_.notify_all();
    for (auto& t : threads_) t.join();
  }
  ResponsePool(const ResponsePool&) = delete;
  ResponsePool& operator=(const ResponsePool&) = delete;

  std::shared_ptr<Job> submit(ResponseWork w) {
    auto j = std::make_shared<Job>();
    j->work = std::move(w);
    {
      std::lock_guard<std::mutex> lock(mu_);
      queue_.push_back(j);
    }
    work_cv_.notify_one();
    return j;
  }
  // The job's work, done: here if no worker has claimed it, else after the worker has finished.
  // While a worker runs it, this thread computes queued jobs from the far end of the queue (the
  // rows furthest ahead), so it does not sit idle while a core's worth of work is waiting: the
  // workers take jobs in row order, this thread the latest ones, and the two meet in the middle.
  ResponseWork& finish(Job& j) {
    int queued = 0;
    if (j.state.compare_exchange_strong(queued, 1)) {
      j.work.compute();
      j.state = 2;
      return j.work;
    }
    std::unique_lock<std::mutex> lock(mu_);
    while (j.state.load() != 2) {
      std::shared_ptr<Job> other;
      while (!queue_.empty() && !other) {
        other = std::move(queue_.back());
        queue_.pop_back();
        int q = 0;
        if (!other->state.compare_exchange_strong(q, 1)) other.reset();  // already taken
      }
      if (!other) {
        done_cv_.wait(lock, [&] { return j.state.load() == 2; });
        break;
      }
      lock.unlock();
      other->work.compute();
      lock.lock();
      other->state = 2;
      done_cv_.notify_all();
    }
    return j.work;
  }

 private:
  void loop() {
    for (;;) {
      std::shared_ptr<Job> j;
      {
        std::unique_lock<std::mutex> lock(mu_);
        work_cv_.wait(lock, [&] { return stop_ || !queue_.empty(); });
        if (stop_) return;
        j = std::move(queue_.front());
        queue_.pop_front();
      }
      int queued = 0;
      if (!j->state.compare_exchange_strong(queued, 1)) continue;  // the batch thread took it
      j->work.compute();
      {
        std::lock_guard<std::mutex> lock(mu_);
        j->state = 2;
      }
      done_cv_.notify_all();
    }
  }
  std::mutex mu_;
  std::condition_variable work_cv_, done_cv_;
  std::deque<std::shared_ptr<Job>> queue_;
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

// The batch file's own way to fix a record message: the column that says it.
std::string record_hint(const std::string& m) {
  if (m.find("states no unit") != std::string::npos) return " (give it in a motion_units column)";
  if (m.find("choose the acceleration column") != std::string::npos ||
      m.find("choose the column by its number") != std::string::npos)
    return " (give it in a motion_column column: a header-row name or a number from 1)";
  if (m.find("decimal comma declared") != std::string::npos) return " (give motion_decimal = comma)";
  if (m.find("time step must be given") != std::string::npos)
    return " (a batch reads records with a time column or a format that states the time step)";
  return {};
}

// The first-level key of the reuse table (every field a verdict depends on but T_eq).
void group_key(const BatchRow& row, std::string& key) {
  key.clear();
  key += row.edition;
  key += '\x1f';
  key += row.ground_class;
  key += '\x1f';
  key += row.level;
  key += '\x1f';
  key += row.motion;
  key += '\x1f';
  key += row.motion_units;
  if (!row.motion_column.empty() || !row.motion_time_column.empty() || !row.motion_decimal.empty()) {
    key += '\x1f';
    key += row.motion_column;
    key += '\x1f';
    key += row.motion_time_column;
    key += '\x1f';
    key += row.motion_decimal;
  }
}

// The verdict-reuse key of a row (every field a verdict depends on): its group key and the
// period's bits in decimal, written without a temporary string.
void request_key(const BatchRow& row, std::string& key) {
  group_key(row, key);
  key += '\x1f';
  char bits[24];
  const auto end = std::to_chars(bits, bits + sizeof bits, std::bit_cast<std::uint64_t>(row.teq_s)).ptr;
  key.append(bits, end);
}

}  // namespace

BatchRunner::VerdictsByTeq* BatchRunner::find_group(const BatchRow& row, GroupCache& c) {
  if (c.version == groups_version_ && row.edition == c.edition && row.ground_class == c.ground_class &&
      row.level == c.level && row.motion == c.motion && row.motion_units == c.motion_units &&
      row.motion_column == c.motion_column && row.motion_time_column == c.motion_time_column &&
      row.motion_decimal == c.motion_decimal)
    return c.group;
  group_key(row, c.key);
  const auto it = verdicts_.find(c.key);
  c.group = it == verdicts_.end() ? nullptr : &it->second;
  c.edition = row.edition;
  c.ground_class = row.ground_class;
  c.level = row.level;
  c.motion = row.motion;
  c.motion_units = row.motion_units;
  c.motion_column = row.motion_column;
  c.motion_time_column = row.motion_time_column;
  c.motion_decimal = row.motion_decimal;
  c.version = groups_version_;
  return c.group;
}

BatchInput parse_batch_csv(const std::string& text, const std::filesystem::path& file) {
  BatchInput in;
  in.file = file;
  BatchRecordParser parser(file.string());
  // A leading UTF-8 byte-order mark (Excel's "CSV UTF-8") is skipped.
  std::size_t pos = text.size() - strip_utf8_bom(text).size(), line_no = 0, next_line = 1;
  while (pos <= text.size()) {
    RecordEnd r;
    find_record_end(text, pos, true, r);
    line_no = next_line;
    next_line += r.newlines + 1;
    parser.record(std::string_view(text.data() + pos, r.end - pos), line_no, in);
    pos = r.end + 1;
    if (r.end >= text.size()) break;
  }
  parser.finish(line_no);
  return in;
}

BatchInput read_batch_csv(const std::filesystem::path& file) {
  require_regular_file(file, kMaxBatchBytes, "batch");
  note_input_file(file);  // no output of this run may replace it
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "cannot open the batch file");
  std::string text(static_cast<std::size_t>(std::filesystem::file_size(file)), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError(file.string(), 0, "read error");
  return parse_batch_csv(text, file);
}

struct BatchCsvReader::State {
  std::filesystem::path file;
  std::ifstream in;
  BatchRecordParser parser;
  std::string buf;          // unread text: [pos, buf.size())
  std::size_t pos = 0;
  bool eof = false, done = false, first = true;
  std::size_t line_no = 0, next_line = 1;
  std::uintmax_t size = 0, consumed = 0;
  std::vector<std::string> extra_columns;
  State(const std::filesystem::path& f) : file(f), parser(f.string()) {}

  // Reads the next chunk (1 MiB) after the unread text; false at the end of the file.
  bool fill() {
    if (eof) return false;
    buf.erase(0, pos);
    pos = 0;
    const std::size_t old = buf.size();
    buf.resize(old + (1u << 20));
    in.read(buf.data() + old, static_cast<std::streamsize>(1u << 20));
    buf.resize(old + static_cast<std::size_t>(in.gcount()));
    if (in.bad()) throw InputError(file.string(), 0, "read error");
    if (!in) eof = true;
    if (first && (buf.size() >= 3 || eof)) {  // a leading UTF-8 byte-order mark is skipped
      pos = buf.size() - strip_utf8_bom(buf).size();
      consumed = pos;
      first = false;
    }
    return true;
  }
  // The next record into `in`; false at the end.
  bool next_record(BatchInput& out) {
    if (done) return false;
    RecordEnd r;
    while (first || !find_record_end(buf, pos, eof, r)) fill();
    line_no = next_line;
    next_line += r.newlines + 1;
    consumed += r.end + 1 - pos;
    parser.record(std::string_view(buf.data() + pos, r.end - pos), line_no, out);
    pos = r.end + 1;
    if (r.end >= buf.size() && eof) done = true;
    return true;
  }
};

BatchCsvReader::BatchCsvReader(const std::filesystem::path& file) {
  require_regular_file(file, kMaxBatchBytes, "batch");
  note_input_file(file);  // no output of this run may replace it
  s_ = std::make_unique<State>(file);
  s_->in.open(file, std::ios::binary);
  if (!s_->in) throw InputError(file.string(), 0, "cannot open the batch file");
  s_->size = std::filesystem::file_size(file);
  // The header first (the outputs need its carried columns); a file without one is an error.
  BatchInput head;
  while (!s_->parser.have_header() && s_->next_record(head)) {
  }
  s_->parser.finish(s_->line_no);
  s_->extra_columns = std::move(head.extra_columns);
}

BatchCsvReader::~BatchCsvReader() = default;

const std::vector<std::string>& BatchCsvReader::extra_columns() const noexcept { return s_->extra_columns; }
std::uintmax_t BatchCsvReader::bytes_read() const noexcept { return std::min(s_->consumed, s_->size); }
std::uintmax_t BatchCsvReader::file_size() const noexcept { return s_->size; }

bool BatchCsvReader::next(BatchInput& block, std::size_t max_rows) {
  // The block's vectors keep their storage: a caller that passes the same block again reuses it
  // (no fresh 2 MB row array, and its page faults, per block).
  block.rows.clear();
  block.invalid.clear();
  block.file = s_->file;
  block.extra_columns = s_->extra_columns;
  block.rows.reserve(std::max<std::size_t>(max_rows, 1));  // no regrowth (each move copies a row's strings' heads)
  while (batch_row_count(block) < std::max<std::size_t>(max_rows, 1) && s_->next_record(block)) {
  }
  return batch_row_count(block) > 0;
}

// Messages in a deliverable table name data files relative to their data directory, not by the
// absolute path of the installation ("G3.yaml", "the ground-class directory").
std::string BatchRunner::relative_to_data_dirs(std::string m) const {
  auto replace_all = [&](const std::string& from, const std::string& to) {
    if (from.empty()) return;
    for (std::size_t p = m.find(from); p != std::string::npos; p = m.find(from, p + to.size())) m.replace(p, from.size(), to);
  };
  std::vector<std::pair<std::string, std::string>> dirs;
  if (engine_.ground()) dirs.emplace_back(engine_.ground()->directory().string(), "the ground-class directory");
  dirs.emplace_back(engine_.editions().directory().string(), "the edition directory");
  for (auto& [d, name] : dirs) {
    while (d.size() > 1 && d.back() == '/') d.pop_back();
    replace_all(fmt::format("{}/", d), "");
    replace_all(fmt::format("'{}'", d), name);
    replace_all(d, name);
  }
  return m;
}

int BatchSummary::exit_code() const noexcept {
  if (fail) return 1;
  if (invalid || error || total() == 0) return 3;
  if (not_applicable) return 2;
  return 0;
}

std::size_t batch_row_count(const BatchInput& input) noexcept {
  return input.rows.size() + input.invalid.size();
}

BatchInput slice_batch_input(const BatchInput& input, std::size_t begin, std::size_t end) {
  if (begin > end) throw Error(fmt::format("batch rows {}:{}: the first row is after the last", begin, end));
  BatchInput out;
  out.file = input.file;
  out.extra_columns = input.extra_columns;
  // The same merge by line number as BatchRunner::run, counting positions.
  std::size_t ri = 0, ii = 0, pos = 0;
  while ((ri < input.rows.size() || ii < input.invalid.size()) && pos < end) {
    const bool take_invalid =
        ii < input.invalid.size() && (ri >= input.rows.size() || input.invalid[ii].line < input.rows[ri].line);
    if (take_invalid) {
      if (pos >= begin) out.invalid.push_back(input.invalid[ii]);
      ++ii;
    } else {
      if (pos >= begin) out.rows.push_back(input.rows[ri]);
      ++ri;
    }
    ++pos;
  }
  return out;
}

unsigned BatchRunner::thread_count() const noexcept {
  return threads_ ? threads_ : std::max(1u, std::thread::hardware_concurrency());
}

BatchSummary BatchRunner::run(const BatchInput& input, const std::function<void(const BatchResult&)>& on_result,
                              const std::function<void(std::size_t, std::size_t)>& on_progress) {
  BatchSummary s;
  const std::size_t total = input.rows.size() + input.invalid.size();
  std::size_t ri = 0, ii = 0, done = 0, reported = 0;
  const std::filesystem::path base = input.file.parent_path();
  std::string key, ahead_key;
  GroupCache ahead_group, row_group;
  BatchResult res;
  // Responses on all cores: the rows ahead of the one being written are looked at, and the
  // responses of their new design-motion requests are computed by the pool; the rows are still
  // assessed and written one by one in file order, from the engine's cache, so the outputs are
  // the same bytes for any thread count.
  const unsigned threads = thread_count();
  std::optional<ResponsePool> pool;
  if (threads > 1 && input.rows.size() > 1) pool.emplace(threads - 1);
  std::unordered_map<std::string, std::shared_ptr<ResponsePool::Job>> pending;  // by row key
  std::unordered_set<std::string> inflight;  // response keys with a job
  std::size_t ahead = 0;                     // next row of input.rows to look at
  constexpr std::size_t kWindow = 4096, kMaxPending = 256;
  // The verdict the look-ahead found for a row (one key and one lookup per row, not two): valid
  // while the reuse table has not been cleared since (`generation`).
  std::vector<std::shared_ptr<const BatchVerdict>> known;
  std::size_t generation = 0;
  std::vector<std::size_t> known_generation;
  if (pool) {
    known.resize(input.rows.size());
    known_generation.resize(input.rows.size());
  }
  auto look_ahead = [&](std::size_t upto) {
    for (; ahead < input.rows.size() && ahead < upto && pending.size() < kMaxPending; ++ahead) {
      const BatchRow& row = input.rows[ahead];
      if (!row.motion.empty()) continue;  // a user motion: read and assessed in row order
      if (VerdictsByTeq* g = find_group(row, ahead_group)) {
        if (const auto v = g->find(std::bit_cast<std::uint64_t>(row.teq_s)); v != g->end()) {
          known[ahead] = v->second;
          known_generation[ahead] = generation;
          continue;
        }
      }
      request_key(row, ahead_key);
      if (pending.count(ahead_key)) continue;
      AssessmentRequest rq;
      rq.edition = row.edition;
      rq.level = row.level;
      rq.teq_s = row.teq_s;
      rq.ground_class = row.ground_class;
      std::optional<ResponseWork> w = engine_.prepare_responses(rq);
      if (!w || !inflight.insert(w->key).second) continue;
      pending.emplace(ahead_key, pool->submit(std::move(*w)));
    }
  };
  while (ri < input.rows.size() || ii < input.invalid.size()) {
    const bool take_invalid =
        ii < input.invalid.size() && (ri >= input.rows.size() || input.invalid[ii].line < input.rows[ri].line);
    res.entry.reset();
    res.message.clear();
    res.note.clear();
    res.extra_names = &input.extra_columns;
    if (take_invalid) {
      const auto& b = input.invalid[ii++];
      res.line = b.line;
      res.id = b.id;
      res.status = "invalid";
      res.message = b.message;
      res.extra = &b.extra;
      ++s.invalid;
    } else {
      const BatchRow& row = input.rows[ri++];
      res.line = row.line;
      res.id = row.id;
      res.note = row.note;
      res.extra = &row.extra;
      const std::size_t row_index = ri - 1;
      if (pool) look_ahead(ri + kWindow);
      // Bounded memory (each verdict holds its trace, ~12 kB): past the cap the reuse table starts
      // afresh; rows still stream out one by one (the engine's response cache stays).
      if (verdict_count_ >= max_verdicts_) {
        verdicts_.clear();
        verdict_count_ = 0;
        ++groups_version_;
        ++generation;
      }
      const bool seen = pool && known[row_index] && known_generation[row_index] == generation;
      if (seen) {
        res.entry = std::move(known[row_index]);
      } else {
        const std::uint64_t teq_bits = std::bit_cast<std::uint64_t>(row.teq_s);
        VerdictsByTeq* group = find_group(row, row_group);
        VerdictsByTeq::iterator it;
        if (!group || (it = group->find(teq_bits)) == group->end()) {
          request_key(row, key);
          if (pool) {
            if (auto p = pending.find(key); p != pending.end()) {
              ResponseWork& w = pool->finish(*p->second);
              inflight.erase(w.key);
              engine_.store_responses(std::move(w));
              pending.erase(p);
            }
          }
          auto bv = std::make_shared<BatchVerdict>();
          AssessmentRequest rq;
          rq.edition = row.edition;
          rq.level = row.level;
          rq.teq_s = row.teq_s;
          rq.strict = strict_;
          bool ok = true;
          if (!row.motion.empty()) {
            if (motions_.size() >= kMaxCachedMotions) motions_.clear();  // bounded memory
            const std::string mkey = row.motion + '\x1f' + row.motion_units + '\x1f' + row.motion_column + '\x1f' +
                                     row.motion_time_column + '\x1f' + row.motion_decimal;
            auto mit = motions_.find(mkey);
            try {
              // Below the CSV's directory and a regular file, unless the user allowed more; the
              // file's content never reaches the message (D5).
              const std::filesystem::path p = resolve_confined(base, row.motion, allow_outside_);
              if (mit == motions_.end()) {
                RecordOptions ro;  // no silent unit: a record that states none needs motion_units
                if (!row.motion_units.empty()) ro.unit = parse_accel_unit(row.motion_units);
                if (!row.motion_column.empty()) choose_record_column(ro, row.motion_column, false, "column motion_column");
                if (!row.motion_time_column.empty())
                  choose_record_column(ro, row.motion_time_column, true, "column motion_time_column");
                if (!row.motion_decimal.empty()) ro.decimal = parse_decimal_mark(row.motion_decimal, "column motion_decimal");
                mit = motions_.emplace(mkey, std::make_shared<const Motion>(read_record(p, ro))).first;
              }
              rq.motion = *mit->second;
              rq.ground_class = row.ground_class;  // the site's class, recorded (as check --motion --ground)
            } catch (const std::exception& e) {
              bv->verdict.status = VerdictStatus::error;
              // A file outside the CSV's directory (--allow-motion-outside) may be any file of the
              // machine: the reader's message, which can quote a few characters of it, is withheld
              // (issue 23, N16); its line is kept.
              bool outside = false;
              if (allow_outside_) try {
                  (void)resolve_confined(base, row.motion, false);
                } catch (const std::exception&) {
                  outside = true;
                }
              const auto* located = dynamic_cast<const InputError*>(&e);
              bv->verdict.message =
                  outside ? fmt::format("motion file '{}'{}: not a readable record (the reader's message is not shown "
                                        "for a file outside the CSV's directory: it may quote the file)",
                                        utf8_or_escaped(row.motion),
                                        located && located->line() ? fmt::format(":{}", located->line()) : "")
                          : fmt::format("motion file '{}': {}{}", utf8_or_escaped(row.motion), e.what(),
                                        record_hint(e.what()));
              ok = false;
            }
          } else {
            rq.ground_class = row.ground_class;
          }
          if (ok) bv->verdict = engine_.assess(rq);
          bv->verdict.message = relative_to_data_dirs(bv->verdict.message);
          ++s.assessed;
          render(*bv, row, precision_);
          if (!keep_traces_) bv->verdict.trace = Trace{};
          if (!group) {
            group_key(row, key);
            group = &verdicts_[key];
            ++groups_version_;  // the look-ahead may have remembered this group as absent
          }
          it = group->emplace(teq_bits, std::move(bv)).first;
          ++verdict_count_;
        }
        res.entry = it->second;
      }
      const VerdictStatus st = res.entry->verdict.status;
      res.status = to_string(st);
      switch (st) {
        case VerdictStatus::pass: ++s.pass; break;
        case VerdictStatus::fail: ++s.fail; break;
        case VerdictStatus::not_applicable: ++s.not_applicable; break;
        case VerdictStatus::error: ++s.error; break;
      }
    }
    if (on_result) on_result(res);
    ++done;
    // Every 1024 rows, and after each new assessment (those are the slow rows).
    if (on_progress && (done % 1024 == 0 || done == total || s.assessed != reported)) {
      reported = s.assessed;
      on_progress(done, total);
    }
  }
  if (on_progress && total == 0) on_progress(0, 0);
  return s;
}

BatchSummary& BatchSummary::operator+=(const BatchSummary& o) noexcept {
  pass += o.pass;
  fail += o.fail;
  not_applicable += o.not_applicable;
  error += o.error;
  invalid += o.invalid;
  assessed += o.assessed;
  return *this;
}

std::string batch_csv_header(const std::vector<std::string>& extra_columns) {
  std::string h = "line,id,status,edition,ground_class,level,T_eq_s,index,response,limit,unit,utilisation,margin,"
                  "request_sha256,edition_sha256,motion,message,indicative,indicative_reasons,note,warnings";
  for (const auto& c : extra_columns) {
    h += ',';
    h += csv_field(c);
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
  fmt::format_to(std::back_inserter(o), "{{\"line\":{},\"id\":\"", r.line);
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
