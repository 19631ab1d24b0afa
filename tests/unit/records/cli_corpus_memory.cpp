// Strong-motion record readers: every third-party record (dt, npts, PGA, metadata against the
// source's own table, data/records/README.md) and a corpus of malformed inputs written here (never
// copies of the records), each with the expected message and line. Shipped records
// (data/records/) always run; records that may not be redistributed are read from ../shared and
// their cases are CTest skips without it.
// This file: the CLI on records, the fuzz seed corpus, and the allocation count of a read.
#include <algorithm>
#include <array>
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <iterator>
#include <malloc.h>
#include <new>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>

#include "runsafe/error.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/records.hpp"
#include "test_files.hpp"  // read_file
#include "test_support.hpp"
#include "record_checks.hpp"  // with its using-declarations

// ---------------------------------------------------------------------------------------------
// CLI: runsafe spectrum FILE --format X --component NS
// ---------------------------------------------------------------------------------------------

namespace {
/// Runs a command, returns its exit status and stdout.
std::pair<int, std::string> run_cli(const std::string& args) {
  const std::string cmd = fmt::format("\"{}\" {} 2>&1", RUNSAFE_CLI, args);
  std::FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}
}  // namespace

TEST_CASE("CLI: spectrum reads an AT2 with --format and --component") {
  const auto at2 = record("chinohills2008_peer_ngawest2/RSN8883_14383980_13849360.AT2");
  auto [rc, out] = run_cli(fmt::format("spectrum \"{}\" --format peer-at2 --component NS --json", at2.string()));
  INFO(out);
  CHECK(rc == 0);
  CHECK(out.find("\"format\": \"peer-at2\"") != std::string::npos);
  CHECK(out.find("\"samples\": 16396") != std::string::npos);
  CHECK(out.find(runsafe::sha256_file(at2)) != std::string::npos);
}

TEST_CASE("CLI: spectrum reads a K-NET file with --format and --component") {
  RUNSAFE_REQUIRE_SHARED();
  const auto knet = shared_record("knet_aomori2018_aom008/AOM0081801241951.NS");
  auto [rc2, out2] = run_cli(fmt::format("spectrum \"{}\" --format knet --component NS", knet.string()));
  INFO(out2);
  CHECK(rc2 == 0);
  // PGA printed to 3 decimals in gal: the header's Max. Acc.
  CHECK(out2.find("PGA          36.185 gal") != std::string::npos);
  CHECK(out2.find("13800 samples, dt = 0.01 s") != std::string::npos);

  // Wrong component of a single-component file: input error (exit 3) naming the file.
  auto [rc3, out3] = run_cli(fmt::format("spectrum \"{}\" --format knet --component EW", knet.string()));
  INFO(out3);
  CHECK(rc3 == 3);
  CHECK(out3.find("holds 'NS'") != std::string::npos);
  CHECK(out3.find(knet.string()) != std::string::npos);
}

TEST_CASE("fuzz seed corpus: every seed is a valid record of its format") {
  // The seeds in tests/fuzz/corpus/<format>/ are synthetic; a broken seed would only fuzz errors.
  const auto root = runsafe::test::source_path("tests/fuzz/corpus");
  std::size_t n = 0;
  for (const auto& dir : std::filesystem::directory_iterator(root)) {
    const std::string fmt_name = dir.path().filename().string();
    // Only the record formats (the corpus also seeds the batch, trace and YAML fuzzers).
    const auto formats = runsafe::record_formats();
    if (fmt_name != "auto" && std::find(formats.begin(), formats.end(), fmt_name) == formats.end()) continue;
    for (const auto& f : std::filesystem::directory_iterator(dir.path())) {
      INFO(f.path().string());
      RecordOptions o;
      o.format = fmt_name;
      if (fmt_name == "eqsig-txt" || f.path().filename() == "eqsig.txt") o.unit = AccelUnit::mps2;
      if (f.path().filename() == "one_col.txt") o.dt = 0.01;
      // Plain seeds without a unit comment need the unit from the caller (no silent default).
      if (f.path().filename() == "one_col.txt" || f.path().filename() == "two_col.txt") o.unit = AccelUnit::gal;
      // parse_record, like the fuzzer: some synthetic seeds use a dt outside read_record's
      // plausible range (K-NET at 4 Hz), which read_record refuses by design.
      const std::string bytes = runsafe::test::read_file(f.path());
      CHECK_NOTHROW(runsafe::parse_record(bytes, f.path().string(), o));
      if (fmt_name != "auto" && fmt_name != "plain")
        CHECK(runsafe::detect_record_format(f.path()) == fmt_name);
      ++n;
    }
  }
  CHECK(n >= 10);
}

// ---- Memory: a record is read with one copy of its bytes and its samples written once. ----
// Every allocation of this executable is counted (live bytes and their peak, by the allocator's
// usable size), so the test measures what a reader holds at its peak, not the process's RSS.
// The sanitizers replace operator new themselves: there the counter is left out (a real skip).
#ifndef RUNSAFE_SANITIZE_BUILD
namespace {
std::atomic<std::size_t> g_live{0}, g_peak{0};
void* counted(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  const std::size_t live = g_live += malloc_usable_size(p);
  std::size_t peak = g_peak.load();
  while (live > peak && !g_peak.compare_exchange_weak(peak, live)) {
  }
  return p;
}
void uncounted(void* p) noexcept {
  if (!p) return;
  g_live -= malloc_usable_size(p);
  std::free(p);
}
}  // namespace

void* operator new(std::size_t n) { return counted(n); }
void* operator new[](std::size_t n) { return counted(n); }
void operator delete(void* p) noexcept { uncounted(p); }
void operator delete[](void* p) noexcept { uncounted(p); }
void operator delete(void* p, std::size_t) noexcept { uncounted(p); }
void operator delete[](void* p, std::size_t) noexcept { uncounted(p); }

namespace {
// Peak bytes held above the level at the start while `f` runs.
template <class F>
std::size_t peak_bytes(F&& f) {
  const std::size_t base = g_live.load();
  g_peak = base;
  f();
  return g_peak.load() - base;
}
}  // namespace
#endif

TEST_CASE("records are read with one copy of the bytes, samples written once (allocation count)", "[records][memory]") {
#ifdef RUNSAFE_SANITIZE_BUILD
  RUNSAFE_SKIP("the sanitizers replace operator new, so this build cannot count allocations; the Release suite runs it");
#else
  const std::size_t n = 200000;
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("runsafe_mem_{}", ::getpid());
  std::filesystem::create_directories(dir);
  // A two-column plain record and a design-motion CSV of n samples each.
  std::string plain = "# t [s], acc [gal]\n", design = fmt::format(
      "# runsafe design motion\n# format: runsafe-motion-csv/1\n# units: time s, acceleration gal\n# dt: 0.01\n"
      "# samples: {}\nt_s,acc_gal\n", n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 100.0 * std::sin(0.01 * static_cast<double>(i));
    plain += fmt::format("{:.2f} {:.6f}\n", 0.01 * static_cast<double>(i), a);
    design += fmt::format("{:.2f},{:.6f}\n", 0.01 * static_cast<double>(i), a);
  }
  const auto pfile = dir / "rec.txt", dfile = dir / "G_L1_1.csv";
  std::ofstream(pfile, std::ios::binary) << plain;
  std::ofstream(dfile, std::ios::binary) << design;
  const std::size_t samples = n * sizeof(double);
  // What a reader needs: the file's bytes once, the samples once (the time column too for a
  // two-column file), and small change for names and messages. Reading through a string stream
  // (the former plain-text reader) holds the bytes 3-4 times and fails this bound.
  const std::size_t slack = 256u << 10;
  std::size_t got = 0;
  got = peak_bytes([&] {
    const Motion m = runsafe::read_record(pfile, {});
    CHECK(m.size() == n);
  });
  INFO("plain record: peak " << got << " bytes for a file of " << plain.size() << " bytes, " << n << " samples");
  CHECK(got <= plain.size() + 2 * samples + slack);
  got = peak_bytes([&] {
    const Motion m = runsafe::read_motion_csv(dfile);
    CHECK(m.size() == n);
  });
  INFO("design-motion CSV: peak " << got << " bytes for a file of " << design.size() << " bytes");
  CHECK(got <= design.size() + samples + slack);
  std::filesystem::remove_all(dir);
#endif
}
