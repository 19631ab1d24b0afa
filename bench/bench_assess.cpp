// Assessment speed: one assess() from a warm engine (new T_eq uncached, and cached), and a cold
// `runsafe check` process including plugin loading (spawned directly, no shell).
// Targets (issue 4): warm assessment of a new T_eq < 5 ms for 3 motions of 4,000 points;
// cold CLI < 100 ms. Run: build/bench/bench_assess
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "ground_fixture.hpp"  // tests/support: the fixture ground-class writer
#include "runsafe/demo.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"

namespace fs = std::filesystem;
using namespace runsafe;

namespace {

// A ground class "GB" with 3 synthetic motions of 4,000 points (demo motion variants), written
// with the kernel's CSV writer (the tests' ground_fixture.hpp). Benchmark data only.
fs::path bench_ground_dir() {
  const fs::path dir = fs::temp_directory_path() / "runsafe_bench_ground";
  if (fs::exists(dir / "GB.yaml")) return dir;
  test::GroundClassFixture g{"GB",        "benchmark", "benchmark", "benchmark", "benchmark",
                             "benchmark", {},          "benchmark data: scaled demo motion"};
  for (int k = 1; k <= 3; ++k) {
    const Motion d = demo_motion();
    std::vector<double> s(d.samples().begin(), d.samples().begin() + 4000);
    for (auto& x : s) x *= 0.8 + 0.2 * k;
    g.motions.emplace_back("M" + std::to_string(k), Motion(s, d.dt()));
  }
  test::write_ground_class(dir, g);
  return dir;
}

EngineOptions options(bool cache) {
  EngineOptions o;
  o.ground_dir = bench_ground_dir();
  o.provisions_dir = fs::path(RUNSAFE_SOURCE_DIR) / "provisions";
  o.cache_responses = cache;
  return o;
}

AssessmentRequest request(double teq) {
  AssessmentRequest r;
  r.ground_class = "GB";
  r.level = "L1";
  r.teq_s = teq;
  return r;
}

void BM_AssessWarmNewTeq(benchmark::State& state) {
  Engine engine(options(false));
  engine.assess(request(0.5));  // warm: plugins bound, motions loaded, SI bank built
  int i = 0;
  for (auto _ : state) {
    const Verdict v = engine.assess(request(0.3 + 0.001 * (i++ % 1000)));
    if (v.status == VerdictStatus::error) state.SkipWithError(v.message.c_str());
    benchmark::DoNotOptimize(v.response);
  }
}
BENCHMARK(BM_AssessWarmNewTeq)->Unit(benchmark::kMillisecond);

void BM_AssessWarmCached(benchmark::State& state) {
  Engine engine(options(true));
  engine.assess(request(0.8));
  for (auto _ : state) {
    const Verdict v = engine.assess(request(0.8));
    benchmark::DoNotOptimize(v.response);
  }
}
BENCHMARK(BM_AssessWarmCached)->Unit(benchmark::kMillisecond);

void BM_TraceJson(benchmark::State& state) {
  Engine engine(options(true));
  const Verdict v = engine.assess(request(0.8));
  for (auto _ : state) benchmark::DoNotOptimize(to_json(v.trace));
}
BENCHMARK(BM_TraceJson)->Unit(benchmark::kMicrosecond);

// Cold processes, each timed the same way in one run so that their ratio is meaningful on a
// loaded machine: `runsafe --version` (process start, dynamic linking, static initialisers) and
// `runsafe check` on the synthetic class GB and on the shipped G3 (the README's default job)
// including plugin discovery, dlopen, YAML, hashing, the motions and the assessment. The
// counter process_cpu_ms is the CPU time of the process (user + system); the CLI is found next
// to this build's bench/ directory or via $RUNSAFE_CLI.
fs::path cli_path() {
  return std::getenv("RUNSAFE_CLI") ? fs::path(std::getenv("RUNSAFE_CLI"))
                                    : executable_directory().parent_path() / "cli" / "runsafe";
}

// Runs the CLI itself (posix_spawn, no shell: a shell's own start-up would be counted into every
// figure and flatten their ratios) with stdout and stderr to /dev/null; returns its exit status
// and adds its user + system time (wait4) to `cpu_s`.
int spawn_cli(const fs::path& cli, const std::vector<std::string>& args, const std::string& env_add,
              double& cpu_s) {
  std::vector<std::string> env_s;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "RUNSAFE_NO_CACHE=", 17) != 0 && std::strncmp(*e, "RUNSAFE_CACHE_DIR=", 18) != 0)
      env_s.emplace_back(*e);
  env_s.push_back(env_add);
  std::vector<char*> envp, argv;
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::string prog = cli.string();
  argv.push_back(prog.data());
  std::vector<std::string> a = args;
  for (auto& x : a) argv.push_back(x.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int err = posix_spawn(&pid, prog.c_str(), &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (err != 0) return -1;
  int status = 0;
  rusage u{};
  if (wait4(pid, &status, 0, &u) != pid) return -1;
  cpu_s += static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Cold means the response cache too (runsafe/response_cache.hpp): RUNSAFE_NO_CACHE=1 (an older
// CLI without the cache ignores it). `warm_cache`: a private cache directory, filled by one
// untimed run first, as a second check of the same request finds it.
void run_process(benchmark::State& state, const std::vector<std::string>& args, bool warm_cache = false) {
  const fs::path cli = cli_path();
  if (!fs::exists(cli)) {
    state.SkipWithError("runsafe CLI not found (set RUNSAFE_CLI)");
    return;
  }
  const fs::path cache = fs::temp_directory_path() / "runsafe_bench_assess_cache";
  std::error_code ec;
  fs::remove_all(cache, ec);
  const std::string env = warm_cache ? "RUNSAFE_CACHE_DIR=" + cache.string() : "RUNSAFE_NO_CACHE=1";
  double cpu = 0.0;
  const int rc0 = warm_cache ? spawn_cli(cli, args, env, cpu) : 0;
  if (rc0 < 0 || rc0 > 2) {
    state.SkipWithError(("runsafe " + args.front() + " failed").c_str());
    return;
  }
  cpu = 0.0;
  for (auto _ : state) {
    const int rc = spawn_cli(cli, args, env, cpu);
    if (rc < 0 || rc > 2) state.SkipWithError(("runsafe " + args.front() + " failed").c_str());
  }
  state.counters["process_cpu_ms"] = 1e3 * cpu / static_cast<double>(state.iterations());
  const char* path = std::getenv("RUNSAFE_KERNEL_PATH");
  state.SetLabel(std::string(warm_cache ? "cached responses" : "cache off") + ", kernel path " +
                 (path && *path ? path : "automatic"));
}

void BM_ColdCliVersion(benchmark::State& state) { run_process(state, {"--version"}); }
BENCHMARK(BM_ColdCliVersion)->Unit(benchmark::kMillisecond)->Iterations(20);

void BM_ColdCliCheck(benchmark::State& state) {
  run_process(state, {"check", "--ground", "GB", "--teq", "0.8", "--ground-dir", bench_ground_dir().string(), "-q"});
}
BENCHMARK(BM_ColdCliCheck)->Unit(benchmark::kMillisecond)->Iterations(20);

const std::vector<std::string> kCheckG3 = {"check", "--ground", "G3", "--level", "L1", "--teq", "0.8", "-q"};
void BM_ColdCliCheck_G3(benchmark::State& state) { run_process(state, kCheckG3); }
BENCHMARK(BM_ColdCliCheck_G3)->Unit(benchmark::kMillisecond)->Iterations(20);

// The same request again with the response cache of an earlier run (the responses read back).
void BM_ColdCliCheck_G3_CachedResponses(benchmark::State& state) {
  run_process(state, kCheckG3, true);
}
BENCHMARK(BM_ColdCliCheck_G3_CachedResponses)->Unit(benchmark::kMillisecond)->Iterations(20);

// A second `runsafe nomogram` (all classes, default grid) of the same data, and a first one.
std::vector<std::string> nomogram_args() {
  return {"nomogram", "-q", "--svg", (fs::temp_directory_path() / "runsafe_bench_nomogram.svg").string()};
}
void BM_CliNomogram_CachedResponses(benchmark::State& state) { run_process(state, nomogram_args(), true); }
BENCHMARK(BM_CliNomogram_CachedResponses)->Unit(benchmark::kMillisecond)->Iterations(5)->UseRealTime();
void BM_CliNomogram_Cold(benchmark::State& state) { run_process(state, nomogram_args()); }
BENCHMARK(BM_CliNomogram_Cold)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
