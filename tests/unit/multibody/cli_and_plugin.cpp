// Planar multibody vehicle (plugin "multibody"): static equilibrium against hand statics,
// linearised modes against an independent M/K assembly, energy conservation, step convergence,
// the rigid limit against rigid-rocking, the quasi-static effective CG height, the sinusoidal
// limit curve's shape, the vehicle file reader and the plugin interface.
// This file: runsafe vehicle-curve and simulate, and the model through the plugin interface.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "linear_modes.hpp"
#include "multibody.hpp"
#include "sinusoid_curve.hpp"
#include "rigid_rocking.hpp"
#include "test_files.hpp"  // read_file, write_file
#include "model_helpers.hpp"

using namespace runsafe;
using std::numbers::pi;

TEST_CASE("runsafe vehicle-curve writes the curve as CSV and SVG") {
  const auto dir =
      std::filesystem::temp_directory_path() / fmt::format("runsafe-curve-{}", ::getpid());
  std::filesystem::create_directories(dir);
  const std::string prefix = (dir / "curve").string();
  const std::string cmd = fmt::format(
      "\"{}\" vehicle-curve --f-min 0.5 --f-max 2 --points 3 --duration 8 --ramp 1 --rel-tol 0.05 "
      "--out \"{}\" > \"{}\" 2>&1",
      RUNSAFE_CLI, prefix, (dir / "out.txt").string());
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream csv(prefix + ".csv");
  std::string line, header;
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    if (line.rfind("#", 0) == 0) continue;
    if (header.empty()) {
      header = line;
      continue;
    }
    ++rows;
    CHECK(line.find(",ok,") != std::string::npos);
  }
  CHECK(header.rfind("frequency_hz,lift_limit_mps2", 0) == 0);
  CHECK(rows == 3);
  const std::string s = test::read_file(prefix + ".svg");
  CHECK(s.find("wheel lift 25 mm") != std::string::npos);
  CHECK(s.find("lateral wheel/rail displacement 70 mm") != std::string::npos);
  const std::string bad = fmt::format(
      "\"{}\" vehicle-curve --f-min 2 --f-max 1 --out \"{}\" > /dev/null 2>&1", RUNSAFE_CLI, prefix);
  CHECK(WEXITSTATUS(std::system(bad.c_str())) == 3);
  std::filesystem::remove_all(dir);
}

TEST_CASE("multibody through the plugin interface: criteria, early stop, thread safety") {
  const auto model = make_multibody_model("{}", vehicles_dir());
  CHECK(model->name() == "multibody");
  const RailMotion r = sine(3.0, 1.0, 0.01, 10.0);
  const VehicleResult full = model->simulate(r, {});
  REQUIRE(full.criteria.size() == 2);
  CHECK(full.criteria[0].name == "wheel_lift");
  CHECK(full.criteria[1].name == "lateral_wheel_rail_displacement");
  CHECK(full.not_modelled.empty());
  VehicleRunOptions o;
  o.stop_at_ratio = 0.5 * full.max_ratio;
  const VehicleResult early = model->simulate(r, o);
  CHECK(early.stopped_early);
  CHECK(early.steps < full.steps);
  // identical results from another thread (immutable model, no shared state)
  VehicleResult other;
  std::thread t([&] { other = model->simulate(r, {}); });
  t.join();
  CHECK(other.max_ratio == full.max_ratio);
  CHECK_THROWS_AS(model->simulate(RailMotion{{1.0}, {}, {}, 0.01}, {}), std::invalid_argument);
}

TEST_CASE("runsafe simulate writes histories, the figure and the cross-section sketch") {
  const auto dir =
      std::filesystem::temp_directory_path() / fmt::format("runsafe-sim-{}", ::getpid());
  std::filesystem::create_directories(dir);
  const std::string prefix = (dir / "sim").string();
  const std::string cmd = fmt::format(
      "\"{}\" simulate --vehicle multibody --ground G3 --teq 0.8 --scale 1.5 "
      "--out \"{}\" > \"{}\" 2>&1",
      RUNSAFE_CLI, prefix, (dir / "out.txt").string());
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream csv(prefix + ".csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header.rfind("time_s,rail_acceleration_mps2,rail_displacement_m,car_body_roll_rad", 0) ==
        0);
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  CHECK(rows > 1000);
  std::ifstream sec(prefix + "-section.svg");
  const std::string s = test::read_file(prefix + ".svg");
  CHECK(s.find("limit 25") != std::string::npos);  // the lift limit is drawn [mm]
  CHECK(s.find("limit \u221270") != std::string::npos);  // a true minus sign, as on the axis
  CHECK(sec.good());
  // --motion reads the project's own design-motion file: the same motion as --ground G3 --index 0
  // gives the same histories, number for number
  const std::string prefix2 = (dir / "sim2").string();
  const std::string cmd2 = fmt::format(
      "\"{}\" simulate --vehicle multibody --motion \"{}/ground_classes/motions/G3_L1_1.csv\" "
      "--teq 0.8 --scale 1.5 --out \"{}\" > \"{}\" 2>&1",
      RUNSAFE_CLI, RUNSAFE_SOURCE_DIR, prefix2, (dir / "out2.txt").string());
  REQUIRE(std::system(cmd2.c_str()) == 0);
  CHECK(test::read_file(prefix + ".csv") == test::read_file(prefix2 + ".csv"));
  CHECK(test::read_file((dir / "out2.txt").string()).find("G3_L1_1.csv") != std::string::npos);
  // a damaged design-motion file is an error naming the file and line, not a silent pass
  {
    std::string bad_csv = test::read_file(std::string(RUNSAFE_SOURCE_DIR) + "/ground_classes/motions/G3_L1_1.csv");
    const auto at = bad_csv.find('\n', bad_csv.find("t_s,acc_gal")) + 1;
    bad_csv.insert(at, "0.0,abc\n");
    test::write_file(dir / "bad.csv", bad_csv);
    const std::string cmd3 = fmt::format(
        "\"{}\" simulate --motion \"{}\" --teq 0.8 --out \"{}\" > \"{}\" 2>&1", RUNSAFE_CLI,
        (dir / "bad.csv").string(), (dir / "sim3").string(), (dir / "out3.txt").string());
    CHECK(WEXITSTATUS(std::system(cmd3.c_str())) == 3);
    CHECK(test::read_file((dir / "out3.txt").string()).find("bad.csv") != std::string::npos);
    CHECK(!std::filesystem::exists(dir / "sim3.csv"));
  }
  // bad input: both sources, or neither
  const std::string bad =
      fmt::format("\"{}\" simulate --teq 0.8 --out \"{}\" > /dev/null 2>&1", RUNSAFE_CLI, prefix);
  CHECK(std::system(bad.c_str()) != 0);
  std::filesystem::remove_all(dir);
}
