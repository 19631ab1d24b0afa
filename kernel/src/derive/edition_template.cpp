// Edition templates (schema runsafe-edition-template/1): the standard's identity and wording for
// derived editions, read as data so that no standard is written into the kernel.
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "../strict_yaml.hpp"
#include "../yaml_reader.hpp"
#include "runsafe/derive.hpp"
#include "runsafe/error.hpp"
#include "runsafe/hash.hpp"

namespace runsafe {

const EditionTarget& EditionTemplate::target(const std::string& index) const {
  const auto it = targets.find(index);
  if (it == targets.end())
    throw Error(
        fmt::format("{}: the edition template has no target '{}' (targets.{}: plugin and clauses)",
                    file.string(), index, index));
  return it->second;
}

EditionTemplate load_edition_template(const std::filesystem::path& file) {
  const std::string name = file.string();
  if (!std::filesystem::is_regular_file(file))
    throw InputError(name, 0, "edition template not found");
  const YAML::Node root = detail::load_yaml_strict(file);  // the one strict loader
  const detail::YamlReader r(name);
  r.keys(
      root, "",
      {"schema", "document", "publisher", "year", "method", "not_from", "normalisation_source",
       "derived_curve_alternatives", "vehicle_criterion_alternatives", "reference_cov", "targets"},
      {"schema", "document", "publisher", "year", "method", "not_from", "targets"});
  if (r.str(root["schema"], "schema") != "runsafe-edition-template/1")
    r.fail(root["schema"], "schema", "must be 'runsafe-edition-template/1'");
  EditionTemplate t;
  t.file = file;
  t.file_sha256 = sha256_file(file);
  t.document = r.str(root["document"], "document");
  t.publisher = r.str(root["publisher"], "publisher");
  const double year = r.num(root["year"], "year");
  if (year < 1800 || year > 9999 || year != static_cast<double>(static_cast<int>(year)))
    r.fail(root["year"], "year", "must be a four-digit year");
  t.year = static_cast<int>(year);
  t.method = r.str(root["method"], "method");
  t.not_from = r.str(root["not_from"], "not_from");
  if (root["normalisation_source"])
    t.normalisation_source = r.str(root["normalisation_source"], "normalisation_source");
  if (root["reference_cov"]) t.reference_cov = r.str(root["reference_cov"], "reference_cov");
  auto list = [&](const char* key, std::vector<std::string>& out) {
    const YAML::Node n = root[key];
    if (!n) return;
    if (!n.IsSequence()) r.fail(n, key, "must be a list of strings");
    for (std::size_t i = 0; i < n.size(); ++i)
      out.push_back(r.str(n[i], fmt::format("{}[{}]", key, i)));
  };
  list("derived_curve_alternatives", t.derived_curve_alternatives);
  list("vehicle_criterion_alternatives", t.vehicle_criterion_alternatives);
  const YAML::Node targets = root["targets"];
  r.keys(targets, "targets", {"si", "pv"}, {});
  if (targets.size() == 0) r.fail(targets, "targets", "must name at least one of si, pv");
  for (const char* idx : {"si", "pv"}) {
    const YAML::Node n = targets[idx];
    if (!n) continue;
    const std::string where = fmt::format("targets.{}", idx);
    r.keys(n, where, {"plugin", "min_version", "clauses"}, {"plugin", "min_version", "clauses"});
    EditionTarget et;
    et.plugin = r.str(n["plugin"], where + ".plugin");
    et.plugin_min_version = r.str(n["min_version"], where + ".min_version");
    const YAML::Node c = n["clauses"];
    r.keys(c, where + ".clauses", {"response", "limit", "verdict"},
           {"response", "limit", "verdict"});
    et.clause_response = r.str(c["response"], where + ".clauses.response");
    et.clause_limit = r.str(c["limit"], where + ".clauses.limit");
    et.clause_verdict = r.str(c["verdict"], where + ".clauses.verdict");
    t.targets.emplace(idx, std::move(et));
  }
  return t;
}

}  // namespace runsafe
