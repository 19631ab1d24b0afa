#pragma once
/// \file batch.hpp  Batch checks: one verdict per structure row of a CSV file.
///
/// Input (docs/cli.md, "batch"): a header line naming the columns `id`, `T_eq` (or `teq_s`),
/// `ground_class` (or `ground`), `level`, `edition` and optionally `motion` (a record file,
/// relative to the CSV's directory) and `motion_units`; `level` and `edition` may be empty
/// (defaults). Ground class and level are matched case-insensitively (`g3` → G3, with a note in
/// the row). Any other column (a name, a note) is carried unchanged to the outputs. Blank lines and
/// lines starting with '#' are ignored. Invalid rows are reported with their line number and do not
/// stop the others.
///
/// Speed: identical requests (edition, class, level, T_eq bits) are assessed once and their
/// verdict reused; the engine's response cache covers the rest, so a batch with many rows and few
/// distinct T_eq values costs little more than its distinct requests.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <unordered_map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "runsafe/engine.hpp"

namespace runsafe {

/// One structure to check.
struct BatchRow {
  std::size_t line = 0;  ///< 1-based line in the CSV file
  std::string id;
  double teq_s = 0.0;
  std::string ground_class, level, edition;
  std::string motion;    ///< record file as written in the CSV (empty: the class's design motions)
  std::string motion_units;  ///< `motion_units` column: unit of a record that does not state its own
  /// `motion_column`, `motion_time_column`, `motion_decimal` columns: how to read a plain-text/CSV
  /// record (a header-row name or a number from 1; comma or point), as check's --column,
  /// --time-column and --decimal.
  std::string motion_column, motion_time_column, motion_decimal;
  std::vector<std::string> extra;  ///< values of the columns runsafe does not read, carried to the outputs
  std::string note;      ///< what the parser normalised ("ground class 'g3' read as G3")
};

/// A row that could not be read.
struct BatchInvalidRow {
  std::size_t line = 0;
  std::string id;       ///< if it could be read
  std::string message;  ///< "column T_eq: expected a number > 0, got "abc""
  std::vector<std::string> extra;  ///< the carried columns, when the row could be split
};

/// A parsed batch file.
struct BatchInput {
  std::filesystem::path file;  ///< for messages and to resolve motion files
  std::vector<BatchRow> rows;
  std::vector<BatchInvalidRow> invalid;
  std::vector<std::string> extra_columns;  ///< header names of the carried columns, in file order
};

/// Parses batch CSV text (RFC 4180 quoting). A missing header column is an InputError (nothing can
/// be processed); bad rows go to `invalid` with their line number.
BatchInput parse_batch_csv(const std::string& text, const std::filesystem::path& file = "STRUCTURES.csv");
/// Reads and parses a batch file. Throws InputError if it cannot be read.
BatchInput read_batch_csv(const std::filesystem::path& file);

/// Rows of a batch, valid and invalid, counted in file order: the unit of a row block.
std::size_t batch_row_count(const BatchInput& input) noexcept;
/// The rows [begin, end) of `input` in file order (valid and invalid alike; `end` is clipped to
/// batch_row_count()). Each row keeps its line number, so running the blocks [0, a), [a, b), …
/// and concatenating their output lines in block order gives exactly the output of the whole
/// file (verdicts do not depend on the other rows; docs/scaling.md). Throws Error if begin > end.
BatchInput slice_batch_input(const BatchInput& input, std::size_t begin, std::size_t end);

/// Reads a batch file block by block: the same header, rows, invalid rows and messages as
/// read_batch_csv(), in file order, with memory bounded by the block size (plus the longest
/// record: a quote never closed makes the reader look ahead to the end of the file, at most
/// kMaxBatchBytes) for any number of rows. The constructor reads up to the header line and
/// throws InputError as read_batch_csv() does (no header, a missing column, unreadable file).
class BatchCsvReader {
 public:
  explicit BatchCsvReader(const std::filesystem::path& file);
  ~BatchCsvReader();
  BatchCsvReader(const BatchCsvReader&) = delete;
  BatchCsvReader& operator=(const BatchCsvReader&) = delete;
  /// Header names of the carried columns (as BatchInput::extra_columns).
  const std::vector<std::string>& extra_columns() const noexcept;
  /// Replaces `block` with the next up to `max_rows` rows (valid and invalid, counted as
  /// batch_row_count()); false when no row is left.
  bool next(BatchInput& block, std::size_t max_rows);
  /// Bytes of the file consumed so far, and its size (for a progress display).
  std::uintmax_t bytes_read() const noexcept;
  std::uintmax_t file_size() const noexcept;

 private:
  struct State;
  std::unique_ptr<State> s_;
};

/// A verdict shared by every row with the same request, with its output fields rendered once.
struct BatchVerdict {
  Verdict verdict;
  std::string csv_fields;   ///< everything of the CSV line after "line,id,"
  std::string json_fields;  ///< everything of the JSON line after {"line":..,"id":..,
  std::string csv_warnings;  ///< the `warnings` CSV field (the verdict's warnings, "; "-joined)
};

/// The outcome of one row (a verdict, or the reason the row is invalid).
struct BatchResult {
  std::size_t line = 0;
  std::string id;
  std::string status;  ///< "pass", "fail", "not_applicable", "error" or "invalid"
  std::shared_ptr<const BatchVerdict> entry;  ///< null for invalid rows
  std::string message;                        ///< invalid rows: why
  std::string note;                           ///< the row's normalisation note, if any
  const std::vector<std::string>* extra = nullptr;        ///< carried column values (may be null)
  const std::vector<std::string>* extra_names = nullptr;  ///< their header names
};

/// Counts per status and the batch exit code.
struct BatchSummary {
  std::size_t pass = 0, fail = 0, not_applicable = 0, error = 0, invalid = 0;
  std::size_t assessed = 0;  ///< distinct requests actually assessed (the rest reused a verdict)
  std::size_t total() const noexcept { return pass + fail + not_applicable + error + invalid; }
  /// 1 if any row fails; else 3 if any row is invalid or gave an error (or there are no rows);
  /// else 2 if any row is not applicable; else 0 (every row passes). A failure outranks an input
  /// problem because it is the safety-relevant news; the counts tell the rest.
  int exit_code() const noexcept;
  /// Adds the counts of another run (the blocks of one streamed batch).
  BatchSummary& operator+=(const BatchSummary& o) noexcept;
};

/// Runs a batch through one engine, in row order. `on_result` receives each row's result as soon as
/// it is known (for streaming output); `on_progress(done, total)` is called now and then.
/// The responses of new design-motion requests are computed ahead on thread_count() threads
/// (this one included); rows are still assessed and delivered one by one in file order, so the
/// results are the same for any thread count. Verdicts are reused across run() calls (the
/// blocks of a BatchCsvReader).
class BatchRunner {
 public:
  explicit BatchRunner(Engine& engine) : engine_(engine) {}
  /// Processes every row and invalid row of `input` (merged in line order).
  BatchSummary run(const BatchInput& input, const std::function<void(const BatchResult&)>& on_result,
                   const std::function<void(std::size_t, std::size_t)>& on_progress = {});
  /// Forgets the verdicts of earlier runs (the engine's own cache is separate).
  void clear() {
    verdicts_.clear();
    verdict_count_ = 0;
    ++groups_version_;
    motions_.clear();
    edition_titles_.clear();
  }
  /// Lets a row's `motion` name any file (absolute, `..`, symlinks out of the CSV's directory).
  /// Off by default: a CSV may only name files below its own directory (docs/security.md).
  void allow_motion_outside(bool allow) { allow_outside_ = allow; }
  /// Strict verdicts (AssessmentRequest::strict): a row whose verdict rests on a plausibility
  /// warning is an error row. Off by default; the warnings are in every row either way.
  void strict(bool s) noexcept { strict_ = s; }
  /// Caps the verdicts (with their traces) kept for reuse: at most `n` (at least 1; default
  /// 4096), so memory stays bounded for any number of distinct requests. Results do not depend on it.
  void max_cached_verdicts(std::size_t n) noexcept { max_verdicts_ = n ? n : 1; }
  /// Verdicts kept for reuse now (never more than max_cached_verdicts).
  std::size_t cached_verdicts() const noexcept { return verdict_count_; }
  /// Keep each verdict's trace in BatchResult::entry (default true). With false the trace is
  /// dropped once the row's output fields are rendered (they hold its references: request and
  /// edition SHA-256, plugin, data files), so a batch that does not write traces neither keeps
  /// ~12 kB per distinct request nor touches that memory again; outputs are the same.
  void keep_traces(bool keep) noexcept { keep_traces_ = keep; }
  /// Significant digits of the CSV's response, limit, utilisation and margin (1 … 17; 0, the
  /// default: the shortest text that reads back to the same double). The JSON lines keep full
  /// precision, as traces do. Set it before run(): rendered rows are reused.
  void precision(int significant) noexcept { precision_ = significant; }
  /// Threads that compute responses (0, the default: one per core; 1: all on the calling thread).
  void threads(unsigned n) noexcept { threads_ = n; }
  /// The threads run() uses (threads() resolved: at least 1).
  unsigned thread_count() const noexcept;
  /// The editions whose limits the verdicts so far rest on, as (edition id, English title) in the
  /// order first assessed (file order, for any thread count), each once: the title says what the
  /// limit rests on ("derived by runsafe", "not the printed curve", a car's calibration label), so
  /// a batch can show it once beside its verdicts (`runsafe batch`'s summary on stderr) rather
  /// than on every row. Editions that gave no title (an unknown edition's error rows) are not
  /// listed. Collected at each new assessment, not per row.
  const std::vector<std::pair<std::string, std::string>>& edition_titles() const noexcept { return edition_titles_; }

 private:
  std::string relative_to_data_dirs(std::string message) const;
  static constexpr std::size_t kMaxCachedMotions = 64;
  static constexpr std::size_t kMaxCachedVerdicts = 4096;
  Engine& engine_;
  bool allow_outside_ = false;
  bool strict_ = false;
  bool keep_traces_ = true;
  unsigned threads_ = 0;
  int precision_ = 0;
  std::size_t max_verdicts_ = kMaxCachedVerdicts;
  // The reuse table: (edition, class, level, motion, motion_units) → T_eq bits → verdict. Two
  // levels so that a row costs a few short string compares (rows mostly share the first level)
  // and an integer lookup, not the building and hashing of a whole request key.
  using VerdictsByTeq = std::unordered_map<std::uint64_t, std::shared_ptr<const BatchVerdict>>;
  struct GroupCache {  // the first-level entry of the last row looked up (see find_group)
    std::size_t version = SIZE_MAX;
    std::string edition, ground_class, level, motion, motion_units, motion_column, motion_time_column, motion_decimal,
        key;
    VerdictsByTeq* group = nullptr;
  };
  VerdictsByTeq* find_group(const BatchRow& row, GroupCache& cache);
  std::unordered_map<std::string, VerdictsByTeq> verdicts_;
  std::size_t verdict_count_ = 0;
  std::size_t groups_version_ = 0;  // bumped when a first-level entry is added or all are cleared
  std::map<std::string, std::shared_ptr<const Motion>> motions_;    // motion file → motion
  // (a few entries: one per edition file used, so a linear search at each new assessment)
  std::vector<std::pair<std::string, std::string>> edition_titles_;
};

/// CSV header of batch_csv_line(), then the carried input columns: each by its own name, or
/// "input_" + it when runsafe's CSV has a column of that name (case-insensitively: `note`, `Status`).
std::string batch_csv_header(const std::vector<std::string>& extra_columns = {});
/// One result as a CSV line: line,id,status,edition,ground_class,level,T_eq_s,index,response,
/// limit,unit,utilisation,margin,request_sha256,edition_sha256,motion,message,indicative,
/// indicative_reasons,note,warnings, then the carried input columns (round-trip numbers).
std::string batch_csv_line(const BatchResult& r);
/// Appends batch_csv_line(r) to `out` (no temporary strings: the batch hot path).
void append_batch_csv_line(std::string& out, const BatchResult& r);
/// Appends batch_json_line(r) to `out`.
void append_batch_json_line(std::string& out, const BatchResult& r);
/// One result as a JSON line with its trace references: request (what was assessed), verdict
/// values, request_sha256, edition_sha256, plugin name/version/sha256, data files with SHA-256,
/// and the `runsafe check` command that reproduces the full trace. `edition_title` is the
/// edition's English title (what the limit rests on; null when the verdict has none).
std::string batch_json_line(const BatchResult& r);

}  // namespace runsafe
