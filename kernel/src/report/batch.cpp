// Batch checks: rows → verdicts, equal requests assessed once, outputs rendered once per distinct
// verdict so that large batches are limited by I/O rather than by formatting. The CSV reader that
// makes the rows is batch_csv.cpp, the output lines batch_lines.cpp.
#include "runsafe/batch.hpp"
#include "batch_lines.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <unordered_set>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <iterator>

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
          if (const Trace& t = bv->verdict.trace; !t.edition_title.empty() &&
              std::none_of(edition_titles_.begin(), edition_titles_.end(),
                           [&](const auto& e) { return e.first == t.request.edition; }))
            edition_titles_.emplace_back(t.request.edition, t.edition_title);
          bv->verdict.message = relative_to_data_dirs(bv->verdict.message);
          ++s.assessed;
          render_batch_verdict(*bv, row, precision_);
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

}  // namespace runsafe
