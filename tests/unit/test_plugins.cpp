// Plugin contract: the same cases through the dynamic (Boost.DLL) and the built-in paths,
// deliberately broken plugins, and the three provision plugins' numerics.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "runsafe/builtin_plugins.hpp"
#include "runsafe/plugin.hpp"
#include "runsafe/si.hpp"
#include "test_support.hpp"

namespace runsafe_builtin {
const runsafe::PluginDescriptor* test_wrong_abi();
const runsafe::PluginDescriptor* test_old_abi();
const runsafe::PluginDescriptor* test_missing_entry();
const runsafe::PluginDescriptor* test_no_entry();
const runsafe::PluginDescriptor* test_throwing_factory();
const runsafe::PluginDescriptor* test_throwing_limit();
}  // namespace runsafe_builtin

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

const fs::path kPluginDir = RUNSAFE_BUILD_PLUGIN_DIR;
const fs::path kTestPluginDir = RUNSAFE_TEST_PLUGIN_DIR;

const BuiltinPlugin* builtin(const std::string& id) {
  for (const auto* p : builtin_plugins())
    if (id == p->id) return p;
  return nullptr;
}

// The two paths to the same plugin: a module file and the built-in table.
struct Path {
  const char* name;
  std::function<const PluginLoadReport&(PluginRegistry&)> load;
};

std::vector<Path> both_paths(const std::string& id, bool test_plugin,
                             PluginDescriptorFn* test_builtin = nullptr) {
  const fs::path file = (test_plugin ? kTestPluginDir : kPluginDir) / ("runsafe_" + id + ".so");
  return {{"module", [file](PluginRegistry& r) -> const PluginLoadReport& { return r.load_file(file); }},
          {"builtin", [id, test_builtin](PluginRegistry& r) -> const PluginLoadReport& {
             // Static storage: the registry keeps a pointer to the entry.
             static std::vector<std::unique_ptr<BuiltinPlugin>> entries;
             const BuiltinPlugin* b = builtin(id);
             if (test_builtin) {
               entries.push_back(std::make_unique<BuiltinPlugin>(BuiltinPlugin{"test", test_builtin}));
               b = entries.back().get();
             }
             REQUIRE(b != nullptr);
             return r.add_builtin(*b);
           }}};
}

ProvisionConfig config(const std::string& index, const nlohmann::json& limit) {
  ProvisionConfig c;
  c.edition_id = "test";
  c.index = index;
  c.unit = "cm/s";  // the kernel's unit for PV and per-range SI
  c.limit_json = limit.dump();
  return c;
}

nlohmann::json envelope_block() {
  return {{"teq_s", {0.2, 0.5, 1.0, 2.0}}, {"values", {40.0, 60.0, 80.0, 100.0}},
          {"unit", "cm/s"}, {"interpolation", "linear"}, {"source", "TEST FIXTURE"}};
}

nlohmann::json sinusoid_block() {
  auto p = [](double v, const char* unit) {
    return nlohmann::json{{"value", v}, {"unit", unit}, {"status", "sourced"}, {"source", "test"}};
  };
  return {{"gravity", p(9.80665, "m/s^2")}, {"b", p(0.75, "m")}, {"hg_star", p(1.5, "m")},
          {"p", p(3.0, "rad/s")}, {"alpha_rule", "ratio"}, {"sinusoid_si", "steady-state"},
          {"unit", "cm/s"}, {"source", "test"}};
}

}  // namespace

TEST_CASE("shipped provision plugins load through both paths with the same metadata") {
  for (const std::string id : {"provision_sinusoid", "provision_si_envelope", "provision_pv_table"}) {
    std::vector<PluginInfo> infos;
    for (const auto& path : both_paths(id, false)) {
      INFO(id << " via " << path.name);
      PluginRegistry reg;
      const auto& rep = path.load(reg);
      INFO(rep.message);
      REQUIRE(rep.status == PluginLoadStatus::loaded);
      REQUIRE(reg.plugins().size() == 1);
      const Plugin& p = reg.plugins().front();
      CHECK(p.abi_version() == kPluginAbiVersion);
      CHECK(p.abi_tag() == kPluginAbiTag);
      CHECK(p.builtin() == (std::string(path.name) == "builtin"));
      CHECK(p.file_sha256().size() == (p.builtin() ? 0u : 64u));
      CHECK(p.create_provision() != nullptr);
      infos.push_back(p.info());
    }
    CHECK(infos[0].name == infos[1].name);
    CHECK(infos[0].version == infos[1].version);
    CHECK(infos[0].index == infos[1].index);
    CHECK(infos[0].kind == "provision");
  }
}

TEST_CASE("both paths compute bit-identical limits") {
  struct Case {
    std::string id, index;
    nlohmann::json block;
  };
  const std::vector<Case> cases{{"provision_si_envelope", "SI", envelope_block()},
                                {"provision_sinusoid", "SI", sinusoid_block()}};
  for (const auto& c : cases) {
    std::vector<std::vector<double>> values;
    for (const auto& path : both_paths(c.id, false)) {
      PluginRegistry reg;
      REQUIRE(path.load(reg).status == PluginLoadStatus::loaded);
      auto prov = reg.plugins().front().create_provision();
      prov->configure(config(c.index, c.block));
      std::vector<double> v;
      for (double t : {0.2, 0.35, 0.8, 1.7, 2.0}) v.push_back(prov->limit(t).value);
      values.push_back(v);
    }
    CHECK(values[0] == values[1]);
  }
}

TEST_CASE("broken plugins are reported, through both paths") {
  SECTION("wrong ABI version") {
    for (const auto& path : both_paths("test_wrong_abi", true, &runsafe_builtin::test_wrong_abi)) {
      INFO(path.name);
      PluginRegistry reg;
      const auto& rep = path.load(reg);
      CHECK(rep.status == PluginLoadStatus::abi_mismatch);
      CHECK_THAT(rep.message, Catch::Contains("got 9999") && Catch::Contains("expected " + std::to_string(kPluginAbiVersion)));
      CHECK(reg.plugins().empty());
    }
  }
  SECTION("missing factory entry") {
    for (const auto& path : both_paths("test_missing_entry", true, &runsafe_builtin::test_missing_entry)) {
      INFO(path.name);
      PluginRegistry reg;
      const auto& rep = path.load(reg);
      CHECK(rep.status == PluginLoadStatus::missing_entry);
      CHECK_THAT(rep.message, Catch::Contains("create_provision"));
      CHECK(rep.info.name == "test-missing-entry");
      CHECK(reg.plugins().empty());
    }
  }
  SECTION("a plugin of the old (ABI 1-3) handshake is an ABI mismatch naming its version") {
    PluginRegistry reg;
    const auto& rep = reg.load_file(kTestPluginDir / "runsafe_test_old_abi.so");
    CHECK(rep.status == PluginLoadStatus::abi_mismatch);
    CHECK_THAT(rep.message, Catch::Contains("got 3") && Catch::Contains("older host"));
  }
  SECTION("no descriptor entry: not a runsafe plugin") {
    for (const auto& path : both_paths("test_no_entry", true, &runsafe_builtin::test_no_entry)) {
      INFO(path.name);
      PluginRegistry reg;
      const auto& rep = path.load(reg);
      CHECK(rep.status == PluginLoadStatus::missing_entry);
      CHECK_THAT(rep.message, Catch::Contains("runsafe_plugin_descriptor"));
      CHECK(reg.plugins().empty());
    }
  }
  SECTION("throwing factory: failed to initialise, exception caught at the boundary") {
    for (const auto& path :
         both_paths("test_throwing_factory", true, &runsafe_builtin::test_throwing_factory)) {
      INFO(path.name);
      PluginRegistry reg;
      const auto& rep = path.load(reg);
      CHECK(rep.status == PluginLoadStatus::init_failed);
      CHECK_THAT(rep.message, Catch::Contains("deliberate failure"));
      CHECK(reg.plugins().empty());
    }
  }
}

TEST_CASE("exceptions inside a plugin come back as status + message, through both paths") {
  for (const auto& path : both_paths("test_throwing_limit", true, &runsafe_builtin::test_throwing_limit)) {
    INFO(path.name);
    PluginRegistry reg;
    const auto& rep = path.load(reg);
    REQUIRE(rep.status == PluginLoadStatus::loaded);
    auto prov = reg.plugins().front().create_provision();
    ProvisionConfig c;
    c.limit_json = R"({"refuse": true})";
    // std::invalid_argument thrown in the plugin: the same type and message on the host side.
    CHECK_THROWS_AS(prov->configure(c), std::invalid_argument);
    CHECK_THROWS_WITH(prov->configure(c), "limit.refuse: deliberately refused by test-throwing-limit");
    c.limit_json = "{}";
    CHECK_NOTHROW(prov->configure(c));
    // A non-standard exception (throw 42) never unwinds into the host either.
    CHECK_THROWS_WITH(prov->limit(0.8), Catch::Contains("unknown exception from plugin code"));
    CHECK_THROWS_WITH(call_plugin("plugin 'test-throwing-limit': limit", [&] { return prov->limit(0.8); }),
                      "plugin 'test-throwing-limit': limit: unknown exception from plugin code");
  }
}

TEST_CASE("the descriptor: one entry, plain data, kind functions present") {
  PluginRegistry reg;
  REQUIRE(reg.load_file(kPluginDir / "runsafe_provision_si_envelope.so").status == PluginLoadStatus::loaded);
  const PluginDescriptor& d = reg.plugins().front().descriptor();
  CHECK(d.abi_version == kPluginAbiVersion);
  CHECK(d.size == sizeof(PluginDescriptor));
  CHECK(std::string(d.kind) == "provision");
  CHECK(std::string(d.name) == "si-envelope");
  CHECK(d.provision != nullptr);
  CHECK(d.vehicle == nullptr);
  CHECK(std::string(reg.plugins().front().label()).find("runsafe_provision_si_envelope.so") != std::string::npos);
  PluginRegistry vreg;
  REQUIRE(vreg.load_file(kPluginDir / "runsafe_vehicle_rigid_rocking.so").status == PluginLoadStatus::loaded);
  const Plugin& v = vreg.plugins().front();
  CHECK(v.descriptor().vehicle != nullptr);
  auto model = v.create_vehicle("{}");
  CHECK(model->name() == "rigid-rocking");
  CHECK_FALSE(model->parameters().empty());
  CHECK_THROWS_AS(v.create_vehicle(R"({"no_such_parameter": 1})"), std::invalid_argument);
  CHECK_THROWS_WITH(v.create_vehicle(R"({"no_such_parameter": 1})"), Catch::Contains("unknown parameter"));
  CHECK_THROWS_WITH(v.create_provision(), Catch::Contains("not a provision plugin"));
}

TEST_CASE("not found and could-not-open carry the reason") {
  PluginRegistry reg;
  CHECK(reg.load_file("/nonexistent/runsafe_nothing.so").status == PluginLoadStatus::not_found);
  const fs::path dir = fs::temp_directory_path() / "runsafe_test_plugins_open";
  fs::create_directories(dir);
  {
    std::ofstream(dir / "bogus.so") << "not an ELF file\n";
  }
  const auto& rep = reg.load_file(dir / "bogus.so");
  CHECK(rep.status == PluginLoadStatus::open_failed);
  CHECK_THAT(rep.message, Catch::Contains("bogus.so"));  // dlerror names the file
  CHECK(to_string(PluginLoadStatus::open_failed) == std::string("could not open"));
  fs::remove_all(dir);
}

TEST_CASE("one bad plugin never stops the others") {
  const fs::path dir = fs::temp_directory_path() / "runsafe_test_plugins_mixed";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "aaa_bogus.so") << "garbage";
  for (const char* f : {"runsafe_test_wrong_abi.so", "runsafe_test_missing_entry.so",
                        "runsafe_test_throwing_factory.so"})
    fs::copy_file(kTestPluginDir / f, dir / f);
  fs::copy_file(kPluginDir / "runsafe_provision_si_envelope.so", dir / "zzz_envelope.so");
  PluginRegistry reg;
  reg.load_directory(dir);
  REQUIRE(reg.reports().size() == 5);
  CHECK(reg.reports()[0].status == PluginLoadStatus::open_failed);
  CHECK(reg.reports()[4].status == PluginLoadStatus::loaded);
  REQUIRE(reg.plugins().size() == 1);
  CHECK(reg.find("si-envelope", "provision") != nullptr);
  // A second plugin of the same name is reported and not used.
  reg.add_builtin(*builtin("provision_si_envelope"));
  CHECK(reg.reports().back().status == PluginLoadStatus::duplicate);
  CHECK(reg.plugins().size() == 1);
  fs::remove_all(dir);
}

TEST_CASE("a missing directory yields one not_found report") {
  PluginRegistry reg;
  reg.load_directory("/nonexistent/plugins");
  REQUIRE(reg.reports().size() == 1);
  CHECK(reg.reports()[0].status == PluginLoadStatus::not_found);
}

TEST_CASE("exceptions from plugin code become runsafe::Error") {
  CHECK_THROWS_AS(call_plugin("x", []() -> int { throw std::runtime_error("boom"); }), Error);
  CHECK_THROWS_WITH(call_plugin("ctx", []() -> int { throw std::invalid_argument("bad"); }), "ctx: bad");
  PluginRegistry reg;
  reg.add_builtin(*builtin("provision_si_envelope"));
  auto p = reg.plugins().front().create_provision();
  auto block = envelope_block();
  block["values"][2] = -1.0;
  CHECK_THROWS_WITH(p->configure(config("SI", block)), Catch::Contains("limit.values[2]"));
  block = envelope_block();
  block["colour"] = "red";
  CHECK_THROWS_WITH(p->configure(config("SI", block)), Catch::Contains("limit.colour: unknown key"));
  CHECK_THROWS_WITH(p->configure(config("PV", envelope_block())), Catch::Contains("compares SI"));
}

TEST_CASE("search path: explicit directories first, without duplicates") {
  const auto sp = PluginRegistry::search_path({kPluginDir, kPluginDir});
  REQUIRE(!sp.empty());
  CHECK(sp.front() == fs::weakly_canonical(kPluginDir));
  CHECK(std::count(sp.begin(), sp.end(), fs::weakly_canonical(kPluginDir)) == 1);
}

TEST_CASE("table plugin: stated interpolation, exact points, never extrapolated") {
  PluginRegistry reg;
  reg.add_builtins();
  auto env = reg.find("si-envelope")->create_provision();
  env->configure(config("SI", envelope_block()));
  CHECK(env->limit(0.5).value == 60.0);
  CHECK(env->limit(0.75).value == Approx(70.0).epsilon(1e-14));
  CHECK(env->limit(1.5).value == Approx(90.0).epsilon(1e-14));
  CHECK(env->limit(0.2).applicable);
  CHECK(env->limit(2.0).applicable);
  CHECK_FALSE(env->limit(0.19).applicable);
  CHECK_FALSE(env->limit(2.01).applicable);
  CHECK_THAT(env->limit(2.5).reason, Catch::Contains("never extrapolated"));

  auto pv = reg.find("pv-table")->create_provision();
  auto block = envelope_block();
  block["teq_s"] = {0.2, 2.0};
  block["values"] = {10.0, 30.0};
  block["interpolation"] = "log-log";
  pv->configure(config("PV", block));
  // log-log: at the geometric mean of the periods the value is the geometric mean of the limits.
  CHECK(pv->limit(std::sqrt(0.2 * 2.0)).value == Approx(std::sqrt(10.0 * 30.0)).epsilon(1e-12));
  block["teq_s"] = {0.2, 0.2};
  CHECK_THROWS_WITH(pv->configure(config("PV", block)), Catch::Contains("strictly increasing"));
}

TEST_CASE("sinusoid plugin: Eq. 2.4 amplitude and the closed-form SI match the kernel's SI") {
  PluginRegistry reg;
  reg.add_builtins();
  auto prov = reg.find("si-sinusoid")->create_provision();
  ProvisionConfig c = config("SI", sinusoid_block());
  prov->configure(c);
  const double teq = 0.8;
  const LimitEvaluation lim = prov->limit(teq);
  REQUIRE(lim.applicable);
  const double omega = 2.0 * std::numbers::pi / teq;
  const double alpha = 0.75 / 1.5;  // alpha_rule: ratio
  const double amp = 9.80665 * alpha * std::sqrt(1.0 + (omega / 3.0) * (omega / 3.0));
  double a_reported = 0.0;
  for (const auto& q : lim.intermediates)
    if (q.name == "A") a_reported = q.value;
  CHECK(a_reported == Approx(amp).epsilon(1e-13));

  // Independent check of the closed form: a long sinusoid of amplitude A, with a smooth 30 s
  // onset so the transient is small, through the kernel's exact-SDOF SI evaluator. The steady
  // state of every oscillator is reached well before the end (decay time 1/(h·ωn) ≤ 8 s).
  const double dt = 0.005;
  const std::size_t n = static_cast<std::size_t>(240.0 / dt);
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    const double ramp = t < 30.0 ? 0.5 * (1.0 - std::cos(std::numbers::pi * t / 30.0)) : 1.0;
    a[i] = amp * ramp * std::sin(omega * t);
  }
  SiDefinition def;
  def.spectrum = SpectrumKind::PSV;
  def.damping = 0.05;
  def.normalisation = SiNormalisation::per_range;
  const double si_kernel = SiEvaluator(def, dt)(a).display_value();
  INFO("closed form " << lim.value << " cm/s, time domain " << si_kernel << " cm/s");
  CHECK(lim.value == Approx(si_kernel).epsilon(0.01));
}

TEST_CASE("sinusoid plugin: parameter validation names the field") {
  PluginRegistry reg;
  reg.add_builtins();
  auto prov = reg.find("si-sinusoid")->create_provision();
  auto b = sinusoid_block();
  b["i0_over_m"] = {{"value", 2.0}, {"unit", "m^2"}, {"status", "sourced"}, {"source", "x"}};
  CHECK_THROWS_WITH(prov->configure(config("SI", b)), Catch::Contains("exactly one of"));
  b = sinusoid_block();
  b["hg_star"]["status"] = "assumption";
  CHECK_THROWS_WITH(prov->configure(config("SI", b)), Catch::Contains("limit.hg_star.alternatives"));
  b = sinusoid_block();
  b["b"]["unit"] = "mm";
  CHECK_THROWS_WITH(prov->configure(config("SI", b)), Catch::Contains("limit.b.unit"));
}
