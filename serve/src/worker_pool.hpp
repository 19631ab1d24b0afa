#pragma once
// A fixed pool of assessment workers, each with its own Engine (an Engine is not thread-safe),
// and a bounded queue in front of it: submit() refuses a job when the queue is full (the caller
// answers 503), so the number of concurrent assessments and of waiting ones is bounded.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "runsafe/engine.hpp"

namespace runsafe::serve {

/// An HTTP answer produced by a handler or a job.
struct Reply {
  int status = 200;
  std::string body;
  std::string content_type = "application/json";
  std::vector<std::pair<std::string, std::string>> headers;
};

class WorkerPool {
 public:
  using Job = std::function<Reply(Engine&)>;

  /// Builds `workers` engines from `options` (throws Error when the data cannot be loaded).
  WorkerPool(const EngineOptions& options, unsigned workers, std::size_t max_queued, std::size_t clear_every,
             std::function<void()> before_job);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Queues `job`; nullopt when the queue is full. The job owns what it needs: it may outlive the
  /// caller's wait (a timed-out request), and runs to its end on its worker.
  std::optional<std::future<Reply>> submit(Job job);

  unsigned workers() const noexcept { return static_cast<unsigned>(threads_.size()); }
  std::size_t busy() const;
  std::size_t queued() const;
  std::size_t max_queued() const noexcept { return max_queued_; }
  /// An engine for read-only catalog questions (editions, grounds), used before the workers start.
  Engine& first_engine() { return *engines_.front(); }

 private:
  void run(std::size_t worker);

  struct Task {
    Job job;
    std::promise<Reply> answer;
  };

  std::vector<std::unique_ptr<Engine>> engines_;
  std::vector<std::thread> threads_;
  std::deque<Task> queue_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::size_t max_queued_, clear_every_, busy_ = 0;
  std::function<void()> before_job_;
  bool stopping_ = false;
};

}  // namespace runsafe::serve
