#pragma once
/// \file plugin_guard.hpp  Plugin guards: the host records which plugin code runs (every call
/// through a plugin's trampolines, every dlopen), so that a plugin that ends the process, crashes
/// or hangs is reported by name and can never look like a result. Plugins are trusted code
/// (docs/security.md): the guards turn misbehaviour into a clear error, they are no sandbox.
///
/// A program opts in to the process-wide part (the runsafe CLI does, in main):
///   install_process_guards(4);      // exit()/quick_exit() before the end, fatal signals → exit 4
///   set_plugin_call_timeout(30.0);  // a plugin call running longer → exit 4 (0: no limit)
///   ... run the command ...
///   mark_process_complete();        // from here on exit() is the program's own
/// Each report is one line on stderr: "runsafe: error: plugin 'x' (file) <what> in <call>(); no
/// result was produced".
namespace runsafe {

enum class Language;  // runsafe/summary.hpp

/// Marks the calling thread as running plugin code for its lifetime. `plugin` (e.g.
/// "plugin 'si-envelope' (/path/runsafe_provision_si_envelope.so)") and `call` ("limit") must
/// outlive the scope. Cheap: a few thread-local and atomic stores and a clock read.
class PluginCallScope {
 public:
  PluginCallScope(const char* plugin, const char* call) noexcept;
  ~PluginCallScope();
  PluginCallScope(const PluginCallScope&) = delete;
  PluginCallScope& operator=(const PluginCallScope&) = delete;

 private:
  const char* previous_plugin_;
  const char* previous_call_;
};

/// The plugin whose code the calling thread runs now, or nullptr.
const char* active_plugin() noexcept;
/// The call it is in ("limit", "dlopen", ...), or nullptr.
const char* active_plugin_call() noexcept;

/// Installs, once per process: an atexit and at_quick_exit hook that turns an exit before
/// mark_process_complete() into exit code `exit_code` with a message naming the active (or last)
/// plugin; and handlers for SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT that, while plugin code
/// runs on the faulting thread, print the plugin and the signal and _exit(exit_code) (outside
/// plugin code the signal keeps its default action). An alternate signal stack is set for the
/// calling thread so a stack overflow is reported too. SIGINT, SIGTERM and SIGHUP (where they
/// have their default action) get a handler that removes the output writer's temporary files,
/// names the plugin code running at that moment, if any ("interrupted while plugin 'x' (file)
/// was running limit()": the report of a hang without a timeout), and ends the process by the
/// signal as before.
void install_process_guards(int exit_code);
/// Limits every plugin call to `seconds` (0: no limit): a watchdog thread prints the plugin, the
/// call and the limit and _exits with the guards' exit code. Needs install_process_guards first.
void set_plugin_call_timeout(double seconds);
/// The language of the guards' reports (English until set). The reports of both languages are
/// made from the message catalogue (`guard.*`, runsafe/messages.hpp) at the first call, before a
/// handler can run; the handlers only choose one (an atomic) and write(2) it. Call it before the
/// command runs plugin code (the CLI does with a command's `--lang`).
void set_plugin_guard_language(Language lang);
/// The program is ending normally: exit() is no longer premature.
void mark_process_complete() noexcept;

}  // namespace runsafe
