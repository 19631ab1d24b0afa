// runsafe: command-line front end of the running-safety engine.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <cstdlib>
#include <fmt/format.h>
#include <iostream>
#include <optional>
#include <openssl/crypto.h>

#include "commands.hpp"
#include "engine_options.hpp"
#include "suggest.hpp"
#include "runsafe/builtin_plugins.hpp"
#include "runsafe/error.hpp"
#include "runsafe/plugin_guard.hpp"
#include "runsafe/response_cache.hpp"
#include "runsafe/version.hpp"

namespace runsafe::cli {
std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}
std::function<int()>& deferred_command() {
  static std::function<int()> work;
  return work;
}
}  // namespace runsafe::cli

namespace {
int run(int argc, char** argv);
}  // namespace

int main(int argc, char** argv) {
  // OpenSSL serves runsafe only as SHA-256 (no TLS in this process): the system's openssl.cnf,
  // which only chooses providers and TLS settings, is not read. Reading it would initialise libssl
  // on the first hash, about 1 ms of a cold `check` (issue 13); the digests are the same.
  OPENSSL_init_crypto(OPENSSL_INIT_NO_LOAD_CONFIG, nullptr);
  // The kernel links no plugin: the CLI brings the built-ins (LLVM's InitializeAllTargets()).
  runsafe::initialize_builtin_plugins();
  // A plugin that calls exit(), crashes or hangs ends the command with exit 4 naming it, never
  // with a pass or exit 0 (runsafe/plugin_guard.hpp, docs/plugins.md).
  runsafe::install_process_guards(4);
  // Response curves are kept between runs (runsafe/response_cache.hpp); --no-cache turns it off.
  runsafe::set_response_cache_enabled(true);
  const int rc = run(argc, argv);
  runsafe::mark_process_complete();
  // Every output is committed and every message written: end here with the verdict's code. A
  // plugin may have deferred an _exit(0) to the process's exit (atexit), which would turn a
  // printed FAIL into exit 0 (issue 23, N11); _Exit runs no such handler. Under the sanitizers
  // the normal return is kept (LeakSanitizer reports at exit).
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
#if defined(__SANITIZE_ADDRESS__)
  return rc;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return rc;
#endif
#endif
  std::_Exit(rc);
}

namespace {
// An error out of a command: its line on stderr and its exit code (3 input, 4 internal).
int command_error(const std::exception& e) {
  if (dynamic_cast<const runsafe::Error*>(&e)) {
    std::cerr << runsafe::cli::error_line(e.what());
    return 3;
  }
  std::cerr << "runsafe: internal error: " << e.what() << "\n";
  return 4;
}

// Builds the option tree, parses the command line and runs the command's callback; the tree is gone
// when it returns (deferred_command, commands.hpp). The exit code, or nothing when a deferred
// command is left to run.
std::optional<int> parse_and_dispatch(int argc, char** argv) {
  using namespace runsafe::cli;
  int exit_code = 0;
  CLI::App app{"runsafe — running safety of railway vehicles on structures during earthquakes\n"
               "(SI-based check of RTRI's Displacement Limits standard; see docs/)"};
  app.name("runsafe");
  app.set_version_flag("--version", std::string("runsafe ") + runsafe::kEngineVersion);
  app.add_flag("--verbose", verbose_paths(),
               "Show absolute paths in messages and listings (default: relative to the current directory, "
               "or <data>/… for runsafe's data directory; `runsafe paths` shows it)");
  app.require_subcommand(1);
  auto& cmds = registry();
  std::sort(cmds.begin(), cmds.end(), [](const Command& a, const Command& b) { return a.order < b.order; });
  for (auto& c : cmds) c.setup(app, exit_code);
  // --verbose (and a parent's options) may also follow the command: `runsafe check ... --verbose`.
  std::function<void(CLI::App*)> fall = [&](CLI::App* a) {
    for (CLI::App* s : a->get_subcommands([](CLI::App*) { return true; })) {
      s->fallthrough();
      fall(s);
    }
  };
  fall(&app);
  if (argc <= 1) {  // `runsafe` alone: what it can do, not a usage error
    std::cout << app.help();
    return 0;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() != 0) {
      // An unknown command or option: say which, and the nearest registered names.
      if (const auto why = diagnose_unknown(app, std::vector<std::string>(argv + 1, argv + argc))) {
        std::cerr << *why;
        return 64;
      }
    }
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 64;  // usage errors: 64 (EX_USAGE), distinct from verdict codes
  } catch (const std::exception& e) {
    return command_error(e);
  }
  if (runsafe::cli::deferred_command()) return std::nullopt;
  return exit_code;
}

int run(int argc, char** argv) {
  if (const auto rc = parse_and_dispatch(argc, argv)) return *rc;
  if (const auto& work = runsafe::cli::deferred_command()) {
    try {
      return work();
    } catch (const std::exception& e) {
      return command_error(e);
    }
  }
  return 0;
}
}  // namespace
