// Embedding runsafe: assess one structure with the installed engine (docs/embedding.md).
#include <iostream>
#include <string>

#include <runsafe/builtin_plugins.hpp>
#include <runsafe/demo.hpp>
#include <runsafe/engine.hpp>
#include <runsafe/summary.hpp>

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "modules";
  if (mode != "modules" && mode != "builtin") {
    std::cerr << "usage: runsafe_consumer [modules|builtin]\n";
    return 64;
  }
  runsafe::initialize_builtin_plugins();  // the kernel links no plugin: built-ins are opt-in
  runsafe::EngineOptions options;
  options.provisions_dir = std::string(RUNSAFE_DATA_DIR) + "/provisions";
  options.ground_dir = std::string(RUNSAFE_DATA_DIR) + "/ground_classes";
  options.plugin_dirs = {RUNSAFE_PLUGIN_DIR};
  options.plugin_sources = mode == "builtin" ? runsafe::PluginSources::builtin_only
                                             : runsafe::PluginSources::dynamic_only;
  runsafe::Engine engine(options);

  runsafe::AssessmentRequest request;  // default edition (provisions/defaults.yaml)
  request.teq_s = 0.8;                 // equivalent natural period of the structure [s]
  request.motion = runsafe::demo_motion();  // or: .ground_class = "G3", .level = "L1"
  const runsafe::Verdict v = engine.assess(request);

  // Show the verdict as the CLI does: its headline says when it is only indicative (never a bare
  // "pass"), the numbers at display precision (the trace keeps them in full).
  std::cout << "edition " << v.trace.request.edition << " via plugin " << v.trace.plugin.name << " "
            << v.trace.plugin.version << (v.trace.plugin.builtin ? " (built-in)" : " (module)")
            << "\nresponse " << runsafe::display_number(v.response) << " " << v.unit << ", limit "
            << runsafe::display_number(v.limit) << " " << v.unit << ", utilisation "
            << runsafe::display_number(v.utilisation, 3) << "\nverdict " << runsafe::verdict_headline(v.trace)
            << "\n        " << runsafe::verdict_comparison(v.trace) << "\n";
  if (mode != "builtin" && v.trace.plugin.builtin) return 4;  // must have used the module
  if (mode == "builtin" && !v.trace.plugin.builtin) return 4;  // must have used the built-in
  return runsafe::exit_code(v.status) <= 1 ? 0 : 1;            // 0 only for a decided verdict
}
