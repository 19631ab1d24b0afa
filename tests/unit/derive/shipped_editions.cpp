// Derivation, second half: the shipped derived editions re-derive from the command each records
// (provenance.command) on the shipped records (data/records/), whole or at two T_eq; the design
// editions are their envelopes' design curves; the Japanese-type editions say which car they rest on.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "runsafe/derive.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/summary.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

using namespace runsafe;

namespace {

// This file's short names for the shared file helpers (support/test_files.hpp).
const auto& slurp = test::read_file;
std::filesystem::path temp_dir(const std::string& name) { return test::scratch_dir("derive_tmp", name); }

/// `a` and `b` have the same text and the same numbers: every non-numeric character equal, every
/// number equal to within one unit of its last printed digit (integers exactly). A difference
/// beyond that is reported with its line.
void check_same_document(const std::string& a, const std::string& b, const std::string& what) {
  static const std::regex number(R"([-+]?(\d+\.\d*|\.\d+|\d+)([eE][-+]?\d+)?)");
  auto ia = std::sregex_iterator(a.begin(), a.end(), number),
       ib = std::sregex_iterator(b.begin(), b.end(), number);
  const std::sregex_iterator end;
  std::size_t pa = 0, pb = 0, line = 1, numbers = 0;
  for (; ia != end && ib != end; ++ia, ++ib) {
    const auto& ma = *ia;
    const auto& mb = *ib;
    const std::string ta = a.substr(pa, static_cast<std::size_t>(ma.position()) - pa);
    const std::string tb = b.substr(pb, static_cast<std::size_t>(mb.position()) - pb);
    INFO(what << " line " << line << ": text '" << ta << "' vs '" << tb << "'");
    REQUIRE(ta == tb);
    line += static_cast<std::size_t>(std::count(ta.begin(), ta.end(), '\n'));
    const std::string xa = ma.str(), xb = mb.str();
    if (xa != xb) {
      const auto dot = xa.find('.');
      INFO(what << " line " << line << ": number " << xa << " vs " << xb);
      REQUIRE(dot != std::string::npos);  // integers (counts, hashes' digits) must be equal
      const auto e = xa.find_first_of("eE");
      const std::size_t decimals = (e == std::string::npos ? xa.size() : e) - dot - 1;
      const double unit =
          std::pow(10.0, -static_cast<double>(decimals)) *
          (e == std::string::npos ? 1.0 : std::pow(10.0, std::stod(xa.substr(e + 1))));
      CHECK(std::abs(std::stod(xa) - std::stod(xb)) <= 1.0001 * unit);
    }
    ++numbers;
    pa = static_cast<std::size_t>(ma.position() + ma.length());
    pb = static_cast<std::size_t>(mb.position() + mb.length());
  }
  INFO(what << ": the documents differ after line " << line);
  CHECK((ia == end && ib == end));
  CHECK(a.substr(pa) == b.substr(pb));
  CHECK(numbers > 0);
}

/// Runs the `provenance.command` recorded in a shipped edition exactly as written (from a scratch
/// project root whose motion_sets/, data/ and ground_classes/ are the shipped ones) and compares
/// every file it writes with the shipped one.
void rederive(const std::string& name) {
#ifdef RUNSAFE_SANITIZE_BUILD
  RUNSAFE_SKIP(
      "a full derivation (11 motions x 49 T_eq) is too slow under the sanitizers; the "
      "Release suite runs it");
#endif
  const auto shipped_file = test::source_path("provisions/" + name + ".yaml");
  REQUIRE(std::filesystem::exists(shipped_file));
  const auto shipped = load_edition(shipped_file);
  std::string command;
  for (const auto& [k, v] : shipped.provenance)
    if (k == "command") command = v;
  INFO("recorded command: " << command);
  REQUIRE(command.rfind("runsafe derive ", 0) == 0);
  for (const char* bad : {"/work", "/home", "/tmp", "../shared", "/usr"})
    CHECK(command.find(bad) == std::string::npos);
  const auto root = temp_dir("rederive-" + name);
  for (const char* d : {"motion_sets", "data", "ground_classes"})
    std::filesystem::create_directory_symlink(test::source_path(d), root / d);
  std::filesystem::create_directories(root / "provisions");
  std::filesystem::create_directories(root / "docs/derived");
  const std::string run = "cd '" + root.string() + "' && '" RUNSAFE_CLI "'" +
                          command.substr(std::string("runsafe").size()) + " > /dev/null";
  REQUIRE(std::system(run.c_str()) == 0);
  // every file the command wrote (edition, CSV, report, SVG) equals the shipped one
  std::size_t files = 0;
  for (const char* d : {"provisions", "docs/derived"})
    for (const auto& f : std::filesystem::directory_iterator(root / d)) {
      const auto rel = std::filesystem::relative(f.path(), root);
      INFO(rel.string());
      REQUIRE(std::filesystem::exists(test::source_path(rel.string())));
      check_same_document(slurp(test::source_path(rel.string())), slurp(f.path()), rel.string());
      ++files;
    }
  CHECK(files == 4);
}

}  // namespace

TEST_CASE("the shipped SI_L edition re-derives from its recorded command") {
  rederive("rtri-2006-si-envelope");
}

TEST_CASE("the shipped PV_L edition re-derives from its recorded command") {
  rederive("rtri-2006-pv-alternative");
}

// The second reading of the paper's PV (the structure's relative velocity, issue 21 item 5).
TEST_CASE("the shipped relative-velocity PV_L edition re-derives from its recorded command") {
  rederive("rtri-2006-pv-relative");
  const auto e = load_edition(test::source_path("provisions/rtri-2006-pv-relative.yaml"));
  CHECK(e.response.pv_velocity == PvVelocity::relative);
}

namespace {

// The rows of a derivation CSV keyed by "motion,teq".
std::map<std::string, std::string> csv_rows(const std::string& text) {
  std::map<std::string, std::string> rows;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const auto c1 = line.find(',');
    const auto c2 = line.find(',', c1 + 1);
    rows[line.substr(0, c2)] = line;
  }
  return rows;
}

// Re-derives two T_eq of a shipped multibody edition with its recorded command (the grid
// replaced by `grid`, two points) and compares those rows of the CSV with the shipped CSV, number
// by number, and the edition's limit values at those T_eq with the shipped edition's.
void rederive_multibody_points(const std::string& name, const std::string& grid2,
                               const std::array<double, 2>& teq) {
#ifdef RUNSAFE_SANITIZE_BUILD
  RUNSAFE_SKIP(
      "multibody simulations under ASan/UBSan at -O1 are several times slower: even two T_eq of "
      "the 11 motions take minutes; the Release suite runs this check");
#endif
  const auto shipped_file = test::source_path("provisions/" + name + ".yaml");
  REQUIRE(std::filesystem::exists(shipped_file));
  const auto shipped = load_edition(shipped_file);
  CHECK(shipped.status == DataStatus::derived);
  std::string command;
  for (const auto& [k, v] : shipped.provenance)
    if (k == "command") command = v;
  INFO("recorded command: " << command);
  REQUIRE(command.find("--vehicle multibody") != std::string::npos);
  const std::string grid = " --teq-min 0.1 --teq-max 2.5 --teq-step 0.05";
  const auto at = command.find(grid);
  REQUIRE(at != std::string::npos);
  command.replace(at, grid.size(), grid2);
  const auto root = temp_dir("rederive-points-" + name);
  for (const char* d : {"motion_sets", "data", "ground_classes"})
    std::filesystem::create_directory_symlink(test::source_path(d), root / d);
  // a copy, not a link: the vehicles directory resolves to its real path, which must lie below
  // the scratch root for the edition to name the model's default car
  std::filesystem::copy(test::source_path("vehicles"), root / "vehicles");
  std::filesystem::create_directories(root / "provisions");
  std::filesystem::create_directories(root / "docs/derived");
  // the sensitivity study the command's --sensitivity names (its report shows it)
  for (const char* f : {"sensitivity-multibody", "sensitivity-japanese-type"})
    for (const char* ext : {".md", ".svg"})
      std::filesystem::copy_file(test::source_path(std::string("docs/derived/") + f + ext),
                                 root / "docs/derived" / (std::string(f) + ext));
  // The model's default car ('{}') is read from the vehicles directory; naming the scratch root's
  // makes it lie below the edition's data root, as the project's own does in a re-derivation there.
  const std::string run = "cd '" + root.string() + "' && RUNSAFE_VEHICLES_DIR='" + (root / "vehicles").string() +
                          "' '" RUNSAFE_CLI "'" +
                          command.substr(std::string("runsafe").size()) + " --quiet > /dev/null";
  REQUIRE(std::system(run.c_str()) == 0);
  const auto fresh = csv_rows(slurp(root / ("docs/derived/" + name + ".csv")));
  const auto ship = csv_rows(slurp(test::source_path("docs/derived/" + name + ".csv")));
  REQUIRE(fresh.size() == 22);  // 11 motions x 2 T_eq
  for (const auto& [key, row] : fresh) {
    INFO(key);
    REQUIRE(ship.count(key) == 1);
    check_same_document(ship.at(key), row, name + ".csv " + key);
  }
  // the edition's own numbers: the lower envelope over the 11 motions at each re-derived T_eq
  const auto edition = load_edition(root / ("provisions/" + name + ".yaml"));
  CHECK(edition.response.index == shipped.response.index);
  // basis.vehicle_file is the command's own output, as shipped (the car's file and hash; for the
  // coach's '{}' config the model's default car, vehicles/manchester-coach.yaml)
  CHECK(edition.basis_vehicle_file == shipped.basis_vehicle_file);
  CHECK(edition.basis_vehicle_file_sha256 == shipped.basis_vehicle_file_sha256);
  const auto a = nlohmann::json::parse(shipped.limit_json), b = nlohmann::json::parse(edition.limit_json);
  REQUIRE(b["teq_s"].size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const double t = b["teq_s"][i].get<double>();
    INFO("T_eq " << t);
    CHECK(t == teq[i]);
    const auto& ta = a["teq_s"];
    const auto j = static_cast<std::size_t>(std::find(ta.begin(), ta.end(), t) - ta.begin());
    REQUIRE(j < ta.size());
    CHECK(b["values"][i].get<double>() == a["values"][j].get<double>());
  }
}

}  // namespace

TEST_CASE("the shipped multibody SI_L edition: two T_eq re-derived equal its rows") {
  rederive_multibody_points("rtri-2006-si-envelope-multibody",
                            " --teq-min 1.5 --teq-max 2.5 --teq-step 1", {1.5, 2.5});
}

// The PV edition comes from the same derivation as the SI one, but its own recorded command
// (--index pv) must re-derive its own numbers; other T_eq than the SI test's (a short and a long one).
TEST_CASE("the shipped multibody PV_L edition: two T_eq re-derived equal its rows") {
  rederive_multibody_points("rtri-2006-pv-alternative-multibody",
                            " --teq-min 0.5 --teq-max 2 --teq-step 1.5", {0.5, 2.0});
}

TEST_CASE("the shipped multibody relative-velocity PV_L edition: two T_eq re-derived equal its rows") {
  rederive_multibody_points("rtri-2006-pv-relative-multibody",
                            " --teq-min 1 --teq-max 2.5 --teq-step 1.5", {1.0, 2.5});
}

// The two PV readings differ only in the velocity whose peak is taken: the vehicle runs, so the
// limit magnifications k, and SI of the crest are the same at every point (what lets the stability
// study compose k x PV_rel for a criterion derived once, scripts/stability-compare.py).
TEST_CASE("the absolute and relative PV editions share k and the crest SI, and differ in PV") {
  for (const std::string v : {"", "-multibody", "-japanese-type"}) {
    const std::string abs_name = "rtri-2006-pv-alternative" + v, rel_name = "rtri-2006-pv-relative" + v;
    INFO(abs_name << " vs " << rel_name);
    const auto a = csv_rows(slurp(test::source_path("docs/derived/" + abs_name + ".csv")));
    const auto r = csv_rows(slurp(test::source_path("docs/derived/" + rel_name + ".csv")));
    REQUIRE(a.size() == 11 * 49);
    REQUIRE(r.size() == a.size());
    std::size_t differ = 0;
    for (const auto& [key, row] : a) {
      INFO(key);
      REQUIRE(r.count(key) == 1);
      auto col = [](const std::string& line, int i) {
        std::size_t p = 0;
        for (int c = 0; c < i; ++c) p = line.find(',', p) + 1;
        return line.substr(p, line.find(',', p) - p);
      };
      CHECK(col(row, 2) == col(r.at(key), 2));  // k
      CHECK(col(row, 3) == col(r.at(key), 3));  // si_crest
      differ += col(row, 4) != col(r.at(key), 4);  // pv_crest_cm_s
    }
    CHECK(differ > a.size() * 9 / 10);  // the two readings are different quantities
  }
}

namespace {

// Recomputes two T_eq of a shipped 1999-type sinusoid edition with its recorded command (the grid
// replaced by `grid2`) and compares its limit values at those T_eq with the shipped edition's.
void recompute_sinusoid_points(const std::string& name, const std::string& grid2, const std::array<double, 2>& teq) {
#ifdef RUNSAFE_SANITIZE_BUILD
  RUNSAFE_SKIP("multibody sinusoid searches under ASan/UBSan at -O1 are several times slower; the Release suite runs this check");
#endif
  const auto shipped = load_edition(test::source_path("provisions/" + name + ".yaml"));
  CHECK(shipped.status == DataStatus::reconstructed);
  std::string command;
  for (const auto& [k, v] : shipped.provenance)
    if (k == "command") command = v;
  INFO("recorded command: " << command);
  REQUIRE(command.rfind("runsafe vehicle-curve ", 0) == 0);
  const std::string grid = " --teq-min 0.1 --teq-max 2.5 --teq-step 0.05";
  const auto at = command.find(grid);
  REQUIRE(at != std::string::npos);
  command.replace(at, grid.size(), grid2);
  const auto root = temp_dir("recompute-" + name);
  // outputs go to the scratch root; --like reads the shipped 1999 edition, a vehicle_file the
  // shipped vehicles
  std::filesystem::create_directories(root / "provisions");
  std::filesystem::create_directories(root / "docs/derived");
  std::filesystem::copy(test::source_path("vehicles"), root / "vehicles");  // a copy: see above
  std::filesystem::copy_file(test::source_path("provisions/rtri-1999-si-sinusoid.yaml"),
                             root / "provisions/rtri-1999-si-sinusoid.yaml");
  // The model's default car ('{}') is read from the vehicles directory; naming the scratch root's
  // makes it lie below the edition's data root, as the project's own does in a re-derivation there.
  const std::string run = "cd '" + root.string() + "' && RUNSAFE_VEHICLES_DIR='" + (root / "vehicles").string() +
                          "' '" RUNSAFE_CLI "'" +
                          command.substr(std::string("runsafe").size()) + " > /dev/null";
  REQUIRE(std::system(run.c_str()) == 0);
  const auto fresh = load_edition(root / ("provisions/" + name + ".yaml"));
  CHECK(fresh.title == shipped.title);
  CHECK(fresh.basis_vehicle_file == shipped.basis_vehicle_file);  // written by the command, as shipped
  CHECK(fresh.basis_vehicle_file_sha256 == shipped.basis_vehicle_file_sha256);
  const auto a = nlohmann::json::parse(shipped.limit_json), b = nlohmann::json::parse(fresh.limit_json);
  REQUIRE(b["teq_s"].size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    const double t = b["teq_s"][i].get<double>();
    INFO("T_eq " << t);
    CHECK(t == Approx(teq[i]).margin(1e-12));
    const auto& ta = a["teq_s"];
    const auto j = static_cast<std::size_t>(std::find(ta.begin(), ta.end(), t) - ta.begin());
    REQUIRE(j < ta.size());
    // each limit amplitude is a bisection to 1 % started from the previous frequency's limit, so
    // a shorter grid may land elsewhere within that tolerance
    CHECK(b["values"][i].get<double>() == Approx(a["values"][j].get<double>()).epsilon(0.02));
  }
}

}  // namespace

TEST_CASE("the shipped multibody 1999 sinusoid edition: two T_eq recomputed by its command") {
  recompute_sinusoid_points("rtri-1999-si-sinusoid-multibody", " --teq-min 2 --teq-max 2.5 --teq-step 0.5", {2.0, 2.5});
}

// The Japanese-type car's: its minimum (T_eq 1.1 s, 0.91 Hz, next to the fitted rocking minimum) and a long period.
TEST_CASE("the shipped Japanese-type 1999 sinusoid edition: two T_eq recomputed by its command") {
  recompute_sinusoid_points("rtri-1999-si-sinusoid-japanese-type", " --teq-min 1.1 --teq-max 2.5 --teq-step 1.4",
                            {1.1, 2.5});
}

namespace {

// A design edition is the design curve of its envelope edition and lies under it.
void design_under_envelope(const std::string& envelope, const std::string& design) {
  INFO(design << " vs " << envelope);
  const auto env = load_edition(test::source_path("provisions/" + envelope + ".yaml"));
  const auto des = load_edition(test::source_path("provisions/" + design + ".yaml"));
  const auto a = nlohmann::json::parse(env.limit_json), b = nlohmann::json::parse(des.limit_json);
  REQUIRE(a["values"].size() == b["values"].size());
  CHECK(a["teq_s"] == b["teq_s"]);
  std::vector<double> e;
  for (const auto& v : a["values"]) e.push_back(v.get<double>());
  const DesignCurve d = design_curve(e);
  for (std::size_t i = 0; i < e.size(); ++i) {
    INFO("T_eq " << a["teq_s"][i]);
    CHECK(b["values"][i].get<double>() <= e[i]);
    CHECK(b["values"][i].get<double>() == Approx(d.values[i]).epsilon(1e-5));  // printed to 6 digits
  }
  bool says = false;
  for (const auto& as : des.assumptions) says = says || as.id == "design-curve";
  CHECK(says);
  CHECK(des.status == DataStatus::derived);
}

}  // namespace

TEST_CASE("the shipped multibody design edition lies under its envelope edition and is its design curve") {
  design_under_envelope("rtri-2006-si-envelope-multibody", "rtri-2006-si-design-multibody");
}

// The editions of the Japanese-type car (issue 21 item 6): the coach's checks, other T_eq.
TEST_CASE("the shipped Japanese-type SI_L edition: two T_eq re-derived equal its rows") {
  rederive_multibody_points("rtri-2006-si-envelope-japanese-type",
                            " --teq-min 1 --teq-max 2.5 --teq-step 1.5", {1.0, 2.5});
}

TEST_CASE("the shipped Japanese-type PV_L edition: two T_eq re-derived equal its rows") {
  rederive_multibody_points("rtri-2006-pv-alternative-japanese-type",
                            " --teq-min 0.5 --teq-max 2 --teq-step 1.5", {0.5, 2.0});
}

TEST_CASE("the shipped Japanese-type relative-velocity PV_L edition: two T_eq re-derived equal its rows") {
  rederive_multibody_points("rtri-2006-pv-relative-japanese-type",
                            " --teq-min 0.5 --teq-max 2 --teq-step 1.5", {0.5, 2.0});
}

TEST_CASE("the shipped Japanese-type design edition lies under its envelope edition and is its design curve") {
  design_under_envelope("rtri-2006-si-envelope-japanese-type", "rtri-2006-si-design-japanese-type");
}

// Which car, and that it misses a published target, is said where a reader of the file starts:
// the recorded command, the title, the header and basis.vehicle; the provenance names the vehicle file.
TEST_CASE("the Japanese-type editions name their car and that it misses the published derailment target") {
  for (const std::string name : {"rtri-2006-si-envelope-japanese-type", "rtri-2006-si-design-japanese-type",
                                 "rtri-2006-pv-alternative-japanese-type", "rtri-2006-pv-relative-japanese-type",
                                 "rtri-1999-si-sinusoid-japanese-type"}) {
    INFO(name);
    const auto path = test::source_path("provisions/" + name + ".yaml");
    const auto e = load_edition(path);
    const bool sinusoid = e.year == 1999;  // runsafe vehicle-curve: reconstructed, as the coach's
    CHECK(e.status == (sinusoid ? DataStatus::reconstructed : DataStatus::derived));
    CHECK_THAT(e.title, Catch::Contains("Japanese-type car (vehicles/shinkansen-200-type.yaml"));
    CHECK_THAT(e.title, Catch::Contains("misses the published derailment target of about >= 0.7 Hz and >= 10 cm"));
    // every verdict shows the title (check, report, web page, editions show): it says the car is
    // calibrated, not a manufacturer's data, in English and in the Japanese title
    CHECK_THAT(e.title, Catch::Contains("calibrated to published behaviour, not a manufacturer's data"));
    CHECK_THAT(edition_title(name, e.title, Language::ja, test::source_path("provisions")),
               Catch::Contains("公表された挙動に合わせて較正した値で、メーカーのデータではない"));
    std::string desc, command;
    for (const auto& [k, v] : e.provenance) {
      if (k == "vehicle_description") desc = v;
      if (k == "command") command = v;
    }
    CHECK_THAT(desc, Catch::StartsWith("multibody (shinkansen-200-type)"));
    CHECK_THAT(command, Catch::Contains(R"({"vehicle_file": "vehicles/shinkansen-200-type.yaml"})"));
    // the comment header, down to the recorded command
    std::istringstream in(slurp(path));
    std::string header, line;
    while (std::getline(in, line) && line.rfind('#', 0) == 0) header += line + "\n";
    CHECK_THAT(header, Catch::Contains("misses the published derailment target"));
    CHECK_THAT(header, Catch::Contains("# The car: vehicles/shinkansen-200-type.yaml (\"Japanese-type"));
    // runsafe check / compare show basis.vehicle: it names the car, not only the model
    CHECK(e.basis_vehicle == "multibody 1.1.0 (shinkansen-200-type)");
    // ... and basis.vehicle_file names the very file, by its path below the data root and its hash
    CHECK(e.basis_vehicle_file == "vehicles/shinkansen-200-type.yaml");
    CHECK(e.basis_vehicle_file_sha256 == sha256_file(test::source_path("vehicles/shinkansen-200-type.yaml")));
    // The limit's source and every assumption that names the vehicle model name the car too.
    const std::string text = slurp(path);
    const auto at = text.find("\n  source: \"", text.find("\nlimit:\n"));
    REQUIRE(at != std::string::npos);
    const std::string source = text.substr(at, text.find('\n', at + 1) - at);
    CHECK_THAT(source, Catch::Contains("shinkansen-200-type"));
    for (const auto& a : e.assumptions)
      if (a.text.find("multibody") != std::string::npos) {
        INFO(a.id << ": " << a.text);
        CHECK_THAT(a.text, Catch::Contains("shinkansen-200-type"));
      }
  }
}

// A report figure is written with its report by the same `runsafe derive`: the mean CoVs its
// panels print are the report's. A figure left from an earlier derivation (the design and PV
// multibody figures said 0.175 / 0.256 after the 70° flange re-derivation gave 0.169 / 0.250) fails.
TEST_CASE("every derived report figure prints the mean CoVs of the report beside it") {
  static const std::regex md_cov(R"(Mean coefficient of variation: SI_L ([0-9.]+), PV_L ([0-9.]+))");
  static const std::regex svg_cov(R"(mean CoV ([0-9.]+))");
  std::size_t reports = 0;
  for (const auto& f : std::filesystem::recursive_directory_iterator(test::source_path("docs/derived"))) {
    const std::string name = f.path().filename().string();
    if (name.size() < 10 || name.substr(name.size() - 10) != "-report.md") continue;
    auto svg = f.path();
    svg.replace_extension(".svg");
    INFO(f.path().string());
    REQUIRE(std::filesystem::exists(svg));
    const std::string md = slurp(f.path()), fig = slurp(svg);
    std::smatch m;
    REQUIRE(std::regex_search(md, m, md_cov));
    std::vector<std::string> in_figure;
    for (auto it = std::sregex_iterator(fig.begin(), fig.end(), svg_cov); it != std::sregex_iterator(); ++it)
      in_figure.push_back((*it)[1]);
    std::string printed;
    for (const auto& v : in_figure) printed += " " + v;
    INFO("report: SI_L " << m[1] << ", PV_L " << m[2] << "; figure:" << printed);
    CHECK(in_figure == std::vector<std::string>{m[1], m[2]});
    ++reports;
  }
  CHECK(reports >= 20);
}
