// Plugin guards (issue 10): a plugin that calls exit(0), crashes (SIGSEGV) or hangs must never
// make `check` or `batch` report a pass or exit 0. The CLI runs the deliberately broken modules
// of plugins/test_broken/ through an edition that names them; it must exit 4 and name the plugin
// and its file, and write no output.
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "runsafe/messages.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

using Run = runsafe::test::CliRun;

fs::path work_dir() {
  const fs::path d = fs::path(RUNSAFE_BINARY_DIR) / "tests" / "plugin_guard_tmp";
  fs::create_directories(d);
  return d;
}

// `env` (e.g. "ASAN_OPTIONS=handle_segv=0") and the CLI with `args`, bounded by timeout(1) so a
// guard that fails cannot hang the suite.
// `tag` names the case's files: CTest runs the cases in parallel processes.
Run run_cli(const std::string& tag, const std::string& args, const std::string& env = {}) {
  return runsafe::test::run_cli_command(args, work_dir() / (tag + ".stderr.txt"),
                                        fmt::format("env {} timeout -k 5 60", env));
}

// An edition directory whose default edition uses the provision plugin `plugin` (the fixture
// si-envelope edition with the plugin replaced).
fs::path editions_for(const std::string& tag, const std::string& plugin) {
  const fs::path dir = work_dir() / ("editions-" + tag);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string y =
      runsafe::test::read_file(fs::path(RUNSAFE_SOURCE_DIR) / "tests/data/editions/fixture-si-envelope.yaml");
  const std::string from = "plugin: {name: si-envelope, min_version: \"1.0.0\"}";
  REQUIRE(y.find(from) != std::string::npos);
  y.replace(y.find(from), from.size(), "plugin: {name: " + plugin + ", min_version: \"0.0.1\"}");
  runsafe::test::write_file(dir / "guard.yaml", y);
  runsafe::test::write_file(dir / "defaults.yaml",
                            "schema: runsafe-defaults/1\ndefault_edition: fixture-si-envelope\ndefault_level: L1\n");
  return dir;
}

std::string check_args(const std::string& tag, const std::string& plugin, const std::string& extra = {}) {
  return fmt::format("check --plugin-dir '{}' --provisions '{}' --ground G3 --level L1 --teq 0.8 {}",
                     RUNSAFE_TEST_PLUGIN_DIR, editions_for(tag, plugin).string(), extra);
}

void check_named(const Run& r, const std::string& plugin, const std::string& what) {
  INFO("exit " << r.rc << "\nstdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.rc == 4);
  CHECK(r.out.find("PASS") == std::string::npos);
  CHECK(r.err.find("plugin '" + plugin + "'") != std::string::npos);
  CHECK(r.err.find("runsafe_test_" + std::string(plugin == "test-exit-in-limit" ? "exit"
                                                  : plugin == "test-crash-in-limit" ? "crash"
                                                                                    : "hang") +
                   "_in_limit.so") != std::string::npos);
  CHECK(r.err.find(what) != std::string::npos);
  CHECK(r.err.find("in limit()") != std::string::npos);
}

}  // namespace

TEST_CASE("control: the same edition with a working plugin passes through the guards") {
  const Run r = run_cli("control", fmt::format("check --provisions '{}' --ground G3 --level L1 --teq 0.8",
                                               editions_for("control", "si-envelope").string()));
  INFO(r.err);
  CHECK(r.rc <= 1);  // a decided verdict
  CHECK(r.err.find("no result was produced") == std::string::npos);
}

TEST_CASE("a plugin that calls exit(0) in limit: check exits 4 naming it, never 0") {
  check_named(run_cli("exit", check_args("exit", "test-exit-in-limit")), "test-exit-in-limit", "exit() called");
}

TEST_CASE("a plugin that calls exit(0): batch exits 4 and writes no output") {
  const fs::path dir = work_dir() / "batch-exit";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "in.csv") << "id,T_eq,ground_class,level,edition\nA,0.8,G3,L1,\nB,1.0,G3,L1,\n";
  const Run r = run_cli("batch-exit",
                        fmt::format("batch '{}' --out-csv '{}' --plugin-dir '{}' --provisions '{}' -q",
                                    (dir / "in.csv").string(), (dir / "out.csv").string(), RUNSAFE_TEST_PLUGIN_DIR,
                                    editions_for("batch-exit", "test-exit-in-limit").string()));
  check_named(r, "test-exit-in-limit", "exit() called");
  CHECK_FALSE(fs::exists(dir / "out.csv"));
}

TEST_CASE("a plugin that segfaults in limit: check exits 4 naming it and the signal") {
  // ASan installs its own SIGSEGV handler; the guard under test is the CLI's (docs/plugins.md).
  check_named(run_cli("crash", check_args("crash", "test-crash-in-limit"), "ASAN_OPTIONS=handle_segv=0"),
              "test-crash-in-limit", "SIGSEGV");
}

TEST_CASE("a plugin that hangs in limit: --plugin-timeout ends check with exit 4 naming it") {
  const Run r = run_cli("hang", check_args("hang", "test-hang-in-limit", "--plugin-timeout 1"));
  // Exit 4 with the guard's message: the outer `timeout` (60 s) would give 124 or 137 instead.
  check_named(r, "test-hang-in-limit", "plugin timeout");
}

TEST_CASE("the plugin timeout option takes a number of seconds >= 0") {
  const Run r = run_cli("bad-timeout", check_args("bad-timeout", "si-envelope", "--plugin-timeout=-1"));
  CHECK(r.rc == 3);
  CHECK(r.err.find("--plugin-timeout") != std::string::npos);
}

// Review 6.5, 6.7, 6.11: the loading and creation steps are guarded too, on the CLI's default
// path (no option needed). Each module sits alone in test-plugins-fatal/<name>/.
namespace {
std::string fatal_dir(const std::string& name) {
  return (fs::path(RUNSAFE_BINARY_DIR) / "test-plugins-fatal" / name).string();
}
}  // namespace

TEST_CASE("a plugin that aborts while it is loaded (dlopen): even `runsafe plugins` exits 4 naming the file") {
  for (const std::string cmd : {"plugins", "check --ground G3 --level L1 --teq 0.8"}) {
    const Run r = run_cli("dlopen-" + cmd.substr(0, 5), fmt::format("{} --plugin-dir '{}'", cmd, fatal_dir("abort_in_dlopen")));
    INFO(cmd << "\nexit " << r.rc << "\nstdout: " << r.out << "\nstderr: " << r.err);
    CHECK(r.rc == 4);
    CHECK(r.out.find("PASS") == std::string::npos);
    CHECK(r.err.find("runsafe_test_abort_in_dlopen.so") != std::string::npos);
    CHECK(r.err.find("crashed in dlopen()") != std::string::npos);
    CHECK(r.err.find("SIGABRT") != std::string::npos);
  }
}

TEST_CASE("a plugin that aborts in create_provision: check exits 4 naming it and the call") {
  const fs::path dir = work_dir() / "abort-create";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Run r = run_cli("abort-create",
                        fmt::format("check --plugin-dir '{}' --provisions '{}' --ground G3 --level L1 --teq 0.8",
                                    fatal_dir("abort_in_create"),
                                    editions_for("abort-create", "test-abort-in-create").string()));
  INFO("exit " << r.rc << "\nstdout: " << r.out << "\nstderr: " << r.err);
  CHECK(r.rc == 4);
  CHECK(r.out.find("PASS") == std::string::npos);
  CHECK(r.err.find("plugin 'test-abort-in-create'") != std::string::npos);
  CHECK(r.err.find("runsafe_test_abort_in_create.so") != std::string::npos);
  CHECK(r.err.find("crashed in create_provision()") != std::string::npos);
}

TEST_CASE("a descriptor entry that throws int is caught: the module is reported, other commands work") {
  const Run p = run_cli("throw-desc", fmt::format("plugins --plugin-dir '{}'", fatal_dir("throwing_descriptor")));
  INFO("exit " << p.rc << "\nstdout: " << p.out << "\nstderr: " << p.err);
  CHECK(p.rc == 0);
  CHECK((p.out + p.err).find("threw an exception") != std::string::npos);
  CHECK((p.out + p.err).find("runsafe_test_throwing_descriptor.so") != std::string::npos);
  const Run c = run_cli("throw-desc-check",
                        fmt::format("check --plugin-dir '{}' --ground G3 --level L1 --teq 0.8", fatal_dir("throwing_descriptor")));
  INFO("check exit " << c.rc << "\nstderr: " << c.err);
  CHECK(c.rc <= 1);  // a decided verdict with the shipped plugins
}

TEST_CASE("a plugin that hangs, without a timeout: Ctrl-C or a supervisor's SIGTERM names it") {
  for (const char* sig : {"INT", "TERM"}) {
    const Run r = runsafe::test::run_cli_command(check_args(std::string("hang-") + sig, "test-hang-in-limit"),
                                                 work_dir() / (std::string("hang-") + sig + ".stderr.txt"),
                                                 fmt::format("timeout -s {} -k 5 3", sig));
    INFO(sig << ": exit " << r.rc << "\nstdout: " << r.out << "\nstderr: " << r.err);
    CHECK(r.rc == 124);  // ended by the signal (timeout's status), not by a verdict
    CHECK(r.out.find("PASS") == std::string::npos);
    CHECK(r.err.find("interrupted while plugin 'test-hang-in-limit'") != std::string::npos);
    CHECK(r.err.find("runsafe_test_hang_in_limit.so") != std::string::npos);
    CHECK(r.err.find("was running limit()") != std::string::npos);
  }
}

// Issue 22: the guards' reports follow the command's --lang. They are made from the message
// catalogue (guard.*) before a handler runs; the English is the same text to the byte.
TEST_CASE("the guards' reports in Japanese under --lang ja, the English text unchanged") {
  const std::string crash_so = std::string(RUNSAFE_TEST_PLUGIN_DIR) + "/runsafe_test_crash_in_limit.so";
  const Run en = run_cli("crash-en", check_args("crash-en", "test-crash-in-limit"), "ASAN_OPTIONS=handle_segv=0");
  INFO("stderr: " << en.err);
  const std::string line = "runsafe: error: plugin 'test-crash-in-limit' (" + crash_so +
                           ") crashed in limit() (signal SIGSEGV, invalid memory access); no result was produced "
                           "(plugins are trusted code: docs/plugins.md)\n";
  CHECK(en.err.find(line) != std::string::npos);
  // The English line is the catalogue's row, rebuilt to the byte.
  const std::string text = line.substr(16, line.size() - 17);
  const auto m = runsafe::recognise_message(text);
  REQUIRE(m);
  CHECK(m->id == "guard.crashed");
  CHECK(runsafe::message_text(m->id, m->args) == text);
  const Run ja =
      run_cli("crash-ja", check_args("crash-ja", "test-crash-in-limit", "--lang ja"), "ASAN_OPTIONS=handle_segv=0");
  INFO("stderr: " << ja.err);
  CHECK(ja.rc == 4);
  CHECK(ja.err.find("runsafe: エラー: プラグイン 'test-crash-in-limit' (" + crash_so +
                    ") が limit() で異常終了した（シグナル SIGSEGV、不正なメモリアクセス）。結果は出していない（プラグイン"
                    "は信頼されたコード：docs/plugins.md）\n") != std::string::npos);
  const Run hang = run_cli("hang-ja", check_args("hang-ja", "test-hang-in-limit", "--plugin-timeout 1 --lang ja"));
  INFO("stderr: " << hang.err);
  CHECK(hang.rc == 4);
  CHECK(hang.err.find("の limit() がこの実行に設定したプラグインの制限時間内に戻らなかった。") != std::string::npos);
  const Run exited = run_cli("exit-ja", check_args("exit-ja", "test-exit-in-limit", "--lang ja"));
  INFO("stderr: " << exited.err);
  CHECK(exited.rc == 4);
  CHECK(exited.err.find("runsafe: エラー: プラグイン 'test-exit-in-limit' (") != std::string::npos);
  CHECK(exited.err.find(") が limit() でプロセスを終了した（exit() の呼び出し）。") != std::string::npos);
  for (const Run* r : {&ja, &hang, &exited}) CHECK(r->err.find("no result was produced") == std::string::npos);
}

TEST_CASE("runsafe plugins --lang ja: the load report's statuses and reasons in Japanese, the JSON English") {
  const std::string dir = RUNSAFE_TEST_PLUGIN_DIR;
  const Run en = run_cli("plugins-en", fmt::format("plugins --plugin-dir '{}'", dir));
  const Run ja = run_cli("plugins-ja", fmt::format("plugins --plugin-dir '{}' --lang ja", dir));
  INFO("en: " << en.out << "\nja: " << ja.out << ja.err);
  REQUIRE(en.rc == 0);
  REQUIRE(ja.rc == 0);
  CHECK(en.out.find("load report:\n") != std::string::npos);
  CHECK(en.out.find("  ABI mismatch ") != std::string::npos);
  CHECK(en.out.find("wrong ABI version: got 9999, expected ") != std::string::npos);
  CHECK(ja.out.find("読み込みの記録：\n") != std::string::npos);
  CHECK(ja.out.find("  読み込み済み ") != std::string::npos);
  CHECK(ja.out.find("  ABI の不一致 ") != std::string::npos);
  CHECK(ja.out.find("ABI のバージョンが違う：9999（") != std::string::npos);
  CHECK(ja.out.find("記述子のない古いホスト向けのプラグイン") != std::string::npos);
  CHECK(ja.out.find("プラグインの入口 'runsafe_plugin_descriptor' が '") != std::string::npos);
  CHECK(ja.out.find("load report") == std::string::npos);
  // Every English status and reason of the listing is the catalogue's, except a plugin's own words.
  std::size_t marked = 0;
  for (auto at = ja.out.find("(英語)"); at != std::string::npos; at = ja.out.find("(英語)", at + 1)) ++marked;
  CHECK(marked == 1);  // test-throwing-factory's own exception text
  const Run json = run_cli("plugins-json", fmt::format("plugins --plugin-dir '{}' --lang ja --json", dir));
  CHECK(json.out.find("\"status\": \"ABI mismatch\"") != std::string::npos);
}
