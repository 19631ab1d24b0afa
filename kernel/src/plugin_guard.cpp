// Plugin guards (plugin_guard.hpp): which plugin code runs, and the process-wide hooks that turn a
// plugin's exit(), crash or hang into a named error. Everything the hooks touch is async-signal
// safe: plain pointers, atomics, write(2) and _exit(2).
#include "runsafe/plugin_guard.hpp"

#include "plugin_guard_detail.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

namespace runsafe {
namespace {

thread_local const char* t_plugin = nullptr;
thread_local const char* t_call = nullptr;

// The most recent plugin call of any thread (for an exit() whose thread is not in plugin code,
// e.g. a plugin thread of its own).
std::atomic<const char*> g_last_plugin{nullptr};
std::atomic<const char*> g_last_call{nullptr};

std::atomic<bool> g_installed{false};
std::atomic<bool> g_complete{false};
std::atomic<int> g_exit_code{4};

// Watchdog slots: one per thread that ever ran plugin code (start time 0: not in plugin code).
constexpr int kSlots = 256;
struct Slot {
  std::atomic<std::int64_t> start_ns{0};
  std::atomic<const char*> plugin{nullptr};
  std::atomic<const char*> call{nullptr};
};
Slot g_slots[kSlots];
std::atomic<int> g_next_slot{0};
thread_local int t_slot = -1;
std::atomic<std::int64_t> g_timeout_ns{0};

// SIGINT/SIGTERM/SIGHUP taken by the guards, and the output writer's cleanup to run first.
std::atomic<bool> g_owns_interrupts{false};
std::atomic<void (*)(int)> g_interrupt_cleanup{nullptr};

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

void put(const char* s) noexcept {
  if (!s) return;
  std::size_t n = std::strlen(s);
  while (n > 0) {
    const ssize_t w = ::write(STDERR_FILENO, s, n);
    if (w <= 0) return;
    s += w;
    n -= static_cast<std::size_t>(w);
  }
}

// "runsafe: error: <plugin> <what> in <call>(); no result was produced\n", then _exit.
[[noreturn]] void report_and_exit(const char* plugin, const char* what, const char* call,
                                  const char* extra = nullptr) noexcept {
  put("runsafe: error: ");
  put(plugin ? plugin : "the program");
  put(" ");
  put(what);
  if (call) {
    put(" in ");
    put(call);
    put("()");
  }
  if (extra) put(extra);
  put("; no result was produced (plugins are trusted code: docs/plugins.md)\n");
  ::_exit(g_exit_code.load());
}

void on_premature_exit() {
  if (g_complete.load()) return;
  const char* plugin = t_plugin ? t_plugin : g_last_plugin.load();
  const char* call = t_plugin ? t_call : g_last_call.load();
  if (plugin)
    report_and_exit(plugin, t_plugin ? "ended the process (exit() called)" :
                                       "was the last plugin code to run when the process ended early (exit() called)",
                    call);
  report_and_exit(nullptr, "ended before the command finished (exit() called)", nullptr);
}

const char* signal_name(int sig) {
  switch (sig) {
    case SIGSEGV: return " (signal SIGSEGV, invalid memory access)";
    case SIGBUS: return " (signal SIGBUS)";
    case SIGFPE: return " (signal SIGFPE)";
    case SIGILL: return " (signal SIGILL)";
    case SIGABRT: return " (signal SIGABRT, abort())";
    default: return " (fatal signal)";
  }
}

void on_fatal_signal(int sig) {
  if (t_plugin) report_and_exit(t_plugin, "crashed", t_call, signal_name(sig));
  // Not plugin code: the default action (SA_RESETHAND restored it), so crashes look as before.
  ::raise(sig);
}

// A signal that ends the process (Ctrl-C, a supervisor's timeout): remove the temporary output
// files, name the plugin code running now (the report of a hang without --plugin-timeout), then
// end by the signal as before.
void on_interrupt(int sig) {
  if (auto* cleanup = g_interrupt_cleanup.load()) cleanup(sig);
  const char* plugin = t_plugin;
  const char* call = t_call;
  if (!plugin) {  // another thread may be the one in plugin code
    const int n = std::min(g_next_slot.load(), kSlots);
    for (int i = 0; i < n && !plugin; ++i)
      if (g_slots[i].start_ns.load() != 0) {
        plugin = g_slots[i].plugin.load();
        call = g_slots[i].call.load();
      }
  }
  if (plugin) {
    put("\nrunsafe: interrupted while ");
    put(plugin);
    put(" was running ");
    put(call ? call : "plugin code");
    put("(); no result was produced\n");
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void watchdog() {
  for (;;) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const std::int64_t limit = g_timeout_ns.load();
    if (limit <= 0) continue;
    const std::int64_t now = now_ns();
    const int n = std::min(g_next_slot.load(), kSlots);
    for (int i = 0; i < n; ++i) {
      const std::int64_t start = g_slots[i].start_ns.load();
      if (start != 0 && now - start > limit)
        report_and_exit(g_slots[i].plugin.load(), "did not return", g_slots[i].call.load(),
                        " within the plugin timeout set for this run");  // kernel text names no CLI option
    }
  }
}

}  // namespace

PluginCallScope::PluginCallScope(const char* plugin, const char* call) noexcept
    : previous_plugin_(t_plugin), previous_call_(t_call) {
  t_plugin = plugin;
  t_call = call;
  g_last_plugin.store(plugin, std::memory_order_relaxed);
  g_last_call.store(call, std::memory_order_relaxed);
  // Every outermost plugin call takes the thread's slot: the watchdog (with a timeout) and the
  // interrupt report read them. start 0 means "not in plugin code".
  if (previous_plugin_ == nullptr) {
    if (t_slot < 0) t_slot = g_next_slot.fetch_add(1);
    if (t_slot < kSlots) {
      g_slots[t_slot].start_ns.store(0);
      g_slots[t_slot].plugin.store(plugin);
      g_slots[t_slot].call.store(call);
      g_slots[t_slot].start_ns.store(std::max<std::int64_t>(now_ns(), 1));
    }
  }
}

PluginCallScope::~PluginCallScope() {
  t_plugin = previous_plugin_;
  t_call = previous_call_;
  if (previous_plugin_ == nullptr && t_slot >= 0 && t_slot < kSlots) g_slots[t_slot].start_ns.store(0);
}

const char* active_plugin() noexcept { return t_plugin; }
const char* active_plugin_call() noexcept { return t_call; }

void install_process_guards(int exit_code) {
  g_exit_code.store(exit_code);
  if (g_installed.exchange(true)) return;
  std::atexit(on_premature_exit);
  std::at_quick_exit(on_premature_exit);
  // An alternate stack, so that a stack overflow in plugin code reaches the handler.
  static char alt_stack[64 * 1024];
  stack_t ss{};
  ss.ss_sp = alt_stack;
  ss.ss_size = sizeof alt_stack;
  ::sigaltstack(&ss, nullptr);
  struct sigaction sa {};
  sa.sa_handler = on_fatal_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND | SA_ONSTACK;
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) ::sigaction(sig, &sa, nullptr);
  // Interrupts: only where the default action is in place (an ignored SIGHUP under nohup stays).
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
    struct sigaction ia {};
    ia.sa_handler = on_interrupt;
    sigemptyset(&ia.sa_mask);
    ia.sa_flags = SA_ONSTACK;
    if (::sigaction(sig, &ia, nullptr) == 0) g_owns_interrupts.store(true);
  }
}

namespace detail {
bool chain_interrupt_cleanup(void (*cleanup)(int)) noexcept {
  if (!g_owns_interrupts.load()) return false;
  g_interrupt_cleanup.store(cleanup);
  return true;
}
}  // namespace detail

void set_plugin_call_timeout(double seconds) {
  const auto ns = seconds > 0 ? static_cast<std::int64_t>(seconds * 1e9) : 0;
  g_timeout_ns.store(ns);
  static std::once_flag started;
  if (ns > 0) std::call_once(started, [] { std::thread(watchdog).detach(); });
}

void mark_process_complete() noexcept { g_complete.store(true); }

}  // namespace runsafe
