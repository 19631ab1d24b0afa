#include "worker_pool.hpp"

namespace runsafe::serve {

WorkerPool::WorkerPool(const EngineOptions& options, unsigned workers, std::size_t max_queued,
                       std::size_t clear_every, std::function<void()> before_job)
    : max_queued_(max_queued), clear_every_(clear_every), before_job_(std::move(before_job)) {
  if (workers == 0) workers = 1;
  for (unsigned i = 0; i < workers; ++i) engines_.push_back(std::make_unique<Engine>(options));
  for (unsigned i = 0; i < workers; ++i) threads_.emplace_back([this, i] { run(i); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  for (auto& t : threads_) t.join();
}

std::optional<std::future<Reply>> WorkerPool::submit(Job job) {
  Task task{std::move(job), {}};
  std::future<Reply> f = task.answer.get_future();
  {
    std::lock_guard lock(mutex_);
    if (stopping_ || queue_.size() >= max_queued_ + (threads_.size() - busy_)) return std::nullopt;
    queue_.push_back(std::move(task));
  }
  cv_.notify_one();
  return f;
}

std::size_t WorkerPool::busy() const {
  std::lock_guard lock(mutex_);
  return busy_;
}

std::size_t WorkerPool::queued() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

void WorkerPool::run(std::size_t worker) {
  Engine& engine = *engines_[worker];
  std::size_t jobs = 0;
  for (;;) {
    Task task;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, nothing left
      task = std::move(queue_.front());
      queue_.pop_front();
      ++busy_;
    }
    if (before_job_) before_job_();
    Reply reply;
    std::exception_ptr failed;
    try {
      reply = task.job(engine);
    } catch (...) {
      failed = std::current_exception();  // goes to the future
    }
    // The worker is free before its answer is delivered: a client that sends its next request
    // as soon as it has the answer must find the capacity it just released (not a 503).
    {
      std::lock_guard lock(mutex_);
      --busy_;
    }
    if (failed) task.answer.set_exception(failed);
    else task.answer.set_value(std::move(reply));
    // The response cache grows with every new T_eq: bounded by dropping it now and then. A job
    // that arrives meanwhile waits in the queue for this worker.
    if (clear_every_ > 0 && ++jobs % clear_every_ == 0) engine.clear_cache();
  }
}

}  // namespace runsafe::serve
