#pragma once
// Subcommand registry of the runsafe CLI: each cmd_*.cpp adds itself with a static Registrar,
// so adding a command never edits main.cpp.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace runsafe::cli {

/// Adds a subcommand to `app`; the callback it installs must set `exit_code` (or hand its work to
/// deferred_command()).
using Setup = std::function<void(CLI::App& app, int& exit_code)>;

struct Command {
  std::string name;
  int order;  // position in --help
  Setup setup;
};

std::vector<Command>& registry();

/// The work of a command that runs once the parser is gone: a callback that needs nothing of the
/// option tree after parsing may set this (capturing its own arguments) instead of running, and
/// main.cpp destroys the tree first and then calls it, with the same error handling as a callback.
/// Why: the tree of every subcommand's options is a third of the heap of a cold `check`; freed, its
/// pages serve the check's allocations instead of fresh pages (a fresh page costs ~10 µs on the
/// machines measured, docs/performance.md). Returns the command's exit code.
std::function<int()>& deferred_command();

struct Registrar {
  Registrar(std::string name, int order, Setup setup) {
    registry().push_back({std::move(name), order, std::move(setup)});
  }
};

}  // namespace runsafe::cli
