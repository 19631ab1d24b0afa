// The catalogue's rows for texts runsafe quotes from outside itself (kernel/src/report/
// messages_system.cpp, issue 22): libyaml's syntax errors, yaml-cpp's node errors, the C library's
// strerror texts and the output writer's refusals; and several replay causes joined by "; ". Each
// English row is checked against the outside text itself (libyaml's library, yaml-cpp's exception
// classes, std::strerror); the messages are made with the real loaders and writer, recognised,
// rebuilt to the byte, and their Japanese has no "(英語)" left.
#include <catch2/catch.hpp>
#include <dlfcn.h>
#include <yaml-cpp/exceptions.h>
#include <yaml.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <tuple>

#include "../report_fixture.hpp"
#include "catalogue_row.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/error.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/output_file.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

// The English template of catalogue row `id` (the text message_text gives without arguments).
std::string english_of(const std::string& id) { return message_text(id, {}, Language::en); }

// `text` (after a "file:line: " or field prefix) is row `id`, rebuilt to the byte; its Japanese.
std::string japanese(const std::string& text, const std::string& id) {
  INFO(text);
  (void)test::rebuilt_row(text, id);
  const std::string ja = translate_message(text, Language::ja);
  INFO(ja);
  CHECK(ja.find("(英語)") == std::string::npos);
  CHECK(translate_message(text, Language::en) == text);
  return ja;
}

// The broken copy of a shipped edition: `from` replaced by `to`; the loader's error.
std::string edition_error(const fs::path& dir, const std::string& from, const std::string& to) {
  std::string t = test::read_file(test::source_path("provisions/rtri-2006-si-envelope.yaml"));
  const auto at = t.find(from);
  REQUIRE(at != std::string::npos);
  t.replace(at, from.size(), to);
  test::write_file(dir / "e.yaml", t);
  return test::thrown_message<Error>([&] { (void)load_edition(dir / "e.yaml"); });
}

}  // namespace

TEST_CASE("outside texts: every libyaml row is libyaml's own text, byte for byte", "[report][messages]") {
  // The library the kernel is linked with (found by one of its symbols, not by a path).
  Dl_info info{};
  REQUIRE(dladdr(reinterpret_cast<void*>(&yaml_parser_initialize), &info) != 0);
  REQUIRE(info.dli_fname != nullptr);
  const std::string lib = test::read_file(info.dli_fname);
  int rows = 0;
  for (const auto& id : message_ids())
    if (id.rfind("yaml.p.", 0) == 0 || id.rfind("yaml.c.", 0) == 0) {
      const std::string en = english_of(id);
      INFO(id << ": " << en);
      CHECK(lib.find(en + '\0') != std::string::npos);  // a whole C string of the library
      CHECK(message_text(id, {}, Language::ja) != en);
      ++rows;
    }
  CHECK(rows >= 60);
}

TEST_CASE("outside texts: libyaml's syntax errors in Japanese, the line and the context kept",
          "[report][messages]") {
  const fs::path dir = test::temp_dir("yaml-syntax-ja");
  const std::string e = (dir / "e.yaml").string();
  // An unclosed bracket: the problem, and the construct that began at line 10.
  const std::string open = edition_error(dir, "year: 2006", "year: [2006");
  CHECK_THAT(open, Catch::Contains("not valid YAML: did not find expected ',' or ']' (while parsing a flow sequence "
                                   "that starts at line 10)"));
  CHECK_THAT(japanese(open, "yaml.invalid_context"),
             Catch::Contains("：YAML として正しくない：あるべき ',' または ']' がない（10 行目に始まるフロー形式のリスト"
                             "（［…］）の解析中）"));
  // A value after a value on one line; a character no token starts with; a tab in the indentation.
  CHECK_THAT(japanese(edition_error(dir, "year: 2006", "year: 2006: 7"), "yaml.invalid"),
             Catch::Contains("YAML として正しくない：この位置ではマップの値（': ' の後）は書けない"));
  CHECK_THAT(japanese(edition_error(dir, "year: 2006", "year: @2006"), "yaml.invalid_context"),
             Catch::Contains("YAML として正しくない：どのトークンも始められない文字がある（10 行目に始まる次のトークンの"
                             "読み取り中）"));
  // An unclosed quote runs to the next key: libyaml then misses a key of the mapping.
  CHECK_THAT(japanese(edition_error(dir, "year: 2006", "year: \"2006"), "yaml.invalid_context"),
             Catch::Contains("YAML として正しくない：あるべきキーがない（") &&
                 Catch::Contains("行目に始まるブロック形式のマップの解析中）"));
  // A libyaml text the catalogue does not know stays English, marked (a made-up one: the rule).
  CHECK(translate_message(e + ":3: not valid YAML: some new libyaml words", Language::ja) ==
        e + ":3：YAML として正しくない：(英語) some new libyaml words");
  fs::remove_all(dir);
}

TEST_CASE("outside texts: yaml-cpp's node errors are its exceptions' own texts, in Japanese", "[report][messages]") {
  const YAML::Mark at;
  const std::map<std::string, std::string> made = {
      {"yamlcpp.bad_conversion", YAML::BadConversion(at).msg},
      {"yamlcpp.invalid_node", YAML::ErrorMsg::INVALID_NODE},
      {"yamlcpp.invalid_scalar", YAML::InvalidScalar(at).msg},
      {"yamlcpp.key_not_found_key", YAML::KeyNotFound(at, std::string("teq_s")).msg},
      {"yamlcpp.bad_dereference", YAML::BadDereference().msg},
      {"yamlcpp.bad_subscript_key", YAML::BadSubscript(at, std::string("limit")).msg},
      {"yamlcpp.bad_pushback", YAML::BadPushback().msg},
      {"yamlcpp.bad_insert", YAML::BadInsert().msg},
      {"yamlcpp.bad_file_named", YAML::BadFile("x.yaml").msg}};
  for (const auto& [id, text] : made) (void)japanese("e.yaml:4: " + text, id);
  CHECK(japanese(YAML::KeyNotFound(at, std::string("teq_s")).msg, "yamlcpp.key_not_found_key") == "キー teq_s がない");
}

TEST_CASE("outside texts: strerror of the common errno values in Japanese, others marked", "[report][messages]") {
  const std::map<std::string, int> errnos = {
      {"ENOENT", ENOENT}, {"EACCES", EACCES}, {"EPERM", EPERM},   {"EISDIR", EISDIR},   {"ENOTDIR", ENOTDIR},
      {"ELOOP", ELOOP},   {"ENAMETOOLONG", ENAMETOOLONG},         {"ENOSPC", ENOSPC},   {"EDQUOT", EDQUOT},
      {"EROFS", EROFS},   {"EMFILE", EMFILE}, {"ENFILE", ENFILE}, {"EEXIST", EEXIST},   {"EXDEV", EXDEV},
      {"EBUSY", EBUSY},   {"ETXTBSY", ETXTBSY}, {"EIO", EIO},     {"EFBIG", EFBIG},     {"ENOMEM", ENOMEM},
      {"EINVAL", EINVAL}, {"EAGAIN", EAGAIN}, {"ENXIO", ENXIO}};
  int rows = 0;
  for (const auto& id : message_ids())
    if (id.rfind("errno.", 0) == 0) {
      const auto it = errnos.find(id.substr(6));
      REQUIRE(it != errnos.end());
      CHECK(english_of(id) == std::strerror(it->second));  // the C library's own text
      ++rows;
    }
  CHECK(rows == static_cast<int>(errnos.size()));
  // The real path: an output into a folder that does not exist, a file under a file.
  const fs::path dir = test::temp_dir("errno-ja");
  const std::string missing =
      test::thrown_message<Error>([&] { write_output_file((dir / "none/out.txt").string(), "x"); });
  INFO(missing);
  CHECK_THAT(missing, Catch::EndsWith(": No such file or directory"));
  CHECK_THAT(japanese(missing, "output.cannot_write"), Catch::EndsWith("：ファイルまたはディレクトリがない"));
  test::write_file(dir / "plain", "x");
  const std::string under = test::thrown_message<Error>([&] { write_output_file((dir / "plain/out.txt").string(), "x"); });
  CHECK_THAT(japanese(under, "output.cannot_write"), Catch::EndsWith("：ディレクトリではない"));
  const std::string into_dir = test::thrown_message<Error>([&] { write_output_file(dir.string(), "x"); });
  CHECK(japanese(into_dir, "output.cannot_write") == "'" + dir.string() + "' に書き込めない：ディレクトリである");
  // An errno the table does not have: its English kept, marked.
  const std::string other = "cannot write 'x': " + std::string(std::strerror(EHOSTUNREACH));
  CHECK(translate_message(other, Language::ja) ==
        "'x' に書き込めない：(英語) " + std::string(std::strerror(EHOSTUNREACH)));
  fs::remove_all(dir);
}

TEST_CASE("replay causes, several joined: each translated, joined by the Japanese separator", "[report][messages]") {
  test::Fixture fx;
  const fs::path dir = test::temp_dir("ja-replay-causes");
  fs::copy(test::source_path("provisions"), dir / "eds", fs::copy_options::recursive);
  fs::copy(fx.ground, dir / "gc", fs::copy_options::recursive);
  const std::string data =
      fmt::format("--builtin-plugins --provisions '{}' --ground-dir '{}'", (dir / "eds").string(), (dir / "gc").string());
  const std::string trace = (dir / "t.json").string();
  const auto run = [&](const std::string& args) {
    return test::run(fmt::format("{} {} 2>&1 >/dev/null", test::cli(), args), false);
  };
  REQUIRE(run(fmt::format("check {} --edition rtri-2006-si-envelope --ground G3 --teq 0.8 --json '{}' -q", data, trace))
              .code <= 1);
  // Two causes: the limit at 0.8 s and the ground-class file.
  const auto edit = [](const fs::path& f, const std::string& from, const std::string& to) {
    std::string t = test::read_file(f);
    const auto at = t.find(from);
    REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    test::write_file(f, t);
  };
  edit(dir / "eds/rtri-2006-si-envelope.yaml", ", 77.6994,", ", 70.0,");
  std::string g3 = test::read_file(dir / "gc/G3.yaml");
  test::write_file(dir / "gc/G3.yaml", g3 + "\n# edited\n");
  const auto en = run(fmt::format("report '{}' {} --md '{}'", trace, data, (dir / "r.md").string()));
  INFO(en.out);
  const std::string first = "edition file rtri-2006-si-envelope.yaml changed: SI_L at T_eq 0.8 s is 70, the trace "
                            "recorded 77.6994; ";
  REQUIRE(en.out.find("report: NOT REPRODUCED: " + first) != std::string::npos);
  const auto ja = run(fmt::format("report '{}' {} --md '{}' --lang ja", trace, data, (dir / "r.md").string()));
  INFO(ja.out);
  CHECK(ja.code == 1);
  CHECK(ja.out.find("report: 再現されない：基準の版のファイル rtri-2006-si-envelope.yaml が変わった：T_eq 0.8 s での "
                    "SI_L は 70（トレースの記録は 77.6994）；") != std::string::npos);
  CHECK(ja.out.find("のファイル G3.yaml が変わった（SHA-256 が異なる）") != std::string::npos);
  CHECK(ja.out.find("(英語)") == std::string::npos);
  // The rule itself: each part known → joined by "；"; a part unknown → the whole marked.
  const std::string a = "runsafe changed: the trace was made with 1.0, this is 1.1";
  const std::string b = "provision plugin changed: recorded x 1, now x 2";
  CHECK(translate_message(a + "; " + b, Language::ja) ==
        translate_message(a, Language::ja) + "；" + translate_message(b, Language::ja));
  CHECK(translate_message("something else; " + b, Language::ja) == "(英語) something else; " + b);
  fs::remove_all(dir);
}

TEST_CASE("derive, motions, vehicle files and bundles take --lang ja: their errors in Japanese, the English as before",
          "[report][messages]") {
  const fs::path dir = test::temp_dir("ja-commands");
  // stderr of the CLI with `args`, in English and in Japanese (the line after "runsafe: error: ").
  const auto error_of = [&](const std::string& args, const std::string& lang) {
    const auto r = test::run(fmt::format("cd '{}' && {} {} {} 2>&1 >/dev/null", dir.string(), test::cli(), args, lang),
                             false);
    CHECK(r.code == 3);
    const std::string prefix = lang.empty() ? "runsafe: error: " : "runsafe: エラー: ";
    INFO(r.out);
    REQUIRE(r.out.rfind(prefix, 0) == 0);
    return r.out.substr(prefix.size(), r.out.find('\n') - prefix.size());
  };
  const auto both = [&](const std::string& args, const std::string& id) {
    const std::string en = error_of(args, "");
    const std::string ja = error_of(args, "--lang ja");
    CHECK(japanese(en, id) == ja);  // the CLI's Japanese is the catalogue's, with no "(英語)"
    return std::make_pair(en, ja);
  };
  const std::string set = test::source_path("motion_sets/paper11.yaml").string();
  auto [en, ja] = both(fmt::format("derive --motions '{}' --vehicle rigid-rocking --part 9/8 --out x.json", set),
                       "derive.part");
  CHECK(en == "--part: expected i/N with 1 <= i <= N (e.g. 2/8), got \"9/8\"");
  CHECK(ja == "--part：1 <= i <= N の i/N を与えること（例 2/8；与えられた値 \"9/8\"）");
  std::tie(en, ja) = both("derive --motions none.yaml --vehicle rigid-rocking --out x.yaml", "motion_set.not_found");
  CHECK(ja == "none.yaml：地震動の組のファイルがない");
  // A motion set with a label twice (the real loader).
  std::string y = test::read_file(set);
  y.replace(y.find("label: chinohills-brea-090"), 26, "label: hachinohe-ns");
  test::write_file(dir / "set.yaml", y);
  std::tie(en, ja) = both("derive --motions set.yaml --vehicle rigid-rocking --out x.yaml", "motion_set.duplicate_label");
  CHECK_THAT(ja, Catch::EndsWith(".label：ラベルの重複"));
  (void)both("motions generate --ground G3 --level L1 --seed 1 --count 0 --out .", "motions.count");
  // Vehicle files (the multibody plugin's reader): unreadable, a wrong schema, an unknown parameter.
  std::tie(en, ja) = both("vehicle-modes --vehicle-config '{\"vehicle_file\": \"none.yaml\"}'", "vehicle.call");
  CHECK(en == "vehicle 'multibody' (--vehicle-config): none.yaml: cannot read the vehicle file");
  CHECK(ja == "車両 'multibody'（--vehicle-config）：none.yaml：車両ファイルを読めない");
  std::string car = test::read_file(test::source_path("vehicles/shinkansen-200-type.yaml"));
  test::write_file(dir / "wrong.yaml", "schema: x\n" + car.substr(car.find('\n', car.find("schema:")) + 1));
  std::tie(en, ja) = both("vehicle-modes --vehicle-config '{\"vehicle_file\": \"wrong.yaml\"}'", "vehicle.call");
  CHECK_THAT(ja, Catch::EndsWith("schema は 'runsafe-vehicle/1' でなければならない（与えられた値 'x'）"));
  std::tie(en, ja) = both("vehicle-modes --vehicle-config '{\"vehicle_file\": \"none.yaml\", \"vehicle_yaml\": \"x\"}'",
                          "vehicle.call");
  CHECK_THAT(ja, Catch::EndsWith("multibody：'vehicle_file' と 'vehicle_yaml' の一方だけを与えること"));
  // A bundle of a file that is no trace: runsafe's words in Japanese, the JSON library's marked.
  test::write_file(dir / "t.json", "schema: x\n");
  ja = error_of("bundle t.json --out b.tar", "--lang ja");
  CHECK_THAT(ja, Catch::Contains("：JSON として正しくない：(英語) [json.exception.parse_error.101]"));
  fs::remove_all(dir);
}
