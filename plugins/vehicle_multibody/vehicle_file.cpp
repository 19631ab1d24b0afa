// Vehicle data files (vehicles/*.yaml, schema runsafe-vehicle/1) and the plugin's config parser.
#include <fmt/format.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "../common/strict_yaml.hpp"
#include "multibody.hpp"
#include "parameter_ranges.hpp"

namespace runsafe {
namespace {

double* field(MultibodyParameters& p, const std::string& k) {
  static const std::map<std::string, double MultibodyParameters::*> m = {
      {"car_body_mass", &MultibodyParameters::car_body_mass},
      {"car_body_roll_inertia", &MultibodyParameters::car_body_roll_inertia},
      {"car_body_cg_height", &MultibodyParameters::car_body_cg_height},
      {"bogie_mass", &MultibodyParameters::bogie_mass},
      {"bogie_roll_inertia", &MultibodyParameters::bogie_roll_inertia},
      {"bogie_cg_height", &MultibodyParameters::bogie_cg_height},
      {"wheelset_mass", &MultibodyParameters::wheelset_mass},
      {"wheelset_roll_inertia", &MultibodyParameters::wheelset_roll_inertia},
      {"wheel_radius", &MultibodyParameters::wheel_radius},
      {"bogies", &MultibodyParameters::bogies},
      {"wheelsets_per_bogie", &MultibodyParameters::wheelsets_per_bogie},
      {"contact_half_span", &MultibodyParameters::contact_half_span},
      {"primary_vertical_stiffness", &MultibodyParameters::primary_vertical_stiffness},
      {"primary_vertical_damping", &MultibodyParameters::primary_vertical_damping},
      {"primary_lateral_stiffness", &MultibodyParameters::primary_lateral_stiffness},
      {"primary_lateral_damping", &MultibodyParameters::primary_lateral_damping},
      {"primary_semi_span", &MultibodyParameters::primary_semi_span},
      {"primary_top_height", &MultibodyParameters::primary_top_height},
      {"primary_bottom_height", &MultibodyParameters::primary_bottom_height},
      {"primary_lateral_height", &MultibodyParameters::primary_lateral_height},
      {"secondary_vertical_stiffness", &MultibodyParameters::secondary_vertical_stiffness},
      {"secondary_vertical_damping", &MultibodyParameters::secondary_vertical_damping},
      {"secondary_lateral_stiffness", &MultibodyParameters::secondary_lateral_stiffness},
      {"secondary_lateral_damping", &MultibodyParameters::secondary_lateral_damping},
      {"secondary_semi_span", &MultibodyParameters::secondary_semi_span},
      {"secondary_top_height", &MultibodyParameters::secondary_top_height},
      {"secondary_bottom_height", &MultibodyParameters::secondary_bottom_height},
      {"secondary_lateral_height", &MultibodyParameters::secondary_lateral_height},
      {"bump_stop_clearance", &MultibodyParameters::bump_stop_clearance},
      {"bump_stop_stiffness", &MultibodyParameters::bump_stop_stiffness},
      {"anti_roll_stiffness", &MultibodyParameters::anti_roll_stiffness},
      {"contact_stiffness", &MultibodyParameters::contact_stiffness},
      {"contact_damping_ratio", &MultibodyParameters::contact_damping_ratio},
      {"tread_conicity", &MultibodyParameters::tread_conicity},
      {"tread_outer_width", &MultibodyParameters::tread_outer_width},
      {"flange_clearance", &MultibodyParameters::flange_clearance},
      {"flange_height", &MultibodyParameters::flange_height},
      {"flange_stiffness", &MultibodyParameters::flange_stiffness},
      {"flange_angle", &MultibodyParameters::flange_angle},
      {"flange_attack_angle", &MultibodyParameters::flange_attack_angle},
      {"creep_coefficient", &MultibodyParameters::creep_coefficient},
      {"friction_coefficient", &MultibodyParameters::friction_coefficient},
      {"running_speed", &MultibodyParameters::running_speed},
      {"lift_limit", &MultibodyParameters::lift_limit},
      {"lateral_limit", &MultibodyParameters::lateral_limit},
      {"derailment_quotient_limit", &MultibodyParameters::derailment_quotient_limit},
      {"unloading_limit", &MultibodyParameters::unloading_limit},
      {"gravity", &MultibodyParameters::gravity},
      {"max_step", &MultibodyParameters::max_step}};
  const auto it = m.find(k);
  return it == m.end() ? nullptr : &(p.*(it->second));
}

[[noreturn]] void fail(const std::string& name, const YAML::Node& n, const std::string& what) {
  const auto mk = n.Mark();
  throw std::invalid_argument(mk.is_null() ? fmt::format("{}: {}", name, what)
                                           : fmt::format("{}:{}: {}", name, mk.line + 1, what));
}

std::string scalar(const std::string& name, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) fail(name, n, fmt::format("'{}' must be a scalar", key));
  return n.Scalar();
}

}  // namespace

VehicleFile parse_vehicle_file(const std::string& text, const std::string& name) {
  YAML::Node root;
  // The kernel's strict rules: duplicate keys, anchors/aliases, complex keys, UTF-8, size caps.
  root = plugin_common::parse_strict_yaml(text, name);
  if (!root.IsMap()) throw std::invalid_argument(name + ": expected a YAML mapping");
  VehicleFile vf;
  vf.file = name;
  std::string schema, model;
  YAML::Node params;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key == "schema")
      schema = scalar(name, kv.second, key);
    else if (key == "id")
      vf.id = scalar(name, kv.second, key);
    else if (key == "title")
      vf.title = scalar(name, kv.second, key);
    else if (key == "model")
      model = scalar(name, kv.second, key);
    else if (key == "notes")
      (void)scalar(name, kv.second, key);
    else if (key == "parameters")
      params = kv.second;
    else
      fail(name, kv.first,
           fmt::format("unknown key '{}' (expected schema, id, title, model, notes, parameters)",
                       key));
  }
  if (schema != "runsafe-vehicle/1")
    fail(name, root, fmt::format("schema must be 'runsafe-vehicle/1', got '{}'", schema));
  if (vf.id.empty()) fail(name, root, "missing 'id'");
  if (model != "multibody")
    fail(name, root, fmt::format("model must be 'multibody', got '{}'", model));
  if (!params.IsMap())
    fail(name, root, "'parameters' must be a mapping of name: {value, unit, status, source}");
  std::map<std::string, std::string> units;
  for (const auto& [k, u] : multibody_parameter_names()) units[k] = u;
  std::set<std::string> seen;
  for (const auto& kv : params) {
    const std::string key = kv.first.as<std::string>();
    double* f = field(vf.values, key);
    if (!f) fail(name, kv.first, fmt::format("unknown parameter '{}'", key));
    if (!seen.insert(key).second)
      fail(name, kv.first, fmt::format("parameter '{}' given twice", key));
    const YAML::Node& e = kv.second;
    if (!e.IsMap())
      fail(name, e, fmt::format("parameter '{}': expected {{value, unit, status, source}}", key));
    VehicleParameter vp;
    vp.name = key;
    bool has_value = false;
    for (const auto& f2 : e) {
      const std::string k2 = f2.first.as<std::string>();
      if (k2 == "value") {
        const std::string s = scalar(name, f2.second, key + ".value");
        std::size_t pos = 0;
        try {
          vp.value = std::stod(s, &pos);
        } catch (const std::exception&) {
          pos = 0;
        }
        if (pos != s.size() || !std::isfinite(vp.value))
          fail(name, f2.second,
               fmt::format("parameter '{}': value must be a number, got '{}'", key, s));
        // A finite but absurd value (a unit slip, 1e300) is refused with its range (issue 23).
        if (const ParameterRange* r = multibody_parameter_range(key);
            r && !(vp.value >= r->min && vp.value <= r->max))
          fail(name, f2.second,
               fmt::format("parameter '{}' = {} is outside the plausible range [{}, {}] {} ({})", key, s,
                           r->min, r->max, units[key], r->why));
        has_value = true;
      } else if (k2 == "unit")
        vp.unit = scalar(name, f2.second, key + ".unit");
      else if (k2 == "status")
        vp.status = scalar(name, f2.second, key + ".status");
      else if (k2 == "source")
        vp.source = scalar(name, f2.second, key + ".source");
      else if (k2 == "alternatives") {
        if (!f2.second.IsSequence())
          fail(name, f2.second, fmt::format("parameter '{}': alternatives must be a list", key));
        for (const auto& a : f2.second)
          vp.alternatives.push_back(scalar(name, a, key + ".alternatives"));
      } else
        fail(name, f2.first,
             fmt::format("parameter '{}': unknown field '{}' (expected value, unit, status, "
                         "source, alternatives)",
                         key, k2));
    }
    if (!has_value) fail(name, e, fmt::format("parameter '{}': missing 'value'", key));
    if (vp.unit != units[key])
      fail(name, e,
           fmt::format("parameter '{}': unit must be '{}', got '{}'", key, units[key], vp.unit));
    if (vp.status != "sourced" && vp.status != "assumption" && vp.status != "derived" &&
        vp.status != "numerical")
      fail(name, e,
           fmt::format(
               "parameter '{}': status must be sourced, assumption, derived or numerical, got '{}'",
               key, vp.status));
    if (vp.source.empty()) fail(name, e, fmt::format("parameter '{}': missing 'source'", key));
    if (vp.status == "assumption" && vp.alternatives.empty())
      fail(name, e, fmt::format("parameter '{}': an assumption needs 'alternatives'", key));
    *f = vp.value;
    vf.provenance.push_back(std::move(vp));
  }
  for (const auto& [k, u] : multibody_parameter_names())
    if (!seen.count(k) && !multibody_parameter_optional(k))
      fail(name, params, fmt::format("missing parameter '{}' ({})", k, u));
  return vf;
}

VehicleFile load_vehicle_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::invalid_argument(fmt::format("{}: cannot read the vehicle file", path.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_vehicle_file(ss.str(), path.filename().string());
}

std::unique_ptr<MultibodyModel> make_multibody_model(const std::string& config_json,
                                                     const std::string& vehicles_dir) {
  nlohmann::json j = nlohmann::json::object();
  if (!config_json.empty()) {
    try {
      j = nlohmann::json::parse(config_json);
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(
          fmt::format("multibody: configuration is not JSON: {}", e.what()));
    }
  }
  if (j.is_null()) j = nlohmann::json::object();
  if (!j.is_object()) throw std::invalid_argument("multibody: configuration must be a JSON object");
  VehicleFile vf;
  if (j.contains("vehicle_file") && j.contains("vehicle_yaml"))
    throw std::invalid_argument("multibody: give 'vehicle_file' or 'vehicle_yaml', not both");
  if (j.contains("vehicle_file")) {
    if (!j["vehicle_file"].is_string())
      throw std::invalid_argument("multibody: 'vehicle_file' must be a path string");
    vf = load_vehicle_file(j["vehicle_file"].get<std::string>());
  } else if (j.contains("vehicle_yaml")) {
    if (!j["vehicle_yaml"].is_string())
      throw std::invalid_argument("multibody: 'vehicle_yaml' must be a string");
    vf = parse_vehicle_file(j["vehicle_yaml"].get<std::string>(), "vehicle_yaml");
  } else {
    // The host resolves the vehicles directory (runsafe/paths.hpp); the plugin has no policy.
    if (vehicles_dir.empty())
      throw std::invalid_argument(
          "multibody: no vehicle file given and the host named no vehicles directory");
    vf = load_vehicle_file(std::filesystem::path(vehicles_dir) / kDefaultVehicleFile);
  }
  for (const auto& [key, v] : j.items()) {
    if (key == "vehicle_file" || key == "vehicle_yaml") continue;
    double* f = field(vf.values, key);
    if (!f) throw std::invalid_argument(fmt::format("multibody: unknown parameter '{}'", key));
    if (!v.is_number())
      throw std::invalid_argument(fmt::format("multibody: parameter '{}' must be a number", key));
    // An override gets the same plausible range as a vehicle file's value (issue 23): a unit slip
    // typed on the command line must not slip past the check the file would have had.
    const double value = v.get<double>();
    if (const ParameterRange* r = multibody_parameter_range(key);
        r && !(value >= r->min && value <= r->max)) {
      std::string unit;
      for (const auto& [k, u] : multibody_parameter_names())
        if (k == key) unit = u;
      throw std::invalid_argument(fmt::format(
          "multibody: override in the configuration JSON (--vehicle-config, not vehicle file "
          "'{}'): parameter '{}' = {} is outside the plausible range [{}, {}] {} ({})",
          vf.id, key, v.dump(), r->min, r->max, unit, r->why));
    }
    const double old = *f;
    *f = value;
    bool recorded = false;
    for (auto& p : vf.provenance)
      if (p.name == key) {
        p.source =
            fmt::format("overridden by the configuration (file value {:.6g}; {})", old, p.source);
        p.status = p.status == "numerical" ? "numerical" : "assumption";
        if (p.alternatives.empty())
          p.alternatives.push_back(fmt::format("{:.6g} (file value)", old));
        p.value = *f;
        recorded = true;
      }
    if (!recorded) {  // an optional parameter the file leaves out: the override is recorded too
      std::string unit;
      for (const auto& [k, u] : multibody_parameter_names())
        if (k == key) unit = u;
      vf.provenance.push_back({key, unit, *f, "assumption",
                               fmt::format("set by the configuration (not in the vehicle file, "
                                           "whose default is {:.6g})",
                                           old),
                               {fmt::format("{:.6g} (default)", old)}});
    }
  }
  return std::make_unique<MultibodyModel>(vf.values, vf.provenance, vf.id);
}

}  // namespace runsafe
