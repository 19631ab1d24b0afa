#pragma once
// Subcommand registry of the runsafe CLI: each cmd_*.cpp adds itself with a static Registrar,
// so adding a command never edits main.cpp.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace runsafe::cli {

/// Adds a subcommand to `app`; the callback it installs must set `exit_code`.
using Setup = std::function<void(CLI::App& app, int& exit_code)>;

struct Command {
  std::string name;
  int order;  // position in --help
  Setup setup;
};

std::vector<Command>& registry();

struct Registrar {
  Registrar(std::string name, int order, Setup setup) {
    registry().push_back({std::move(name), order, std::move(setup)});
  }
};

}  // namespace runsafe::cli
