// Plugin guards (plugin_guard.hpp): which plugin code runs, and the process-wide hooks that turn a
// plugin's exit(), crash or hang into a named error. Everything the hooks touch is async-signal
// safe: plain pointers, atomics, texts made before they run, write(2) and _exit(2).
#include "runsafe/plugin_guard.hpp"

#include "plugin_guard_detail.hpp"
#include "runsafe/messages.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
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

// The reports, in both languages, as literal pieces and argument slots (plugin, call, signal),
// made from the message catalogue before any handler runs: a handler allocates nothing, it writes
// the pieces of g_lang's text. Index 0 English, 1 Japanese.
enum Report { kExited, kLastExited, kProgramExited, kCrashed, kTimeout, kInterrupted, kReports };
enum Signal { kSegv, kBus, kFpe, kIll, kAbrt, kOtherSignal, kSignals };
enum Slot3 : char { kPluginSlot = 1, kCallSlot = 2, kSignalSlot = 3 };  // markers in the made text
struct GuardText {
  char text[1024] = {};  // the report with the slot markers \1 \2 \3 where the arguments go
};
GuardText g_reports[2][kReports];
char g_signals[2][kSignals][128];
char g_plugin_code[2][64];
constexpr const char* kPluginWords[][2] = {{"plugin file ", "プラグインのファイル "}, {"plugin ", "プラグイン "}};
std::atomic<int> g_lang{0};
std::once_flag g_texts_made;

void copy_text(char* to, std::size_t size, const std::string& from) {
  const std::size_t n = std::min(from.size(), size - 1);
  std::memcpy(to, from.data(), n);
  to[n] = '\0';
}

void make_texts() {
  std::call_once(g_texts_made, [] {
    static constexpr const char* reports[kReports] = {"guard.exited",  "guard.last_exited", "guard.program_exited",
                                                      "guard.crashed", "guard.timeout",     "guard.interrupted"};
    static constexpr const char* signals[kSignals] = {"guard.sig.segv", "guard.sig.bus",  "guard.sig.fpe",
                                                      "guard.sig.ill",  "guard.sig.abrt", "guard.sig.other"};
    const MessageArgs slots = {{"plugin", std::string(1, kPluginSlot)},
                               {"call", std::string(1, kCallSlot)},
                               {"signal", std::string(1, kSignalSlot)}};
    for (int l = 0; l < 2; ++l) {
      const Language lang = l ? Language::ja : Language::en;
      const std::string error = l ? "runsafe: エラー: " : "runsafe: error: ";
      for (int r = 0; r < kReports; ++r)
        copy_text(g_reports[l][r].text, sizeof g_reports[l][r].text,
                  (r == kInterrupted ? std::string("\nrunsafe: ") : error) + message_text(reports[r], slots, lang) +
                      "\n");
      for (int i = 0; i < kSignals; ++i) copy_text(g_signals[l][i], sizeof g_signals[l][i], message_text(signals[i], {}, lang));
      copy_text(g_plugin_code[l], sizeof g_plugin_code[l], message_text("guard.plugin_code", {}, lang));
    }
  });
}

// Writes report `r` in the current language with its arguments (async-signal safe).
void write_report(Report r, const char* plugin, const char* call, int sig) noexcept {
  const int l = g_lang.load();
  for (const char* p = g_reports[l][r].text; *p; ++p) {
    const char* run = p;
    while (*p && *p != kPluginSlot && *p != kCallSlot && *p != kSignalSlot) ++p;
    if (p > run) {
      // A literal run: write it whole (put() writes a NUL-terminated string, so in pieces).
      std::size_t n = static_cast<std::size_t>(p - run);
      while (n > 0) {
        const ssize_t w = ::write(STDERR_FILENO, run, n);
        if (w <= 0) break;
        run += w;
        n -= static_cast<std::size_t>(w);
      }
    }
    if (!*p) break;
    if (*p == kPluginSlot) {
      // "plugin 'x' (file)", "plugin file 'f'" (plugin.cpp): the words before the name in the
      // report's language.
      const char* name = plugin ? plugin : "?";
      for (const auto& w : kPluginWords)
        if (std::strncmp(name, w[0], std::strlen(w[0])) == 0) {
          put(w[l]);
          name += std::strlen(w[0]);
          break;
        }
      put(name);
    } else if (*p == kCallSlot) {
      put(call ? call : g_plugin_code[l]);
    } else {
      put(g_signals[l][sig]);
    }
  }
}

// The report, then _exit with the guards' exit code.
[[noreturn]] void report_and_exit(Report r, const char* plugin, const char* call, int sig = kOtherSignal) noexcept {
  write_report(r, plugin, call, sig);
  ::_exit(g_exit_code.load());
}

void on_premature_exit() {
  if (g_complete.load()) return;
  const char* plugin = t_plugin ? t_plugin : g_last_plugin.load();
  const char* call = t_plugin ? t_call : g_last_call.load();
  if (plugin) report_and_exit(t_plugin ? kExited : kLastExited, plugin, call);
  report_and_exit(kProgramExited, nullptr, nullptr);
}

int signal_index(int sig) {
  switch (sig) {
    case SIGSEGV: return kSegv;
    case SIGBUS: return kBus;
    case SIGFPE: return kFpe;
    case SIGILL: return kIll;
    case SIGABRT: return kAbrt;
    default: return kOtherSignal;
  }
}

void on_fatal_signal(int sig) {
  if (t_plugin) report_and_exit(kCrashed, t_plugin, t_call, signal_index(sig));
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
  if (plugin) write_report(kInterrupted, plugin, call, kOtherSignal);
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
        report_and_exit(kTimeout, g_slots[i].plugin.load(), g_slots[i].call.load());  // names no CLI option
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
  make_texts();  // before any handler can run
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

void set_plugin_guard_language(Language lang) {
  make_texts();
  g_lang.store(lang == Language::ja ? 1 : 0);
}

void mark_process_complete() noexcept { g_complete.store(true); }

}  // namespace runsafe
