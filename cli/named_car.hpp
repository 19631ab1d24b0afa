#pragma once
// The car a multibody --vehicle-config names by its "vehicle_file" (runsafe vehicle-curve and
// runsafe derive name it in the editions they write).
#include <string>

namespace runsafe::cli {

/// A vehicle file's path (as given), id and title; all empty when the config names no file.
struct NamedCar {
  std::string file, id, title;
};
/// Reads the vehicle file `vehicle_config` names (a JSON object; not an object or no
/// "vehicle_file": an empty NamedCar). Throws Error if the file cannot be read.
NamedCar named_car(const std::string& vehicle_config);
/// Reads --vehicle-config with the strict JSON reader before any model sees it: a repeated key
/// (`{"h_g": 1.7, "h_g": 1.0}`, which nlohmann would read as its last value) is an input error
/// naming the key and both positions (issue 23 item 4). Throws InputError.
void require_strict_vehicle_config(const std::string& vehicle_config);

}  // namespace runsafe::cli
