// The vehicle plugin's batch entries (ABI 5: VehicleFunctions::batch_width / simulate_batch)
// through the host's plugin objects, and an ABI 4 plugin (its table ends after simulate), built in
// and as a module file: it still loads, runs one simulation at a time and derives the same
// numbers as the batched car.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "batch_inputs.hpp"
#include "multibody.hpp"
#include "runsafe/builtin_plugins.hpp"
#include "runsafe/derive.hpp"
#include "runsafe/derive_job.hpp"
#include "runsafe/plugin.hpp"

using namespace runsafe;
using runsafe::test::ramped_sine;
using runsafe::test::same_bits;

namespace {

const PluginDescriptor* multibody_descriptor() {
  for (const BuiltinPlugin* p : builtin_plugins()) {
    const PluginDescriptor* d = p->descriptor();
    if (d && d->kind == std::string("vehicle") && d->name == std::string("multibody")) return d;
  }
  return nullptr;
}

// The table an ABI 4 plugin exports: the four entries only, in an object of exactly that size
// (an overread by the host is caught by the sanitizer build's redzones).
struct VehicleFunctionsAbi4 {
  decltype(VehicleFunctions::create) create;
  decltype(VehicleFunctions::destroy) destroy;
  decltype(VehicleFunctions::describe) describe;
  decltype(VehicleFunctions::simulate) simulate;
};
static_assert(sizeof(VehicleFunctionsAbi4) == offsetof(VehicleFunctions, batch_width));

VehicleFunctionsAbi4 abi4_table{};
PluginDescriptor abi4_descriptor{};

// The multibody plugin's own functions, dressed as an ABI 4 plugin.
const PluginDescriptor* abi4_multibody() {
  const PluginDescriptor* d = multibody_descriptor();
  if (!d) return nullptr;
  abi4_table = {d->vehicle->create, d->vehicle->destroy, d->vehicle->describe, d->vehicle->simulate};
  abi4_descriptor = *d;
  abi4_descriptor.abi_version = 4;
  abi4_descriptor.vehicle = reinterpret_cast<const VehicleFunctions*>(&abi4_table);
  return &abi4_descriptor;
}

void check_same(const VehicleResult& a, const VehicleResult& b) {
  REQUIRE(a.criteria.size() == b.criteria.size());
  for (std::size_t c = 0; c < a.criteria.size(); ++c) {
    CHECK(a.criteria[c].name == b.criteria[c].name);
    CHECK(same_bits(a.criteria[c].peak, b.criteria[c].peak));
    CHECK(same_bits(a.criteria[c].time_of_peak, b.criteria[c].time_of_peak));
    CHECK(a.criteria[c].history.size() == b.criteria[c].history.size());
  }
  CHECK(same_bits(a.max_ratio, b.max_ratio));
  CHECK(a.governing == b.governing);
  CHECK(a.stopped_early == b.stopped_early);
  CHECK(a.overturned == b.overturned);
  CHECK(a.steps == b.steps);
}

}  // namespace

TEST_CASE("vehicle plugin batch: the multibody car batches through the ABI, an ABI 4 plugin runs one at a time") {
  REQUIRE(multibody_descriptor() != nullptr);
  PluginRegistry reg, old;
  const BuiltinPlugin now_plugin{"multibody", &multibody_descriptor};
  const BuiltinPlugin old_plugin{"multibody_abi4", &abi4_multibody};
  REQUIRE(reg.add_builtin(now_plugin).status == PluginLoadStatus::loaded);
  const auto& rep = old.add_builtin(old_plugin);
  INFO(rep.message);
  REQUIRE(rep.status == PluginLoadStatus::loaded);  // the previous ABI still loads
  CHECK(old.plugins().front().abi_version() == 4);
  const auto batched = reg.find("multibody", "vehicle")->create_vehicle("{}");
  const auto single = old.find("multibody", "vehicle")->create_vehicle("{}");
  CHECK(batched->batch_width() == static_cast<std::size_t>(mb_lane_count(mb_resolved_lane_path())));
  CHECK(single->batch_width() == 1);

  // runs of two steps, one with histories, more than one batch of lanes
  std::vector<RailMotion> rails;
  std::vector<VehicleRunOptions> opts;
  for (int r = 0; r < 7; ++r) {
    RailMotion m;
    m.dt = r == 3 ? 0.005 : 0.01;
    m.acceleration = ramped_sine(0.5 + 0.4 * r, 0.8 + 0.1 * r, m.dt, 4.0 + r % 3);
    VehicleRunOptions o;
    o.stop_at_ratio = r % 2 ? 1.0 : 0.0;
    o.keep_histories = r == 5;
    rails.push_back(std::move(m));
    opts.push_back(o);
  }
  const auto a = batched->simulate_batch(rails, opts);
  const auto b = single->simulate_batch(rails, opts);
  REQUIRE(a.size() == rails.size());
  REQUIRE(b.size() == rails.size());
  for (std::size_t r = 0; r < rails.size(); ++r) {
    INFO("run " << r);
    const VehicleResult one = batched->simulate(rails[r], opts[r]);
    check_same(a[r], one);
    check_same(b[r], one);
  }
  CHECK(a[5].criteria.front().history.size() == rails[5].acceleration.size());
  CHECK_THROWS_AS(batched->simulate_batch(rails, std::span<const VehicleRunOptions>(opts).first(2)), std::invalid_argument);
  rails[1].acceleration.assign(1, 0.0);  // the plugin's refusal comes back as its exception
  CHECK_THROWS_AS(batched->simulate_batch(rails, opts), std::invalid_argument);
}

namespace {

// A derivation through `single` run one at a time against the same derivation through `batched`
// (the multibody car in SIMD lanes, governing-criterion runs included): the same points to the bit.
void check_same_derivation(std::shared_ptr<const VehicleModel> single, std::shared_ptr<const VehicleModel> batched) {
  // two short motions (the search does not care about their length)
  std::vector<Motion> motions = {Motion(ramped_sine(0.6, 1.1, 0.01, 12.0), 0.01), Motion(ramped_sine(0.4, 0.7, 0.01, 12.0), 0.01)};
  const std::vector<std::string> labels = {"a", "b"};
  DeriveOptions o;
  o.teq = {0.4, 1.1};
  o.si.normalisation = SiNormalisation::per_range;
  o.search.max_jump = 3.0;  // the shipped multibody editions' search
  o.search.rel_tol = 2e-3;
  o.search.probe_above = {1.05, 1.2};
  o.threads = 2;
  o.governing = vehicle_governing_fn(single);
  const Derivation ref = derive_limits(motions, labels, vehicle_ratio_fn(single), o);
  DeriveOptions ob = o;
  ob.vehicle_batch = vehicle_batch_fn(batched);
  const Derivation d = derive_limits(motions, labels, vehicle_ratio_fn(batched), ob);
  REQUIRE(d.points.size() == ref.points.size());
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    INFO("point " << i);
    CHECK(same_bits(d.points[i].k, ref.points[i].k));
    CHECK(same_bits(d.points[i].si_limit, ref.points[i].si_limit));
    CHECK(d.points[i].status == ref.points[i].status);
    CHECK(d.points[i].vehicle_runs == ref.points[i].vehicle_runs);
    CHECK(!d.points[i].governing.empty());
    CHECK(d.points[i].governing == ref.points[i].governing);
  }
}

}  // namespace

TEST_CASE("vehicle plugin batch: a derivation through the ABI 4 plugin equals the batched one") {
  PluginRegistry reg, old;
  const BuiltinPlugin now_plugin{"multibody", &multibody_descriptor};
  const BuiltinPlugin old_plugin{"multibody_abi4", &abi4_multibody};
  REQUIRE(reg.add_builtin(now_plugin).status == PluginLoadStatus::loaded);
  REQUIRE(old.add_builtin(old_plugin).status == PluginLoadStatus::loaded);
  check_same_derivation(old.find("multibody", "vehicle")->create_vehicle("{}"),
                        reg.find("multibody", "vehicle")->create_vehicle("{}"));
}

TEST_CASE("vehicle plugin batch: an ABI 4 module file loads, runs one at a time and derives the same points") {
  // plugins/test_vehicle_abi4: the multibody car's code behind an ABI 4 descriptor and table
  PluginRegistry mod, reg;
  const auto& rep = mod.load_file(RUNSAFE_TEST_ABI4_PLUGIN);
  INFO(rep.message);
  REQUIRE(rep.status == PluginLoadStatus::loaded);
  const Plugin* p = mod.find("multibody-abi4", "vehicle");
  REQUIRE(p != nullptr);
  CHECK_FALSE(p->builtin());
  CHECK(p->abi_version() == 4);
  const BuiltinPlugin now_plugin{"multibody", &multibody_descriptor};
  REQUIRE(reg.add_builtin(now_plugin).status == PluginLoadStatus::loaded);
  const std::shared_ptr<const VehicleModel> single = p->create_vehicle("{}");
  const std::shared_ptr<const VehicleModel> batched = reg.find("multibody", "vehicle")->create_vehicle("{}");
  CHECK(single->batch_width() == 1);
  CHECK(single->describe() == batched->describe());
  // simulate_batch of an ABI 4 module: one simulate() after the other, each equal to the car's
  std::vector<RailMotion> rails(3);
  std::vector<VehicleRunOptions> opts(3);
  for (int r = 0; r < 3; ++r) {
    rails[r].dt = 0.01;
    rails[r].acceleration = ramped_sine(0.8 + 0.5 * r, 0.9, 0.01, 5.0);
    opts[r].stop_at_ratio = r == 1 ? 1.0 : 0.0;
  }
  const auto a = single->simulate_batch(rails, opts);
  REQUIRE(a.size() == rails.size());
  for (std::size_t r = 0; r < rails.size(); ++r) {
    INFO("run " << r);
    check_same(a[r], batched->simulate(rails[r], opts[r]));
  }
  check_same_derivation(single, batched);
}
