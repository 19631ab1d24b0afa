// runsafe batch: a verdict per structure row of a CSV file, as CSV and JSON lines with trace
// references; invalid rows reported with their line number while the rest is processed.
#include <fmt/format.h>
#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <iostream>
#include <set>
#include <unordered_map>
#include <tuple>

#include "command_core.hpp"
#include "commands.hpp"
#include "engine_options.hpp"
#include "runsafe/batch.hpp"

namespace runsafe::cli {
namespace {

struct BatchArgs {
  EngineArgs engine;
  std::string input, out_csv, out_jsonl, trace_dir;
  std::string rows;  // "A:B": only rows A..B-1 (a row block, docs/scaling.md)
  bool quiet = false, no_progress = false, motion_anywhere = false, strict = false;
  unsigned threads = 0;  // 0: one per core
  int precision = 0;     // 0: full (the shortest text that reads back to the same double)
  std::string lang = "en";  // --lang: its lines on stderr (the CSV and JSON lines are data: unchanged)
};

// A line of batch's on stderr in the command's --lang (the catalogue's batch.* rows).
std::string batch_says(const std::string& id, const MessageArgs& args) { return message_text(id, args, message_language()); }

// One thread that runs the tasks given to it one at a time, in order (started at the first task):
// the batch's read-ahead and rendering lanes. A thread kept for the whole run instead
// of one std::async per block or per MiB (about 75 thread starts for a 100k-row batch, each
// 0.1-0.7 ms of latency on a loaded 2-core VM). A task's exception is kept and rethrown by
// wait(); the tasks after it are skipped.
class SerialWorker {
 public:
  SerialWorker() = default;
  SerialWorker(const SerialWorker&) = delete;
  SerialWorker& operator=(const SerialWorker&) = delete;
  ~SerialWorker() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;  // (an exception left the run: queued tasks are dropped, a running one ends)
    }
    cv_.notify_all();
    if (thread_.joinable()) thread_.join();
  }
  void submit(std::function<void()> task) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (!thread_.joinable()) thread_ = std::thread([this] { loop(); });
      queue_.push_back(std::move(task));
    }
    cv_.notify_all();
  }
  // Waits until at most `n` tasks are queued or running (0: all done); rethrows a task's error.
  void wait(std::size_t n = 0) {
    std::unique_lock<std::mutex> lock(mu_);
    done_cv_.wait(lock, [&] { return queue_.size() + (busy_ ? 1 : 0) <= n || error_; });
    if (error_) std::rethrow_exception(error_);  // (kept: every later wait fails the same way)
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> lock(mu_);
    for (;;) {
      cv_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (stop_) return;
      std::function<void()> task = std::move(queue_.front());
      queue_.pop_front();
      if (error_) continue;  // skipped after a failure (the run is ending with that error)
      busy_ = true;
      lock.unlock();
      std::exception_ptr e;
      try {
        task();
      } catch (...) {
        e = std::current_exception();
      }
      lock.lock();
      busy_ = false;
      if (e) error_ = e;
      done_cv_.notify_all();
    }
  }
  std::mutex mu_;
  std::condition_variable cv_, done_cv_;
  std::deque<std::function<void()>> queue_;
  bool stop_ = false, busy_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

// An optional output of the batch through the shared writer (runsafe/output_file.hpp): lines are
// gathered in a buffer and written in large blocks; the target is replaced only at commit().
class BatchOut {
 public:
  explicit BatchOut(const std::string& file) {
    if (!file.empty()) {
      out_ = std::make_unique<OutputFile>(file);
      stdout_ = file == "-";
      buf_ = fresh_buffer();
    }
  }
  explicit operator bool() const { return out_ != nullptr; }
  // Text before the rows (the CSV header). To a file it goes into the buffer, so the first full
  // buffer still goes out as one block (a header waiting in OutputFile's own buffer made it copy
  // every block of the CSV once more); standard output gets it at once, as before.
  void write(const std::string& s) {
    if (stdout_) out_->write(s);
    else buf_ += s;
  }
  std::string& buffer() { return buf_; }
  // A full buffer is written at once by the thread that fills it (the rendering thread when the
  // batch is pipelined, so the write still overlaps the assessment), then filled again: one
  // buffer an output, its pages touched once and warm in this core's cache when the kernel copies
  // it. A writer thread of its own made the kernel read each block from the other core's cache
  // and kept several fresh buffers: more CPU and more wall time at --threads 1 and 2
  // (docs/performance.md, seventh pass).
  void flush_if_full() {
    if (buf_.size() < kBlockBytes) return;
    out_->write(buf_);  // (a block >= 1 MiB goes to the file as it is: OutputFile::write)
    buf_.clear();
  }
  void flush_buffer() {
    if (out_ && !buf_.empty()) out_->write(buf_);
    buf_.clear();
  }
  void commit() {
    if (out_) out_->commit();
  }

 private:
  static constexpr std::size_t kBlockBytes = std::size_t{1} << 20;
  // A buffer that takes a block and the line that fills it without growing (growing by doubling
  // copied it about once and touched twice its pages; longer lines still grow it).
  static std::string fresh_buffer() {
    std::string b;
    b.reserve(kBlockBytes + (std::size_t{64} << 10));
    return b;
  }
  std::unique_ptr<OutputFile> out_;
  bool stdout_ = false;
  std::string buf_;
};

// "A:B", "A:" (to the end) or ":B" of --rows: 0-based, B exclusive, rows valid or invalid in file order.
std::pair<std::size_t, std::size_t> parse_rows(const std::string& text) {
  const auto colon = text.find(':');
  auto number = [&](std::string_view v, std::size_t fallback) {
    if (v.empty()) return fallback;
    std::size_t n = 0;
    if (std::from_chars(v.data(), v.data() + v.size(), n).ptr != v.data() + v.size())
      throw Error(fmt::format("--rows: expected A:B (0-based rows, B exclusive, e.g. 0:1000), got \"{}\"", text));
    return n;
  };
  if (colon == std::string::npos)
    throw Error(fmt::format("--rows: expected A:B (0-based rows, B exclusive, e.g. 0:1000), got \"{}\"", text));
  const std::string_view t(text);
  const auto r = std::pair{number(t.substr(0, colon), 0), number(t.substr(colon + 1), SIZE_MAX)};
  if (r.first > r.second) throw Error(fmt::format("--rows {}: the first row is after the last", text));
  return r;
}

int run(const BatchArgs& a) {
  // Rows are read and processed block by block (bounded memory for any number of rows); the
  // header (and its errors) come first, before any output is opened.
  BatchCsvReader reader(a.input);
  // A row block writes exactly its lines of the whole run's outputs; only the block that starts at
  // row 0 writes the CSV header, so the blocks concatenated in order are the whole output.
  bool header = true;
  std::size_t first = 0, last = SIZE_MAX;
  if (!a.rows.empty()) {
    std::tie(first, last) = parse_rows(a.rows);
    header = first == 0;
  }
  Engine engine(a.engine.options());
  // Without an output option the CSV goes to stdout.
  BatchOut csv(a.out_csv.empty() && a.out_jsonl.empty() ? std::string("-") : a.out_csv);
  BatchOut jsonl(a.out_jsonl);
  if (csv && header) csv.write(batch_csv_header(reader.extra_columns()));
  if (!a.trace_dir.empty()) std::filesystem::create_directories(a.trace_dir);
  std::set<std::string> traces_written;

  const bool tty = !a.quiet && !a.no_progress && isatty(fileno(stderr));
  const auto t0 = std::chrono::steady_clock::now();
  auto last_shown = t0;
  BatchRunner runner(engine);
  runner.allow_motion_outside(a.motion_anywhere);
  runner.strict(a.strict);
  runner.precision(a.precision);
  std::size_t warned_rows = 0;  // rows whose verdict carries a plausibility warning
  runner.threads(a.threads);
  runner.keep_traces(!a.trace_dir.empty());  // only --trace-dir reads them (the lines are rendered)
  BatchSummary s;
  // Ids need not be unique (the `line` column tells rows apart), but a repeated one is usually a
  // copy-paste slip: warned about on stderr. Looked for among the first 2^20 ids (bounded memory).
  std::unordered_map<std::string, std::size_t> first_line_of_id;
  std::size_t repeated_ids = 0;
  constexpr std::size_t kMaxTrackedIds = std::size_t{1} << 20;
  std::size_t pos = 0, shown_rows = 0;  // rows of the file read so far (valid and invalid)
  constexpr std::size_t kBlockRows = 8192;
  // With more than one thread the next block is read and parsed on another core while this one is
  // assessed and written (the reader is used by one thread at a time; the outputs are the same).
  const bool pipelined = runner.thread_count() > 1;
  BatchInput block, next_block;
  bool have = reader.next(block, kBlockRows);
  std::uintmax_t bytes_read = reader.bytes_read();  // the file read up to the end of `block`
  // A block's output lines are rendered after its rows are assessed: with more than one thread
  // on another core while this thread assesses the next block (the block and its results are
  // handed over; the lines go into the outputs in block order, so the bytes are those of
  // rendering each row as it comes).
  struct Rendered {
    std::unique_ptr<BatchInput> input;  // keeps the rows the results point into
    std::vector<BatchResult> results;
  };
  auto render = [&](Rendered& b) {
    for (BatchResult& r : b.results) {
      r.extra_names = &b.input->extra_columns;
      if (csv) {
        append_batch_csv_line(csv.buffer(), r);
        csv.flush_if_full();
      }
      if (jsonl) {
        append_batch_json_line(jsonl.buffer(), r);
        jsonl.flush_if_full();
      }
    }
  };
  Rendered current, spare;
  BatchInput recycled;  // a rendered block's storage, for the reader to fill again
  bool have_next = false;
  // Declared after everything their tasks use, so they are stopped first on an exception.
  SerialWorker reading, rendering;  // the next block's read; the previous block's lines (`spare`)
  auto finish_rendering = [&] {
    rendering.wait();  // rethrows a write error
    if (spare.input) {
      recycled = std::move(*spare.input);
      spare.input.reset();
    }
  };
  while (pos < last && have) {
    if (pipelined) reading.submit([&] { have_next = reader.next(next_block, kBlockRows); });
    const std::size_t n = batch_row_count(block);
    if (pos + n <= first) {  // wholly before the requested rows
      pos += n;
    } else {
      const std::size_t b = first > pos ? first - pos : 0, e = std::min(n, last - pos);
      if (b != 0 || e != n) block = slice_batch_input(block, b, e);
      pos += n;
      current.results.clear();
      current.results.reserve(batch_row_count(block));
      s += runner.run(
        block,
        [&](const BatchResult& r) {
          current.results.push_back(r);
          if (!r.id.empty() && !a.quiet) {
            const auto seen = first_line_of_id.find(r.id);
            if (seen != first_line_of_id.end()) {
              if (++repeated_ids <= 10)
                std::cerr << (tty ? "\r\033[K" : "")
                          << batch_says("batch.repeated_id", {{"where", fmt::format("{}:{}", a.input, r.line)},
                                                       {"id", r.id},
                                                       {"first", std::to_string(seen->second)}})
                          << "\n";
            } else if (first_line_of_id.size() < kMaxTrackedIds) {
              first_line_of_id.emplace(r.id, r.line);
            }
          }
          // A verdict that rests on a plausibility warning is named on stderr too (the first 10;
          // every row's `warnings` column has them all).
          if (r.entry && !r.entry->verdict.warnings.empty() && r.status != "error") {
            if (++warned_rows <= 10 && !a.quiet)
              std::cerr << (tty ? "\r\033[K" : "")
                        << batch_says("batch.row_warning", {{"where", fmt::format("{}:{}", a.input, r.line)},
                                                     {"id", r.id.empty() ? "" : " '" + r.id + "'"},
                                                     {"status", r.status},
                                                     {"warning", translate_message(r.entry->verdict.warnings.front(),
                                                                                   message_language())}})
                        << "\n";
          }
          // Invalid rows and error rows alike are echoed, so the terminal says why, not just how many.
          if ((r.status == "invalid" || r.status == "error") && !a.quiet)
            std::cerr << (tty ? "\r\033[K" : "")
                      << batch_says(r.status == "invalid" ? "batch.invalid_row" : "batch.error_row",
                             {{"where", fmt::format("{}:{}", a.input, r.line)},
                              {"id", r.id.empty() ? "" : " '" + r.id + "'"},
                              {"message", translate_message(r.status == "invalid" ? r.message : r.entry->verdict.message,
                                                            message_language())}})
                      << "\n";
          if (r.entry && !a.trace_dir.empty()) {
            const Trace& t = r.entry->verdict.trace;
            if (traces_written.size() >= 100000) traces_written.clear();  // bounded memory: rewrites at worst
            if (!t.request_sha256.empty() && traces_written.insert(t.request_sha256).second)
              write_text_file((std::filesystem::path(a.trace_dir) / (t.request_sha256 + ".json")).string(),
                              to_json(t), {.durable = false, .track = false});
          }
        },
        [&](std::size_t done, std::size_t) {
          if (!tty) return;
          const auto now = std::chrono::steady_clock::now();
          if (now - last_shown < std::chrono::milliseconds(100)) return;
          last_shown = now;
          shown_rows = s.total() + done;
          // The file is read as it is processed: the fraction is that of its bytes.
          const double f = reader.file_size()
                               ? std::min(1.0, static_cast<double>(bytes_read) /
                                                   static_cast<double>(reader.file_size()))
                               : 1.0;
          const int w = 40, filled = static_cast<int>(f * w);
          std::cerr << fmt::format("\r[{}{}] {:3.0f}% {} rows", std::string(filled, '#'),
                                   std::string(w - filled, '.'), 100.0 * f, shown_rows)
                    << std::flush;
        });
      current.input = std::make_unique<BatchInput>(std::move(block));
      if (pipelined) {
        finish_rendering();
        std::swap(current, spare);
        rendering.submit([&] { render(spare); });
      } else {
        render(current);
        recycled = std::move(*current.input);
        current.input.reset();
      }
      block = std::move(recycled);  // (next_block is being filled; this one is filled after the swap)
    }
    if (pipelined) {
      reading.wait();  // rethrows the reader's error
      have = have_next;
    } else {
      have = reader.next(next_block, kBlockRows);
    }
    bytes_read = reader.bytes_read();
    std::swap(block, next_block);
  }
  finish_rendering();
  if (tty)
    std::cerr << fmt::format("\r[{}] 100% {} rows", std::string(40, '#'), s.total()) << std::flush;
  if (tty) std::cerr << "\n";
  csv.flush_buffer();
  jsonl.flush_buffer();
  csv.commit();
  jsonl.commit();
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (repeated_ids > 10 && !a.quiet)
    std::cerr << batch_says("batch.repeated_ids", {{"n", std::to_string(repeated_ids)}}) << "\n";
  if (warned_rows > 0 && !a.quiet)
    std::cerr << batch_says("batch.warned_rows", {{"n", std::to_string(warned_rows)}, {"rows", warned_rows == 1 ? "row" : "rows"}})
              << "\n";
  // What the verdicts' limits rest on, once per edition beside the counts (the words `check`
  // prints beside its verdict: "derived by runsafe", "not the printed curve", a car's calibration
  // label). Once per batch, not per row: the JSON lines carry it per row, the CSV stays compact.
  if (!a.quiet)
    for (const auto& [edition, title] : runner.edition_titles())
      std::cerr << batch_says("batch.edition_title",
                              {{"edition", edition},
                               {"title", verdict_edition_title(edition, title,
                                                               {4, message_language(), engine.editions().directory()})}})
                << "\n";
  if (!a.quiet)
    std::cerr << batch_says("batch.summary", {{"n", std::to_string(s.total())},
                                       {"rows", s.total() == 1 ? "row" : "rows"},
                                       {"pass", std::to_string(s.pass)},
                                       {"fail", std::to_string(s.fail)},
                                       {"na", std::to_string(s.not_applicable)},
                                       {"error", std::to_string(s.error)},
                                       {"invalid", std::to_string(s.invalid)},
                                       {"assessed", std::to_string(s.assessed)},
                                       {"requests", s.assessed == 1 ? "request" : "requests"},
                                       {"secs", fmt::format("{:.2f}", secs)},
                                       {"exit", std::to_string(s.exit_code())}})
              << "\n";
  return s.exit_code();
}

const Registrar reg_batch("batch", 90, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BatchArgs>();
  auto* c = app.add_subcommand(
      "batch", "Check many structures from a CSV (id,T_eq,ground_class,level,edition[,motion]): exit 0 "
               "all pass, 1 some fail, 2 some not applicable (none fail, no errors), 3 invalid rows or "
               "errors (none fail)");
  c->add_option("structures", args->input, "CSV file: id,T_eq,ground_class,level,edition[,motion]")->required();
  c->add_option("--out-csv", args->out_csv, "Write the verdicts as CSV to FILE ('-' = stdout; the "
                                            "default when no output is given)");
  c->add_option("--out-jsonl", args->out_jsonl, "Write the verdicts as JSON lines with trace references "
                                                "to FILE ('-' = stdout)");
  c->add_option("--trace-dir", args->trace_dir, "Also write each distinct trace to DIR/<request_sha256>.json");
  c->add_flag("--allow-motion-outside", args->motion_anywhere,
              "Let the motion column name files outside the CSV's directory (absolute paths, ../, "
              "symbolic links); by default they are refused");
  c->add_option("--rows", args->rows,
                "Only rows A..B-1 (0-based, valid and invalid rows in file order; A: or :B open-ended): "
                "a row block whose output lines are exactly those of the whole run (the CSV header only "
                "in the block starting at 0), so blocks concatenated in order equal the whole output")
      ->type_name("A:B");
  c->add_option("--threads", args->threads,
                 "Threads that compute responses (default 0: one per core); the output is the same "
                 "for any number")
      ->check(CLI::Range(0u, 1024u));
  c->add_flag("--strict", args->strict,
              "A row whose verdict rests on a plausibility warning (unit, time step, duration) is an "
              "error row, not a pass or fail");
  c->add_option("--precision", args->precision,
                "Significant digits of the CSV's response, limit, utilisation and margin (1-17; default: "
                "full precision; the JSON lines always keep it)")
      ->check(CLI::Range(1, 17));
  c->add_flag("--no-progress", args->no_progress, "No progress bar (it is shown only on a terminal)");
  c->add_flag("-q,--quiet", args->quiet, "No progress, no messages; the exit code tells");
  add_lang_option(c, args->lang,
                  "Language of its messages on stderr: en (default) or ja (the CSV and JSON lines are the same)");
  args->engine.add(c);
  c->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));  // its errors too
    exit_code = run(*args);
  });
});

}  // namespace
}  // namespace runsafe::cli
