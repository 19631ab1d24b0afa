#pragma once
// The car a multibody --vehicle-config names by its "vehicle_file" (runsafe vehicle-curve and
// runsafe derive name it in the editions they write).
#include <filesystem>
#include <string>

#include "runsafe/derive.hpp"

namespace runsafe::cli {

/// A vehicle file's path (as given), id and title; all empty when the config names no file.
struct NamedCar {
  std::string file, id, title;
  /// The file the model reads when the config names neither a file nor inline YAML (the vehicles
  /// directory's kDefaultVehicleFile); empty otherwise. Only the edition's basis.vehicle_file
  /// names it: the edition's vehicle text stays the model's.
  std::string default_file;
};
/// Reads the vehicle file `vehicle_config` names (a JSON object; not an object or no
/// "vehicle_file": an empty NamedCar). Throws Error if the file cannot be read.
NamedCar named_car(const std::string& vehicle_config);
/// The basis.vehicle_file of an edition written to `edition_out` with `car`: its named file (a file
/// outside the edition's data root throws, edition_vehicle_file()), else the default file when it
/// lies below that root (an edition written elsewhere cannot name it and names none), else empty.
EditionVehicleFile car_in_edition(const NamedCar& car, const std::filesystem::path& edition_out);
/// Reads --vehicle-config with the strict JSON reader before any model sees it: a repeated key
/// (`{"h_g": 1.7, "h_g": 1.0}`, which nlohmann would read as its last value) is an input error
/// naming the key and both positions (issue 23 item 4). Throws InputError.
void require_strict_vehicle_config(const std::string& vehicle_config);

}  // namespace runsafe::cli
