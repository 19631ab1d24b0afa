// A value computed at most once, its failure remembered: the lazy catalogs' "read every file"
// (editions, ground classes). Not thread-safe by itself: the catalog holds its lock around it.
#pragma once
#include <exception>
#include <utility>

namespace runsafe::detail {

template <class T>
class ReadOnce {
 public:
  /// The value: `read()` on the first call; a failure is rethrown, the same error each time.
  template <class Read>
  const T& get(Read&& read) {
    if (failed_) std::rethrow_exception(failed_);
    if (!done_) {
      try {
        value_ = std::forward<Read>(read)();
      } catch (...) {
        failed_ = std::current_exception();
        throw;
      }
      done_ = true;
    }
    return value_;
  }
  /// True once `get` has been called (whether it succeeded or failed).
  bool attempted() const { return done_ || failed_; }

 private:
  T value_{};
  bool done_ = false;
  std::exception_ptr failed_;
};

}  // namespace runsafe::detail
