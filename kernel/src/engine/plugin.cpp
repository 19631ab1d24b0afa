// The plugin kernel: Boost.DLL loading with a per-plugin report, the descriptor checks, the
// built-in table, and the host objects whose calls go through a plugin's trampolines.
#include <vector>  // before boost/dll (1.74 bug with BOOST_DLL_USE_STD_FS)

#include <dlfcn.h>

#include <algorithm>
#include <boost/dll/shared_library.hpp>
#include <cstddef>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include "runsafe/hash.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/plugin.hpp"
#include "runsafe/plugin_guard.hpp"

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

namespace {

std::mutex& builtin_mutex() {
  static auto* m = new std::mutex();
  return *m;
}
std::vector<const BuiltinPlugin*>& builtin_table() {
  static auto* t = new std::vector<const BuiltinPlugin*>();
  return *t;
}

// A failed trampoline call becomes an exception on the host side, with the plugin's message:
// std::invalid_argument when the plugin refused its input (as the plugin code threw it).
void check(std::int32_t rc, const PluginStatus& st) {
  if (rc == kPluginOk) return;
  const std::string msg(st.message, strnlen(st.message, sizeof st.message));
  if (rc == kPluginInvalidArgument) throw std::invalid_argument(msg);
  throw std::runtime_error(msg.empty() ? "plugin call failed (status " + std::to_string(rc) + ")" : msg);
}

// A provision of the host: owns the plugin's handle, calls its trampolines.
class HostProvision final : public Provision {
 public:
  HostProvision(const ProvisionFunctions& f, void* handle, std::shared_ptr<const std::string> label)
      : f_(f), handle_(handle), label_(std::move(label)) {}
  ~HostProvision() override {
    PluginCallScope scope(label_->c_str(), "destroy");
    f_.destroy(handle_);
  }
  HostProvision(const HostProvision&) = delete;
  HostProvision& operator=(const HostProvision&) = delete;
  void configure(const ProvisionConfig& config) override {
    PluginStatus st{};
    std::int32_t rc = 0;
    {
      PluginCallScope scope(label_->c_str(), "configure");
      rc = f_.configure(handle_, &config, &st);
    }
    check(rc, st);
  }
  LimitEvaluation limit(double teq_s) const override {
    PluginStatus st{};
    LimitEvaluation out;
    std::int32_t rc = 0;
    {
      PluginCallScope scope(label_->c_str(), "limit");
      rc = f_.limit(handle_, teq_s, &out, &st);
    }
    check(rc, st);
    return out;
  }
  std::pair<double, double> teq_range() const override {
    PluginStatus st{};
    std::pair<double, double> r{0.0, 0.0};
    std::int32_t rc = 0;
    {
      PluginCallScope scope(label_->c_str(), "teq_range");
      rc = f_.teq_range(handle_, &r.first, &r.second, &st);
    }
    check(rc, st);
    return r;
  }

 private:
  const ProvisionFunctions& f_;
  void* handle_;
  std::shared_ptr<const std::string> label_;
};

// A vehicle model of the host: owns the plugin's handle; its description is read once.
class HostVehicle final : public VehicleModel {
 public:
  // `f` is the host's copy of the table (Plugin::vehicle_): batch entries null for an ABI 4 plugin.
  HostVehicle(const VehicleFunctions& f, void* handle, std::shared_ptr<const std::string> label)
      : f_(f), handle_(handle), label_(std::move(label)) {
    PluginStatus st{};
    std::int32_t rc = 0;
    {
      PluginCallScope scope(label_->c_str(), "describe");
      rc = f_.describe(handle_, &description_, &st);
    }
    if (rc != kPluginOk) {
      f_.destroy(handle_);
      check(rc, st);
    }
  }
  ~HostVehicle() override {
    PluginCallScope scope(label_->c_str(), "destroy");
    f_.destroy(handle_);
  }
  HostVehicle(const HostVehicle&) = delete;
  HostVehicle& operator=(const HostVehicle&) = delete;
  std::string name() const override { return description_.name; }
  std::string describe() const override { return description_.description; }
  std::vector<VehicleParameter> parameters() const override { return description_.parameters; }
  bool needs_velocity() const override { return description_.needs_velocity; }
  bool needs_displacement() const override { return description_.needs_displacement; }
  VehicleResult simulate(const RailMotion& rail, const VehicleRunOptions& options) const override {
    PluginStatus st{};
    VehicleResult out;
    std::int32_t rc = 0;
    {
      PluginCallScope scope(label_->c_str(), "simulate");
      rc = f_.simulate(handle_, &rail, &options, &out, &st);
    }
    check(rc, st);
    return out;
  }
  std::size_t batch_width() const override {
    if (!f_.batch_width || !f_.simulate_batch) return 1;  // an ABI 4 plugin: one at a time
    PluginStatus st{};
    std::uint32_t w = 1;
    std::int32_t rc = 0;
    {
      PluginCallScope scope(label_->c_str(), "batch_width");
      rc = f_.batch_width(handle_, &w, &st);
    }
    check(rc, st);
    return std::max<std::uint32_t>(w, 1);
  }
  std::vector<VehicleResult> simulate_batch(std::span<const RailMotion> rails,
                                            std::span<const VehicleRunOptions> options) const override {
    if (!f_.simulate_batch) return VehicleModel::simulate_batch(rails, options);  // ABI 4
    if (rails.size() != options.size())
      throw std::invalid_argument("simulate_batch: one VehicleRunOptions per RailMotion is required");
    PluginStatus st{};
    std::vector<VehicleResult> out(rails.size());
    std::int32_t rc = 0;
    {
      PluginCallScope scope(label_->c_str(), "simulate_batch");
      rc = f_.simulate_batch(handle_, rails.size(), rails.data(), options.data(), out.data(), &st);
    }
    check(rc, st);
    return out;
  }

 private:
  const VehicleFunctions f_;
  void* handle_;
  std::shared_ptr<const std::string> label_;
  VehicleDescription description_;
};

}  // namespace

void register_builtin_plugins(const std::vector<const BuiltinPlugin*>& plugins) {
  std::lock_guard<std::mutex> lock(builtin_mutex());
  auto& t = builtin_table();
  for (const BuiltinPlugin* p : plugins)
    if (p && std::find(t.begin(), t.end(), p) == t.end()) t.push_back(p);
}

std::vector<const BuiltinPlugin*> registered_builtin_plugins() {
  std::lock_guard<std::mutex> lock(builtin_mutex());
  return builtin_table();
}

Plugin::Plugin(const PluginDescriptor& descriptor, PluginInfo info, std::string source, bool builtin,
               std::string file_sha256)
    : descriptor_(&descriptor), info_(std::move(info)), source_(std::move(source)), builtin_(builtin),
      sha256_(std::move(file_sha256)),
      label_(std::make_shared<const std::string>("plugin '" + info_.name + "' (" + source_ + ")")) {
  if (const VehicleFunctions* v = descriptor.vehicle) {
    // An ABI 4 table ends after `simulate`: only that prefix is read (the rest stays null).
    if (descriptor.abi_version >= 5)
      vehicle_ = *v;
    else
      std::memcpy(&vehicle_, v, offsetof(VehicleFunctions, batch_width));
  }
}

std::unique_ptr<Provision> Plugin::create_provision() const {
  const ProvisionFunctions* f = descriptor_->provision;
  if (info_.kind != "provision" || f == nullptr)
    throw Error("plugin '" + info_.name + "' is not a provision plugin");
  PluginStatus st{};
  void* handle = nullptr;
  std::int32_t rc = 0;
  {
    PluginCallScope scope(label(), "create_provision");
    rc = f->create(&handle, &st);
  }
  call_plugin("plugin '" + info_.name + "': create_provision", [&] { check(rc, st); });
  if (!handle) throw Error("plugin '" + info_.name + "': create_provision returned nothing");
  return std::make_unique<HostProvision>(*f, handle, label_);
}

std::unique_ptr<VehicleModel> Plugin::create_vehicle(const std::string& config_json,
                                                    const std::filesystem::path& vehicles_dir) const {
  const VehicleFunctions* f = descriptor_->vehicle ? &vehicle_ : nullptr;
  if (info_.kind != "vehicle" || f == nullptr)
    throw Error("plugin '" + info_.name + "' is not a vehicle plugin");
  const std::string dir = resolve_data_directory(DataKind::vehicles, vehicles_dir).path.string();
  PluginStatus st{};
  void* handle = nullptr;
  std::int32_t rc = 0;
  {
    PluginCallScope scope(label(), "create_vehicle");
    rc = f->create(config_json.c_str(), dir.c_str(), &handle, &st);
  }
  check(rc, st);  // the plugin's own exception type and message (callers add their context)
  if (!handle) throw Error("vehicle '" + info_.name + "': create_vehicle returned nothing");
  return std::make_unique<HostVehicle>(*f, handle, label_);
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

// The alias of the ABI 1–3 handshake: a plugin that exports it is older than this host.
constexpr const char* kOldAliasAbiVersion = "runsafe_abi_version";

}  // namespace

const PluginLoadReport& PluginRegistry::load_file(const std::filesystem::path& file) {
  PluginLoadReport rep;
  rep.source = file.string();
  auto finish = [&](PluginLoadStatus s, std::string msg) -> const PluginLoadReport& {
    rep.status = s;
    rep.message = std::move(msg);
    reports_.push_back(std::move(rep));
    return reports_.back();
  };
  std::error_code fec;
  if (!std::filesystem::exists(file, fec)) return finish(PluginLoadStatus::not_found, "no such file");
  boost::dll::shared_library* lib = nullptr;
  {
    std::lock_guard<std::mutex> lock(permanent_mutex());
    boost::dll::shared_library l;
    std::error_code ec;
    ::dlerror();  // clear
    {
      // The module's static constructors run inside dlopen: a crash or exit there names the file.
      const std::string what = "plugin file '" + rep.source + "'";
      PluginCallScope scope(what.c_str(), "dlopen");
      l.load(std::filesystem::absolute(file), ec, boost::dll::load_mode::rtld_now);
    }
    if (ec) {
      const char* dl = ::dlerror();  // Boost's error_code overload leaves the dlerror text set
      return finish(PluginLoadStatus::open_failed, dl ? std::string(dl) : ec.message());
    }
    lib = new boost::dll::shared_library(std::move(l));
    permanent_libraries().push_back(lib);
  }
  std::string sha;
  try {
    sha = sha256_file(file);
  } catch (const std::exception& e) {
    return finish(PluginLoadStatus::open_failed, e.what());
  }
  if (!lib->has(kAliasPluginDescriptor)) {
    if (lib->has(kOldAliasAbiVersion)) {
      // An ABI 1–3 plugin: its version function returns a C type, safe to call.
      unsigned got = 0;
      try {  // a C++ exception out of the handshake is the plugin's error, never std::terminate
        const std::string what = "plugin file '" + rep.source + "'";
        PluginCallScope scope(what.c_str(), kOldAliasAbiVersion);
        got = lib->get_alias<unsigned()>(kOldAliasAbiVersion)();
      } catch (...) {
        return finish(PluginLoadStatus::abi_mismatch,
                      std::string("its handshake '") + kOldAliasAbiVersion + "' threw an exception");
      }
      return finish(PluginLoadStatus::abi_mismatch,
                    "wrong ABI version: got " + std::to_string(got) + " (a plugin built for an older "
                    "host, without a descriptor), expected " + std::to_string(kPluginAbiVersion));
    }
    return finish(PluginLoadStatus::missing_entry,
                  std::string("plugin entry point '") + kAliasPluginDescriptor + "' not found in '" +
                      rep.source + "'. Is this a runsafe plugin?");
  }
  const PluginDescriptor* d = nullptr;
  {
    const std::string what = "plugin file '" + rep.source + "'";
    PluginCallScope scope(what.c_str(), kAliasPluginDescriptor);
    try {  // a C++ exception out of the handshake is the plugin's error, never std::terminate
      d = lib->get_alias<PluginDescriptorFn>(kAliasPluginDescriptor)();
    } catch (...) {
      return finish(PluginLoadStatus::init_failed,
                    std::string("its entry '") + kAliasPluginDescriptor + "' threw an exception instead of "
                    "returning the descriptor");
    }
  }
  return check_and_add(std::move(rep), d, false, std::move(sha));
}

void PluginRegistry::load_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    reports_.push_back({dir.string(), PluginLoadStatus::not_found, "no such directory", {}});
    return;
  }
  note_data_directory(dir, "plugins", ".so", false);  // no output may become a module there (N4)
  for (const auto& f : module_files(dir)) load_file(f);
}

std::vector<std::filesystem::path> PluginRegistry::module_files(const std::filesystem::path& dir) {
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.is_regular_file() && e.path().extension() == ".so") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

const PluginLoadReport& PluginRegistry::add_builtin(const BuiltinPlugin& plugin) {
  PluginLoadReport rep;
  rep.source = std::string("builtin:") + plugin.id;
  const PluginDescriptor* d = nullptr;
  if (plugin.descriptor) {
    PluginCallScope scope(rep.source.c_str(), kAliasPluginDescriptor);
    try {
      d = plugin.descriptor();
    } catch (...) {
      rep.status = PluginLoadStatus::init_failed;
      rep.message = std::string("its entry '") + kAliasPluginDescriptor + "' threw an exception";
      reports_.push_back(std::move(rep));
      return reports_.back();
    }
  }
  return check_and_add(std::move(rep), d, true, {});
}

void PluginRegistry::add_builtins() {
  for (const BuiltinPlugin* p : registered_builtin_plugins()) add_builtin(*p);
}

const PluginLoadReport& PluginRegistry::check_and_add(PluginLoadReport rep, const PluginDescriptor* d,
                                                      bool builtin, std::string sha256) {
  auto finish = [&](PluginLoadStatus s, std::string msg) -> const PluginLoadReport& {
    rep.status = s;
    rep.message = std::move(msg);
    reports_.push_back(std::move(rep));
    return reports_.back();
  };
  if (!d)
    return finish(PluginLoadStatus::missing_entry,
                  std::string("the plugin's entry '") + kAliasPluginDescriptor + "' of '" + rep.source +
                      "' returned no descriptor");
  // The version first: only a plugin of an ABI this host reads may be read any further (ABI 4
  // differs from 5 only by the shorter vehicle table, read as such by Plugin).
  if (d->abi_version != kPluginAbiVersion && d->abi_version != kPluginAbiOldestVersion)
    return finish(PluginLoadStatus::abi_mismatch,
                  "wrong ABI version: got " + std::to_string(d->abi_version) + ", expected " +
                      std::to_string(kPluginAbiVersion) + " (or " + std::to_string(kPluginAbiOldestVersion) + ")");
  if (d->size != sizeof(PluginDescriptor))
    return finish(PluginLoadStatus::abi_mismatch,
                  "wrong descriptor size: got " + std::to_string(d->size) + " bytes, expected " +
                      std::to_string(sizeof(PluginDescriptor)));
  const std::string tag = d->abi_tag ? d->abi_tag : "";
  if (tag != kPluginAbiTag)
    return finish(PluginLoadStatus::abi_mismatch, "wrong ABI tag: got '" + tag + "', expected '" +
                                                      std::string(kPluginAbiTag) + "'");
  auto str = [](const char* s) { return std::string(s ? s : ""); };
  rep.info = {str(d->kind), str(d->name), str(d->version), str(d->description), str(d->index)};
  if (rep.info.name.empty()) return finish(PluginLoadStatus::init_failed, "plugin has no name");
  if (rep.info.kind != "provision" && rep.info.kind != "vehicle")
    return finish(PluginLoadStatus::init_failed,
                  "unknown plugin kind '" + rep.info.kind + "' (expected provision or vehicle)");
  const bool provision = rep.info.kind == "provision";
  const bool complete =
      provision ? d->provision && d->provision->create && d->provision->destroy &&
                      d->provision->configure && d->provision->limit && d->provision->teq_range
                : d->vehicle && d->vehicle->create && d->vehicle->destroy && d->vehicle->describe &&
                      d->vehicle->simulate;
  if (!complete)
    return finish(PluginLoadStatus::missing_entry,
                  "the descriptor of '" + rep.source + "' lacks the " + rep.info.kind +
                      " functions (create_" + rep.info.kind + ", …)");
  if (provision && rep.info.index != "SI" && rep.info.index != "PV")
    return finish(PluginLoadStatus::init_failed,
                  "provision index must be SI or PV, got '" + rep.info.index + "'");
  if (find(rep.info.name, rep.info.kind))
    return finish(PluginLoadStatus::duplicate, "a plugin named '" + rep.info.name +
                                                   "' is already loaded; this one is not used");
  Plugin plugin(*d, rep.info, rep.source, builtin, std::move(sha256));
  if (provision) {
    // Smoke-test the factory once so a failing factory is reported at load time.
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
