// runsafe vehicle-modes: the damped modes of the multibody car linearised about its static
// equilibrium, with the creep forces of the running car (docs/vehicle-models.md §5.5).
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "engine_options.hpp"
#include "linear_modes.hpp"
#include "multibody.hpp"
#include "named_car.hpp"
#include "runsafe/error.hpp"
#include "runsafe/paths.hpp"
#include "runsafe/plugin.hpp"

namespace runsafe::cli {
namespace {

struct ModesArgs {
  std::string lang = "en";  // --lang: the language of its messages
  std::string vehicle_config = "{}";
  bool undamped = false;
  std::vector<double> response;  // frequencies [Hz] of the frequency-response table
};

int run(const ModesArgs& a) {
  require_strict_vehicle_config(a.vehicle_config);
  const auto model = call_plugin("vehicle 'multibody' (--vehicle-config)", [&] {
    return make_multibody_model(a.vehicle_config,
                                resolve_data_directory(DataKind::vehicles).path.string());
  });
  const auto modes =
      call_plugin("vehicle 'multibody'", [&] { return damped_modes(*model, !a.undamped); });
  std::cout << model->describe() << "\n"
            << (a.undamped ? "undamped linearisation (no dampers, no creep: C = 0)"
                           : "linearisation with dampers, contact damping and creep (running speed "
                             "in the creepage)")
            << " about the static equilibrium; eigenvalues of the state-space matrix\n"
            << modes_table(modes);
  if (!a.response.empty()) {
    const MbLinearisation lin = linearise(*model, !a.undamped);
    const auto h0 = frequency_response(lin, 0.0);
    std::cout
        << "\nlinear steady-state response per 1 m/s2 of lateral rail acceleration (amplitude; "
           "ratio to the static response f = 0)\n"
           "f_hz      car_body_roll_rad  x_static  car_body_lateral_m  wheelset_lateral_m\n";
    for (double f : a.response) {
      if (!(std::isfinite(f) && f >= 0.0))
        throw Error(fmt::format("--response: frequencies must be >= 0, got {}", f));
      const auto h = frequency_response(lin, f);
      std::cout << fmt::format("{:<8.4g}  {:<17.5g}  {:<8.3f}  {:<18.5g}  {:.5g}\n", f,
                               std::abs(h[2]), std::abs(h[2]) / std::abs(h0[2]), std::abs(h[0]),
                               std::abs(h[6]));
    }
  }
  return 0;
}

const Registrar reg_vehicle_modes("vehicle-modes", 47, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ModesArgs>();
  auto* c = app.add_subcommand(
      "vehicle-modes", "Damped modes of the multibody car (frequency, damping ratio, shape)");
  c->add_option("--vehicle-config", args->vehicle_config,
                "multibody parameters as JSON ({\"vehicle_file\": PATH} and/or overrides)")
      ->capture_default_str();
  c->add_flag("--undamped", args->undamped,
              "leave out every velocity-dependent force (dampers and creep): the undamped system");
  c->add_option(
       "--response", args->response,
       "also print the linear frequency response of the car body at these frequencies [Hz]")
      ->delimiter(',');
  c->footer(
      "Example:\n  runsafe vehicle-modes\n  runsafe vehicle-modes --vehicle-config "
      "'{\"bump_stop_stiffness\": 0}'");
  add_lang_option(c, args->lang, "Language of the messages: en (default) or ja");
  c->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = run(*args);
  });
});

}  // namespace
}  // namespace runsafe::cli
