#pragma once
// What the C API's source files share (capi/src/): the handles, their registry of live handles,
// the thread's last error and the checks of arguments. Internal: not installed.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>
#include <new>
#include <string>
#include <unordered_map>

#ifndef RUNSAFE_C_BUILDING
#error "define RUNSAFE_C_BUILDING and include runsafe.h first (it exports the API)"
#endif
#include "runsafe.h"
#include "runsafe/engine.hpp"
#include "runsafe/error.hpp"

// Every handle starts with a tag and a generation number, and lives in a registry of live handles
// (pointer → generation): a handle is looked up there before it is dereferenced, so a freed,
// foreign or garbage pointer is refused instead of read (issue 23, N12).
inline constexpr std::uint64_t kEngineTag = 0x52534e47494e4531ULL;  // "RSNGINE1"
inline constexpr std::uint64_t kResultTag = 0x52535245534c5431ULL;  // "RSRESLT1"
inline constexpr std::uint64_t kComparisonTag = 0x5253434f4d505231ULL;  // "RSCOMPR1"
inline constexpr std::uint64_t kDeadTag = 0xdeadde5752554e53ULL;

struct runsafe_engine {
  std::uint64_t tag = kEngineTag;
  std::uint64_t generation = 0;
  std::mutex lock;  // runsafe::Engine is not safe for concurrent assess(): calls on one handle queue
  std::unique_ptr<runsafe::Engine> engine;
  bool strict = false;  // runsafe_engine_options.strict
};

struct runsafe_result {
  std::uint64_t tag = kResultTag;
  std::uint64_t generation = 0;
  runsafe::Verdict verdict;
  std::string json;  // to_json(trace), built once so the pointer handed out stays valid
  runsafe_data_status limit_status = RUNSAFE_DATA_NONE;
  runsafe_data_status spectrum_status = RUNSAFE_DATA_NONE;
};

namespace runsafe_capi {

struct Registry {
  std::mutex lock;
  std::unordered_map<const void*, std::uint64_t> live;  // handle → its generation
  std::uint64_t next = 1;
};
inline Registry& registry() {
  static Registry* r = new Registry;  // never destroyed: handles may be freed during exit
  return *r;
}
template <class H>
inline void register_handle(H* h) {
  Registry& r = registry();
  const std::lock_guard<std::mutex> g(r.lock);
  h->generation = r.next++;
  r.live[h] = h->generation;
}
// True when `h` is a live handle of its kind (looked up before it is read).
template <class H>
inline bool live_handle(const H* h, std::uint64_t tag) noexcept {
  if (h == nullptr) return false;
  Registry& r = registry();
  const std::lock_guard<std::mutex> g(r.lock);
  const auto it = r.live.find(h);
  return it != r.live.end() && h->tag == tag && h->generation == it->second;
}
// Removes `h` from the registry; false when it was not live (double free, foreign pointer).
template <class H>
inline bool unregister_handle(H* h, std::uint64_t tag) noexcept {
  Registry& r = registry();
  const std::lock_guard<std::mutex> g(r.lock);
  const auto it = r.live.find(h);
  if (it == r.live.end() || h->tag != tag || h->generation != it->second) return false;
  r.live.erase(it);
  h->tag = kDeadTag;
  return true;
}

/// Longest string argument accepted (ids, names, units, paths): longer is a caller's slip and
/// would be echoed whole into messages and traces.
inline constexpr std::size_t kMaxStringArg = 4096;

inline thread_local std::string t_last_error;
// Used when even the message cannot be stored (out of memory while reporting).
inline thread_local const char* t_fallback = nullptr;

inline void clear_error() noexcept {
  t_last_error.clear();
  t_fallback = nullptr;
}

inline runsafe_status fail(runsafe_status code, const char* where, const std::string& what) noexcept {
  try {
    t_last_error.assign(where).append(": ").append(what);
    t_fallback = nullptr;
  } catch (...) {
    t_fallback = "runsafe: out of memory while reporting an error";
  }
  return code;
}

/// Runs `body` (returning a runsafe_status) with every exception turned into a status code:
/// runsafe::Error becomes `kernel_code` (what a kernel error means depends on the call).
template <class Body>
inline runsafe_status guarded(const char* where, runsafe_status kernel_code, Body&& body) noexcept {
  try {
    const runsafe_status s = body();
    if (s == RUNSAFE_OK) clear_error();
    return s;
  } catch (const std::bad_alloc&) {
    return fail(RUNSAFE_E_NO_MEMORY, where, "out of memory");
  } catch (const runsafe::Error& e) {
    return fail(kernel_code, where, e.what());
  } catch (const std::exception& e) {
    return fail(RUNSAFE_E_INTERNAL, where, std::string("internal error: ") + e.what());
  } catch (...) {
    return fail(RUNSAFE_E_INTERNAL, where, "internal error: unknown exception");
  }
}

inline std::string number_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The CLI's rule for --teq (cli/engine_options.hpp, parse_period_option): finite and > 0, else an
// input error before the engine; an impossible period never reaches a trace.
inline bool valid_period(double teq) { return std::isfinite(teq) && teq > 0.0; }

inline std::string str_or_empty(const char* s) { return s == nullptr ? std::string() : std::string(s); }

// A string argument: at most kMaxStringArg bytes (strnlen: an unterminated buffer is not read
// past the cap); its name in the message, never its content. Returns RUNSAFE_OK or the failure.
inline runsafe_status check_string(const char* where, const char* name, const char* s) {
  if (s == nullptr) return RUNSAFE_OK;
  if (::strnlen(s, kMaxStringArg + 1) > kMaxStringArg)
    return fail(RUNSAFE_E_INVALID, where,
                std::string(name) + " is longer than " + std::to_string(kMaxStringArg) + " bytes");
  return RUNSAFE_OK;
}

}  // namespace runsafe_capi
