// The plugin kernel: Boost.DLL loading with a per-plugin report, ABI handshake, built-in registry.
#include <vector>  // before boost/dll (1.74 bug with BOOST_DLL_USE_STD_FS)

#include <dlfcn.h>

#include <algorithm>
#include <boost/dll/shared_library.hpp>
#include <cstring>
#include <mutex>

#include "runsafe/hash.hpp"
#include "runsafe/plugin.hpp"

namespace runsafe {

const char* to_string(PluginLoadStatus s) noexcept {
  switch (s) {
    case PluginLoadStatus::loaded: return "loaded";
    case PluginLoadStatus::not_found: return "not found";
    case PluginLoadStatus::open_failed: return "could not open";
    case PluginLoadStatus::missing_entry: return "missing entry";
    case PluginLoadStatus::abi_mismatch: return "ABI mismatch";
    case PluginLoadStatus::init_failed: return "failed to initialise";
    case PluginLoadStatus::duplicate: return "duplicate";
  }
  return "?";
}

Plugin::Plugin(PluginInfo info, std::string source, bool builtin, std::string file_sha256,
               unsigned abi_version, std::string abi_tag, Lookup lookup)
    : info_(std::move(info)), source_(std::move(source)), builtin_(builtin),
      sha256_(std::move(file_sha256)), abi_version_(abi_version), abi_tag_(std::move(abi_tag)),
      lookup_(std::move(lookup)) {}

std::unique_ptr<Provision> Plugin::create_provision() const {
  auto* factory = function<ProvisionFactory>(kAliasCreateProvision);
  if (info_.kind != "provision" || factory == nullptr)
    throw Error("plugin '" + info_.name + "' is not a provision plugin");
  auto p = call_plugin("plugin '" + info_.name + "': create_provision", [&] { return factory(); });
  if (!p) throw Error("plugin '" + info_.name + "': create_provision returned nothing");
  return p;
}

std::unique_ptr<VehicleModel> Plugin::create_vehicle(const std::string& config_json,
                                                    const std::filesystem::path& vehicles_dir) const {
  auto* factory = function<CreateVehicleFn>(kAliasCreateVehicle);
  if (info_.kind != "vehicle" || factory == nullptr)
    throw Error("plugin '" + info_.name + "' is not a vehicle plugin");
  const std::string dir = resolve_data_directory(DataKind::vehicles, vehicles_dir).path.string();
  auto m = call_plugin("vehicle '" + info_.name + "'", [&] { return factory(config_json, dir); });
  if (!m) throw Error("vehicle '" + info_.name + "': create_vehicle returned nothing");
  return m;
}

namespace {

// Libraries are never unloaded: a process-lifetime list (deliberately leaked at exit, so no
// destructor order can unmap code that objects or exception tables still point into).
std::vector<boost::dll::shared_library*>& permanent_libraries() {
  static auto* libs = new std::vector<boost::dll::shared_library*>();
  return *libs;
}
std::mutex& permanent_mutex() {
  static auto* m = new std::mutex();
  return *m;
}

}  // namespace

const PluginLoadReport& PluginRegistry::load_file(const std::filesystem::path& file) {
  PluginLoadReport rep;
  rep.source = file.string();
  std::error_code fec;
  if (!std::filesystem::exists(file, fec)) {
    rep.status = PluginLoadStatus::not_found;
    rep.message = "no such file";
    reports_.push_back(std::move(rep));
    return reports_.back();
  }
  boost::dll::shared_library* lib = nullptr;
  {
    std::lock_guard<std::mutex> lock(permanent_mutex());
    boost::dll::shared_library l;
    std::error_code ec;
    ::dlerror();  // clear
    l.load(std::filesystem::absolute(file), ec, boost::dll::load_mode::rtld_now);
    if (ec) {
      const char* dl = ::dlerror();  // Boost's error_code overload leaves the dlerror text set
      rep.status = PluginLoadStatus::open_failed;
      rep.message = dl ? std::string(dl) : ec.message();
      reports_.push_back(std::move(rep));
      return reports_.back();
    }
    lib = new boost::dll::shared_library(std::move(l));
    permanent_libraries().push_back(lib);
  }
  auto lookup = [lib](std::string_view alias) -> const void* {
    const std::string name(alias);
    if (!lib->has(name)) return nullptr;
    return lib->get<const void*>(name);  // the alias variable stores the exported address
  };
  std::string sha;
  try {
    sha = sha256_file(file);
  } catch (const std::exception& e) {
    rep.status = PluginLoadStatus::open_failed;
    rep.message = e.what();
    reports_.push_back(std::move(rep));
    return reports_.back();
  }
  return check_and_add(std::move(rep), lookup, false, std::move(sha));
}

void PluginRegistry::load_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    reports_.push_back({dir.string(), PluginLoadStatus::not_found, "no such directory", {}});
    return;
  }
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".so") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) load_file(f);
}

const PluginLoadReport& PluginRegistry::add_builtin(const BuiltinPlugin& plugin) {
  PluginLoadReport rep;
  rep.source = std::string("builtin:") + plugin.id;
  const BuiltinPlugin* p = &plugin;
  auto lookup = [p](std::string_view alias) -> const void* {
    for (std::size_t i = 0; i < p->alias_count; ++i)
      if (alias == p->aliases[i].name) return p->aliases[i].address;
    return nullptr;
  };
  return check_and_add(std::move(rep), lookup, true, {});
}

void PluginRegistry::add_builtins() {
  for (const BuiltinPlugin* p : builtin_plugins()) add_builtin(*p);
}

const PluginLoadReport& PluginRegistry::check_and_add(PluginLoadReport rep, Plugin::Lookup lookup,
                                                      bool builtin, std::string sha256) {
  auto finish = [&](PluginLoadStatus s, std::string msg) -> const PluginLoadReport& {
    rep.status = s;
    rep.message = std::move(msg);
    reports_.push_back(std::move(rep));
    return reports_.back();
  };
  auto missing = [&](const char* alias) -> const PluginLoadReport& {
    return finish(PluginLoadStatus::missing_entry,
                  std::string("plugin entry point '") + alias + "' not found in '" + rep.source +
                      "'. Is this a runsafe plugin?");
  };
  using VersionFn = unsigned();
  using TagFn = const char*();
  using InfoFn = PluginInfo();
  const void* v = lookup(kAliasAbiVersion);
  if (!v) return missing(kAliasAbiVersion);
  const unsigned got = reinterpret_cast<VersionFn*>(const_cast<void*>(v))();
  if (got != kPluginAbiVersion)
    return finish(PluginLoadStatus::abi_mismatch,
                  "wrong ABI version: got " + std::to_string(got) + ", expected " +
                      std::to_string(kPluginAbiVersion));
  const void* t = lookup(kAliasAbiTag);
  if (!t) return missing(kAliasAbiTag);
  const char* tag_c = reinterpret_cast<TagFn*>(const_cast<void*>(t))();
  const std::string tag = tag_c ? tag_c : "";
  if (tag != kPluginAbiTag)
    return finish(PluginLoadStatus::abi_mismatch, "wrong ABI tag: got '" + tag + "', expected '" +
                                                      std::string(kPluginAbiTag) + "'");
  const void* i = lookup(kAliasPluginInfo);
  if (!i) return missing(kAliasPluginInfo);
  try {
    rep.info = reinterpret_cast<InfoFn*>(const_cast<void*>(i))();
  } catch (const std::exception& e) {
    return finish(PluginLoadStatus::init_failed, std::string("runsafe_plugin_info threw: ") + e.what());
  } catch (...) {
    return finish(PluginLoadStatus::init_failed, "runsafe_plugin_info threw");
  }
  if (rep.info.name.empty()) return finish(PluginLoadStatus::init_failed, "plugin has no name");
  if (rep.info.kind != "provision" && rep.info.kind != "vehicle")
    return finish(PluginLoadStatus::init_failed,
                  "unknown plugin kind '" + rep.info.kind + "' (expected provision or vehicle)");
  const std::string factory = "create_" + rep.info.kind;
  if (!lookup(factory)) return missing(factory.c_str());
  if (rep.info.kind == "provision") {
    if (rep.info.index != "SI" && rep.info.index != "PV")
      return finish(PluginLoadStatus::init_failed,
                    "provision index must be SI or PV, got '" + rep.info.index + "'");
  }
  if (find(rep.info.name, rep.info.kind))
    return finish(PluginLoadStatus::duplicate, "a plugin named '" + rep.info.name +
                                                   "' is already loaded; this one is not used");
  Plugin plugin(rep.info, rep.source, builtin, std::move(sha256), got, tag, std::move(lookup));
  if (rep.info.kind == "provision") {
    // Smoke-test the factory once so a throwing factory is reported at load time.
    try {
      plugin.create_provision();
    } catch (const std::exception& e) {
      return finish(PluginLoadStatus::init_failed, e.what());
    }
  }
  plugins_.push_back(std::move(plugin));
  return finish(PluginLoadStatus::loaded, {});
}

const Plugin* PluginRegistry::find(std::string_view name, std::string_view kind) const {
  for (const auto& p : plugins_)
    if (p.info().name == name && (kind.empty() || p.info().kind == kind)) return &p;
  return nullptr;
}

}  // namespace runsafe
