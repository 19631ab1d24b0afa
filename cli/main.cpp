// runsafe: command-line front end of the running-safety engine.
#include <algorithm>
#include <fmt/format.h>
#include <iostream>

#include "commands.hpp"
#include "engine_options.hpp"
#include "runsafe/error.hpp"
#include "runsafe/version.hpp"

namespace runsafe::cli {
std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}
}  // namespace runsafe::cli

int main(int argc, char** argv) {
  using namespace runsafe::cli;
  CLI::App app{"runsafe — running safety of railway vehicles on structures during earthquakes\n"
               "(SI-based check of RTRI's Displacement Limits standard; see docs/)"};
  app.set_version_flag("--version", std::string("runsafe ") + runsafe::kEngineVersion);
  app.require_subcommand(1);
  int exit_code = 0;
  auto& cmds = registry();
  std::sort(cmds.begin(), cmds.end(), [](const Command& a, const Command& b) { return a.order < b.order; });
  for (auto& c : cmds) c.setup(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 64;  // usage errors: 64 (EX_USAGE), distinct from verdict codes
  } catch (const runsafe::Error& e) {
    std::cerr << error_line(e.what());
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "runsafe: internal error: " << e.what() << "\n";
    return 4;
  }
  return exit_code;
}
