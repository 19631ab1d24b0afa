// The batch CSV as rows: the header's columns, RFC 4180 records (a quoted field may span lines),
// each row checked and kept with its line number, from a whole text or a file read block by block
// (both through one parser, so they give the same rows). The runner is batch.cpp.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <cstdint>
#include <sys/mman.h>

#include "batch_lines.hpp"
#include "runsafe/batch.hpp"
#include "runsafe/confine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/text.hpp"

namespace runsafe {

namespace {

// The row array of a large batch in huge pages where the system grants them on request
// (transparent_hugepage "madvise", Debian's default): 100,000 rows are 36 MB, 8,800 fresh 4 kB
// pages, and on a virtual machine each first touch costs microseconds (most of the parse's time,
// docs/performance.md). Only a hint on the 2 MB-aligned inside of the array: nothing changes
// where it is refused.
void advise_huge_pages(const void* p, std::size_t bytes) noexcept {
#ifdef MADV_HUGEPAGE
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto a = reinterpret_cast<std::uintptr_t>(p);
  const std::uintptr_t b = (a + kHuge - 1) & ~(kHuge - 1), e = (a + bytes) & ~(kHuge - 1);
  if (e > b) (void)::madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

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
      // (Valid text, the usual case, is assigned in place: no temporary string per field.)
      auto text = [](std::string& to, std::string_view v) {
        if (first_invalid_utf8(v) == std::string_view::npos) to.assign(v.data(), v.size());
        else to = utf8_or_escaped(v);
      };
      text(r.id, get(col_[c_id]));
      text(r.ground_class, get(col_[c_ground]));
      text(r.level, get(col_[c_level]));
      text(r.edition, get(col_[c_edition]));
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
  // The carried columns are keys of the JSON line's `columns` (a repeated name would drop a
  // value) and names of the CSV header after runsafe's own (batch_csv_carried_name).
  void refuse_repeated_names(const std::vector<std::string>& carried, std::size_t line_no) const {
    for (std::size_t i = 0; i < carried.size(); ++i)
      for (std::size_t j = 0; j < i; ++j) {
        if (carried[j] == carried[i])
          throw InputError(fname_, line_no, fmt::format("header: column '{}' appears twice", carried[i]));
        if (const std::string csv = batch_csv_carried_name(carried[i]); csv == batch_csv_carried_name(carried[j]))
          throw InputError(fname_, line_no,
                           fmt::format("header: columns '{}' and '{}' would both be '{}' in the output CSV (an input "
                                       "column named as one of runsafe's gets the prefix input_); rename one of them",
                                       carried[j], carried[i], csv));
      }
  }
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
    refuse_repeated_names(in.extra_columns, line_no);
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

}  // namespace

BatchInput parse_batch_csv(const std::string& text, const std::filesystem::path& file) {
  BatchInput in;
  in.file = file;
  BatchRecordParser parser(file.string());
  // Room for every row at once: growing by doubling moved each row's ten strings about twice and
  // touched twice the pages (a 100,000-row batch: 36 MB of rows). A record takes a line, and a
  // row at least 8 bytes (five fields, four commas, a newline), so the reservation is bounded by
  // the text's size whatever it holds; shorter rows just grow the vector as before.
  in.rows.reserve(std::min<std::size_t>(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1,
                                        text.size() / 8 + 1));
  advise_huge_pages(in.rows.data(), in.rows.capacity() * sizeof(BatchRow));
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
  const BatchRow* const before = block.rows.data();
  block.rows.reserve(std::max<std::size_t>(max_rows, 1));  // no regrowth (each move copies a row's strings' heads)
  if (block.rows.data() != before) advise_huge_pages(block.rows.data(), block.rows.capacity() * sizeof(BatchRow));
  while (batch_row_count(block) < std::max<std::size_t>(max_rows, 1) && s_->next_record(block)) {
  }
  return batch_row_count(block) > 0;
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

}  // namespace runsafe
