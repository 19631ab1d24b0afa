// bundle: an audit bundle of a reproducing trace verifies from its own data (also with nothing
// installed); a bundle made against altered data reproduces but is reported as differing from the
// installation; members altered or added after bundling, bad signatures and hostile archives (path
// traversal, absolute names, links, directories, duplicates, huge or truncated members, damaged
// headers) are refused before anything is unpacked; signing and trust; the CLI round trip, also
// of a check on user records.
#include <openssl/evp.h>
#include <openssl/pem.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cstring>

#include <nlohmann/json.hpp>

#include "../../kernel/src/bundle/ustar.hpp"
#include "cli_run.hpp"
#include "report_fixture.hpp"
#include "runsafe/bundle.hpp"
#include "../../kernel/src/bundle/ustar.hpp"
#include "runsafe/error.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/report.hpp"

using namespace runsafe;
using runsafe::test::decided;
using runsafe::test::Fixture;
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// A ustar header written independently of the kernel's writer (so that the reader is tested
// against the format, not against itself), for members the writer would refuse to make.
std::string raw_member(const std::string& name, const std::string& data, char type = '0',
                       const std::string& magic = std::string("ustar\0" "00", 8), std::size_t size_field = SIZE_MAX,
                       const std::string& link = {}) {
  char h[512] = {};
  std::memcpy(h, name.data(), std::min<std::size_t>(name.size(), 100));
  std::snprintf(h + 100, 8, "%07o", 0644);
  std::snprintf(h + 108, 8, "%07o", 0);
  std::snprintf(h + 116, 8, "%07o", 0);
  std::snprintf(h + 124, 12, "%011llo", static_cast<unsigned long long>(size_field == SIZE_MAX ? data.size() : size_field));
  std::snprintf(h + 136, 12, "%011o", 0);
  h[156] = type;
  std::memcpy(h + 157, link.data(), std::min<std::size_t>(link.size(), 100));
  std::memcpy(h + 257, magic.data(), std::min<std::size_t>(magic.size(), 8));
  std::memset(h + 148, ' ', 8);
  unsigned sum = 0;
  for (unsigned char c : h) sum += c;
  std::snprintf(h + 148, 8, "%06o", sum);
  std::string out(h, 512);
  out += data;
  out.append((512 - data.size() % 512) % 512, '\0');
  return out;
}

std::string end_blocks() { return std::string(1024, '\0'); }

// The members of a real bundle followed by `extra`, and the end marker.
std::string with_extra(const std::string& bundle, const std::string& extra) {
  return bundle.substr(0, bundle.size() - 1024) + extra + end_blocks();
}

std::string refusal(const std::string& bytes, const BundleVerifyOptions& o) {
  try {
    verify_bundle(bytes, "test.rsb", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(not refused)";
}

// An Ed25519 key pair: the private key file and the public key PEM.
std::string make_key(const fs::path& private_file) {
  EVP_PKEY* k = EVP_PKEY_Q_keygen(nullptr, nullptr, "ED25519");
  REQUIRE(k != nullptr);
  FILE* f = std::fopen(private_file.c_str(), "wb");
  REQUIRE(f != nullptr);
  REQUIRE(PEM_write_PrivateKey(f, k, nullptr, nullptr, 0, nullptr, nullptr) == 1);
  std::fclose(f);
  BIO* b = BIO_new(BIO_s_mem());
  REQUIRE(PEM_write_bio_PUBKEY(b, k) == 1);
  char* data = nullptr;
  const long n = BIO_get_mem_data(b, &data);
  std::string pem(data, static_cast<std::size_t>(n));
  BIO_free(b);
  EVP_PKEY_free(k);
  return pem;
}

struct Bundled {
  Fixture fx;
  Trace trace;
  std::string bytes;
  Bundled() {
    Engine engine(fx.options());
    trace = trace_from_json(to_json(decided(engine).trace));
    bytes = make_bundle(engine, trace);
  }
  BundleVerifyOptions installed() const { return {.engine = fx.options(), .trusted_keys = {}}; }
};

}  // namespace

TEST_CASE("a bundle reproduces from its own data and matches the installed data", "[bundle]") {
  Bundled b;
  CHECK(looks_like_bundle(b.bytes));
  CHECK_FALSE(looks_like_bundle(to_json(b.trace)));
  const BundleVerification v = verify_bundle(b.bytes, "test.rsb", b.installed());
  for (const auto& d : v.replay.differences) UNSCOPED_INFO(d.describe());
  CHECK(v.replay.reproduced);
  CHECK(v.self_check.empty());
  CHECK_FALSE(v.signed_);
  CHECK_FALSE(v.trusted.has_value());
  CHECK(v.ok());
  CHECK(v.replay.replay == b.trace);
  // The edition, defaults.yaml, the class, its index (none in the fixture) and its motions.
  REQUIRE(v.files.size() >= 5);
  for (const auto& f : v.files) {
    INFO(f.member);
    CHECK(f.installed == BundleFileStatus::Installed::identical);
  }
}

TEST_CASE("a bundle verifies where none of its data is installed", "[bundle]") {
  Bundled b;
  const auto empty = runsafe::test::temp_dir("bundle-empty");
  BundleVerifyOptions o = b.installed();
  o.engine.provisions_dir = empty / "provisions";  // nothing there
  o.engine.ground_dir = empty / "ground";
  const BundleVerification v = verify_bundle(b.bytes, "test.rsb", o);
  CHECK(v.replay.reproduced);
  CHECK(v.ok());
  for (const auto& f : v.files) CHECK(f.installed == BundleFileStatus::Installed::absent);
  CHECK(fs::is_empty(empty));  // and the verifier wrote nothing there
  fs::remove_all(empty);
}

TEST_CASE("a bundle of altered data reproduces but differs from the installed data", "[bundle]") {
  // The crafted edition folder of the issue: a copy of the shipped editions with the default one
  // edited. The bundle made against it replays (it carries that edition), and verify says that its
  // edition is not the verifier's.
  Fixture fx;
  const auto crafted = fx.root / "crafted";
  fs::copy(fx.provisions, crafted, fs::copy_options::recursive);
  // The default edition names its car (basis.vehicle_file) below its data root, the folder that
  // holds the edition folder: the crafted folder's root gets the shipped cars beside it.
  fs::copy(runsafe::test::source_path("vehicles"), fx.root / "vehicles", fs::copy_options::recursive);
  EngineOptions eo = fx.options();
  eo.provisions_dir = crafted;
  std::string edition_file;
  {
    Engine probe(eo);
    edition_file = probe.editions().at(probe.editions().default_edition()).file.filename().string();
  }
  runsafe::test::write_file(crafted / edition_file,
                            runsafe::test::read_file(crafted / edition_file) + "# crafted after the fact\n");
  Engine engine(eo);
  const Trace t = decided(engine).trace;
  const std::string bytes = make_bundle(engine, t);
  const BundleVerification v = verify_bundle(bytes, "test.rsb", {.engine = fx.options(), .trusted_keys = {}});
  CHECK(v.replay.reproduced);
  CHECK_FALSE(v.ok());
  std::size_t differ = 0;
  for (const auto& f : v.files)
    if (f.installed == BundleFileStatus::Installed::differs) {
      ++differ;
      CHECK(f.member == "data/provisions/" + edition_file);
    }
  CHECK(differ == 1);
}

TEST_CASE("a trace that does not reproduce is not bundled", "[bundle]") {
  Fixture fx;
  Engine engine(fx.options());
  Trace t = decided(engine).trace;
  t.limit = std::nextafter(t.limit, 0.0);  // one ulp
  CHECK_THROWS_WITH(make_bundle(engine, t), Catch::Contains("does not reproduce"));
}

TEST_CASE("members changed or added after bundling are refused", "[bundle]") {
  Bundled b;
  // A changed byte in the trace (its header stays valid).
  std::string changed = b.bytes;
  const std::size_t at = changed.find("\"request_sha256\"");
  REQUIRE(at != std::string::npos);
  changed[at + 25] = changed[at + 25] == '0' ? '1' : '0';
  CHECK_THAT(refusal(changed, b.installed()), Catch::Contains("trace.json was changed after the bundle was made"));
  // A member the manifest does not list.
  CHECK_THAT(refusal(with_extra(b.bytes, raw_member("data/provisions/extra.yaml", "x: 1\n")), b.installed()),
             Catch::Contains("not in MANIFEST.sha256"));
  // Not a bundle at all: a plain tar without the RUNSAFE-BUNDLE member.
  CHECK_THAT(refusal(raw_member("trace.json", "{}") + end_blocks(), b.installed()),
             Catch::Contains("first member is not RUNSAFE-BUNDLE"));
}

TEST_CASE("bundle.json with a repeated key is refused, even with a manifest that covers it", "[bundle]") {
  Bundled b;
  // Rebuilt as a bundle maker could: bundle.json with "format" twice, the manifest recomputed.
  auto members = runsafe::detail::read_ustar(b.bytes, "test.rsb");
  std::vector<std::pair<std::string, std::string>> lines;  // name, SHA-256 (the manifest's order: by name)
  for (auto& m : members) {
    if (m.name == "bundle.json") {
      REQUIRE(m.data.rfind("{", 0) == 0);
      m.data = "{\"format\": \"runsafe-bundle/0\", " + m.data.substr(1);
    }
    if (m.name != "MANIFEST.sha256") lines.emplace_back(m.name, sha256_hex(m.data));
  }
  std::sort(lines.begin(), lines.end());
  std::string manifest;
  for (const auto& [name, sum] : lines) manifest += sum + "  " + name + "\n";
  for (auto& m : members)
    if (m.name == "MANIFEST.sha256") m.data = manifest;
  const std::string forged = runsafe::detail::write_ustar(members);
  CHECK_THAT(refusal(forged, b.installed()),
             Catch::Contains("bundle refused: bundle.json:") && Catch::Contains("duplicate key \"format\" (first at line 1, column 2)"));
}

TEST_CASE("hostile archives are refused before anything is unpacked", "[bundle]") {
  Bundled b;
  const auto o = b.installed();
  const auto probe = runsafe::test::temp_dir("bundle-hostile");
  struct Case {
    const char* what;
    std::string member;
    const char* expect;
  };
  const std::string huge_header = raw_member("data/provisions/huge.yaml", "", '0', std::string("ustar\0" "00", 8),
                                             std::size_t{1} << 30);
  const std::vector<Case> cases = {
      {"path traversal", raw_member("../../evil.yaml", "x"), "unsafe name \"../../evil.yaml\""},
      {"traversal inside", raw_member("data/provisions/../../../evil.yaml", "x"), "a '..' path component"},
      {"absolute name", raw_member("/tmp/evil.yaml", "x"), "an absolute path"},
      {"symbolic link", raw_member("data/provisions/link.yaml", "", '2', std::string("ustar\0" "00", 8), SIZE_MAX, "/etc/passwd"),
       "a symbolic link"},
      {"hard link", raw_member("data/provisions/hard.yaml", "", '1', std::string("ustar\0" "00", 8), SIZE_MAX, "trace.json"),
       "a hard link"},
      {"directory", raw_member("data/evil/", "", '5'), "a directory"},
      {"pax header", raw_member("PaxHeader", "30 path=../../evil.yaml\n", 'x'), "a pax extended header"},
      {"GNU long name", raw_member("././@LongLink", "../../evil.yaml", 'L'), "a GNU long-name header"},
      {"duplicate member", raw_member("trace.json", "{}"), "occurs twice"},
      {"huge member", huge_header, "more than the 67108864 a bundle member may have"},
      {"GNU tar magic", raw_member("data/x.yaml", "x", '0', std::string("ustar  \0", 8)), "no POSIX ustar header"},
  };
  for (const auto& c : cases) {
    INFO(c.what);
    CHECK_THAT(refusal(with_extra(b.bytes, c.member), o), Catch::Contains(c.expect));
  }
  // Truncated: the last member cut short (no end marker either).
  CHECK_THAT(refusal(b.bytes.substr(0, b.bytes.size() - 1024 - 512), o), Catch::Contains("truncated"));
  // A damaged header: a byte of the second member's name (its header starts at byte 1024).
  std::string damaged = b.bytes;
  damaged[1024 + 3] ^= 0x20;
  CHECK_THAT(refusal(damaged, o), Catch::Contains("header checksum does not match"));
  // Not a multiple of 512 bytes.
  CHECK_THAT(refusal(b.bytes + "x", o), Catch::Contains("whole number of 512-byte"));
  // Nothing was written next to the scratch directories by any of these.
  CHECK_FALSE(fs::exists(fs::temp_directory_path() / "evil.yaml"));
  CHECK_FALSE(fs::exists(probe.parent_path().parent_path() / "evil.yaml"));
  fs::remove_all(probe);
}

TEST_CASE("a signed bundle names its signer and is trusted only by a matching key", "[bundle]") {
  Fixture fx;
  const auto keys = fx.root / "trusted", others = fx.root / "others";
  fs::create_directories(keys);
  fs::create_directories(others);
  runsafe::test::write_file(keys / "alice.pem", make_key(fx.root / "alice.key"));
  runsafe::test::write_file(others / "bob.pem", make_key(fx.root / "bob.key"));
  Engine engine(fx.options());
  const Trace t = decided(engine).trace;
  BundleOptions bo;
  bo.sign_key = fx.root / "alice.key";
  const std::string bytes = make_bundle(engine, t, bo);
  CHECK(ed25519_public_pem(bo.sign_key) == runsafe::test::read_file(keys / "alice.pem"));

  BundleVerifyOptions o{.engine = fx.options(), .trusted_keys = keys};
  const BundleVerification v = verify_bundle(bytes, "test.rsb", o);
  CHECK(v.signed_);
  CHECK(v.signer_fingerprint.size() == 64);
  REQUIRE(v.trusted.has_value());
  CHECK(*v.trusted);
  CHECK(v.trusted_as == "alice.pem");
  CHECK(v.ok());

  o.trusted_keys = others;
  const BundleVerification w = verify_bundle(bytes, "test.rsb", o);
  CHECK(w.signed_);
  CHECK_FALSE(*w.trusted);
  CHECK_FALSE(w.ok());

  // An unsigned bundle is not trusted when trust is asked for.
  const BundleVerification u = verify_bundle(make_bundle(engine, t), "test.rsb", {.engine = fx.options(), .trusted_keys = keys});
  CHECK_FALSE(u.signed_);
  CHECK_FALSE(*u.trusted);
  CHECK_FALSE(u.ok());

  // The signature covers the manifest: a re-made manifest (changed member and matching sum) does
  // not match it. Here: the signature itself altered.
  std::string forged = bytes;
  const std::size_t sig = forged.find("MANIFEST.sig");
  REQUIRE(sig != std::string::npos);
  forged[sig + 512 + 3] ^= 0x01;  // a byte of the signature (the member's data block)
  CHECK_THAT(refusal(forged, o), Catch::Contains("signature does not match the manifest"));
  // A bad signing key is a clear error.
  runsafe::test::write_file(fx.root / "not-a-key.pem", "hello\n");
  bo.sign_key = fx.root / "not-a-key.pem";
  CHECK_THROWS_WITH(make_bundle(engine, t, bo), Catch::Contains("not an unencrypted PEM private key"));
}

TEST_CASE("a bundle of a check on user records verifies from its own data", "[bundle][cli]") {
  // Two records of one name in different folders (the trace names each by its file name): the
  // bundle holds them as data/motions/1-kob.ns and 2-kob.ns, and the replay must read each under
  // the name it was checked with, or the request and every step name another motion.
  Fixture fx;
  const fs::path rec = fs::path(RUNSAFE_SOURCE_DIR) / "data" / "records" / "kobe1995_jma_kobe_ns" / "kob.ns";
  fs::create_directories(fx.root / "a");
  fs::create_directories(fx.root / "b");
  fs::copy_file(rec, fx.root / "a" / "kob.ns");
  fs::copy_file(rec, fx.root / "b" / "kob.ns");
  const auto trace = fx.root / "trace.json", rsb = fx.root / "records.rsb", err = fx.root / "err.txt";
  const std::string data = fx.cli_data();
  const std::string motions = fmt::format("--motion '{}' --motion '{}' --motion-units gal", (fx.root / "a" / "kob.ns").string(),
                                          (fx.root / "b" / "kob.ns").string());
  auto r = runsafe::test::run_cli_command(fmt::format("check --teq 0.8 {} {} --json '{}'", motions, data, trace.string()), err);
  INFO(r.out << r.err);
  REQUIRE(r.rc <= 1);
  r = runsafe::test::run_cli_command(fmt::format("bundle '{}' {} --out '{}' {}", trace.string(), motions, rsb.string(), data), err);
  INFO(r.out << r.err);
  REQUIRE(r.rc == 0);
  // Verified with the records gone from where they were checked.
  fs::remove_all(fx.root / "a");
  fs::remove_all(fx.root / "b");
  r = runsafe::test::run_cli_command(fmt::format("verify '{}' {}", rsb.string(), data), err);
  INFO(r.out << r.err);
  CHECK(r.rc == 0);
  CHECK_THAT(r.out, Catch::Contains("reproduced from the bundle's own data"));
  CHECK_THAT(r.out, Catch::Contains("verified: the bundle reproduces"));
  // A crafted bundle.json (its manifest made again to match) naming a record "../evil" is refused:
  // the name is used as a file name in the private folder.
  auto members = detail::read_ustar(runsafe::test::read_file(rsb), "records.rsb");
  std::string manifest;
  for (auto& m : members)
    if (m.name == "bundle.json") {
      json meta = json::parse(m.data);
      meta["user_motions"][0]["name"] = "../evil";
      m.data = meta.dump(2);
    }
  std::vector<std::string> lines;
  for (const auto& m : members)
    if (m.name != "MANIFEST.sha256") lines.push_back(sha256_hex(m.data) + "  " + m.name + "\n");
  std::sort(lines.begin(), lines.end(), [](const std::string& a, const std::string& b) { return a.substr(66) < b.substr(66); });
  for (const auto& l : lines) manifest += l;
  for (auto& m : members)
    if (m.name == "MANIFEST.sha256") m.data = manifest;
  CHECK_THAT(refusal(detail::write_ustar(members), {.engine = fx.options(), .trusted_keys = {}}),
             Catch::Contains("the record name \"../evil\" is not a plain file name"));
}

TEST_CASE("runsafe bundle and runsafe verify on the command line", "[bundle][cli]") {
  Fixture fx;
  const auto trace = fx.root / "trace.json", rsb = fx.root / "check.rsb", err = fx.root / "err.txt";
  const std::string data = fx.cli_data();
  auto r = runsafe::test::run_cli_command(fmt::format("check --ground G3 --teq 0.8 {} --json '{}'", data, trace.string()), err);
  REQUIRE(r.rc <= 1);
  r = runsafe::test::run_cli_command(fmt::format("bundle '{}' --out '{}' {}", trace.string(), rsb.string(), data), err);
  INFO(r.out << r.err);
  REQUIRE(r.rc == 0);
  CHECK_THAT(r.out, Catch::Contains("unsigned"));
  r = runsafe::test::run_cli_command(fmt::format("verify '{}' {}", rsb.string(), data), err);
  INFO(r.out << r.err);
  CHECK(r.rc == 0);
  CHECK_THAT(r.out, Catch::Contains("reproduced from the bundle's own data"));
  CHECK_THAT(r.out, Catch::Contains("signed    no"));
  CHECK_THAT(r.out, Catch::Contains("verified: the bundle reproduces"));
  // Asking for a trusted signer: an unsigned bundle is not verified (exit 1).
  fs::create_directories(fx.root / "keys");
  r = runsafe::test::run_cli_command(fmt::format("verify '{}' {} --trusted-keys '{}'", rsb.string(), data,
                                                 (fx.root / "keys").string()), err);
  CHECK(r.rc == 1);
  CHECK_THAT(r.out, Catch::Contains("NOT verified"));
  // Signed on the command line (--sign, its public half written by --public-key into the auditor's
  // key folder): trusted by that folder (exit 0), not by a folder without the key (exit 1).
  make_key(fx.root / "alice.key");
  r = runsafe::test::run_cli_command(fmt::format("bundle '{}' --out '{}' {} --sign '{}' --public-key '{}'", trace.string(),
                                                 (fx.root / "signed.rsb").string(), data, (fx.root / "alice.key").string(),
                                                 (fx.root / "keys" / "alice.pem").string()),
                                     err);
  INFO(r.out << r.err);
  REQUIRE(r.rc == 0);
  r = runsafe::test::run_cli_command(fmt::format("verify '{}' {} --trusted-keys '{}'", (fx.root / "signed.rsb").string(), data,
                                                 (fx.root / "keys").string()),
                                     err);
  INFO(r.out << r.err);
  CHECK(r.rc == 0);
  CHECK_THAT(r.out, Catch::Contains(": trusted (alice.pem in "));
  CHECK_THAT(r.out, Catch::Contains("verified: the bundle reproduces"));
  fs::create_directories(fx.root / "other-keys");
  r = runsafe::test::run_cli_command(fmt::format("verify '{}' {} --trusted-keys '{}'", (fx.root / "signed.rsb").string(), data,
                                                 (fx.root / "other-keys").string()),
                                     err);
  CHECK(r.rc == 1);
  CHECK_THAT(r.out, Catch::Contains("NOT trusted (no key in"));
  // A hostile file is an error (exit 3) naming why.
  runsafe::test::write_file(fx.root / "evil.rsb", with_extra(runsafe::test::read_file(rsb), raw_member("../evil", "x")));
  r = runsafe::test::run_cli_command(fmt::format("verify '{}' {}", (fx.root / "evil.rsb").string(), data), err);
  CHECK(r.rc == 3);
  CHECK_THAT(r.err, Catch::Contains("unsafe name"));
  // The format is plain ustar: tar lists it and sha256sum checks its manifest.
  if (std::system("command -v tar >/dev/null 2>&1 && command -v sha256sum >/dev/null 2>&1") == 0) {
    const auto x = fx.root / "x";
    fs::create_directories(x);
    const int rc = std::system(fmt::format("cd '{}' && tar xf '{}' && sha256sum --quiet -c MANIFEST.sha256", x.string(),
                                           rsb.string())
                                   .c_str());
    CHECK(rc == 0);
    CHECK(fs::exists(x / "trace.json"));
    CHECK(fs::exists(x / "report.md"));
  }
}

namespace {

// A manifest made again for `members` (as a bundle maker could), so that only the checks behind
// the manifest can refuse them.
std::string remade(std::vector<detail::TarMember> members) {
  std::vector<std::pair<std::string, std::string>> lines;
  for (const auto& m : members)
    if (m.name != "MANIFEST.sha256") lines.emplace_back(m.name, sha256_hex(m.data));
  std::sort(lines.begin(), lines.end());
  std::string manifest;
  for (const auto& [name, sum] : lines) manifest += sum + "  " + name + "\n";
  for (auto& m : members)
    if (m.name == "MANIFEST.sha256") m.data = manifest;
  return detail::write_ustar(members);
}

// A data root with the shipped Japanese-type edition and its car (copies, so the car can change).
struct CarData {
  Fixture fx;
  fs::path data = fx.root / "data", car = data / "vehicles" / "shinkansen-200-type.yaml";
  const std::string edition = "rtri-2006-si-envelope-japanese-type";
  CarData() {
    fs::create_directories(data / "provisions");
    fs::create_directories(data / "vehicles");
    fs::copy_file(fs::path(RUNSAFE_SOURCE_DIR) / "provisions" / (edition + ".yaml"), data / "provisions" / (edition + ".yaml"));
    fs::copy_file(fs::path(RUNSAFE_SOURCE_DIR) / "vehicles" / car.filename(), car);
  }
  EngineOptions options() const {
    EngineOptions o = fx.options();
    o.provisions_dir = data / "provisions";
    return o;
  }
  Trace trace() const {
    Engine engine(options());
    const Verdict v = engine.assess(runsafe::test::request(edition, "G3", "L1", 0.8));
    INFO(v.message);
    REQUIRE((v.status == VerdictStatus::pass || v.status == VerdictStatus::fail));
    return v.trace;
  }
};

}  // namespace

TEST_CASE("a bundle carries the vehicle file its edition was derived from, and verify checks it", "[bundle]") {
  CarData c;
  const Trace t = c.trace();
  const std::string car_sha = sha256_file(c.car);
  // The trace lists the car after the edition, with the hash the edition records.
  REQUIRE(t.data_files.size() >= 2);
  CHECK(t.data_files[0].role == "edition");
  CHECK(t.data_files[1] == TraceDataFile{"vehicle", "shinkansen-200-type.yaml", car_sha});
  std::string bytes;
  {
    Engine engine(c.options());
    bytes = make_bundle(engine, t);
  }
  const auto members = detail::read_ustar(bytes, "test.rsb");
  const std::string member = "data/vehicles/shinkansen-200-type.yaml";
  std::string manifest, meta;
  bool held = false;
  for (const auto& m : members) {
    if (m.name == member) held = m.data == runsafe::test::read_file(c.car);
    if (m.name == "MANIFEST.sha256") manifest = m.data;
    if (m.name == "bundle.json") meta = m.data;
  }
  CHECK(held);
  CHECK_THAT(manifest, Catch::Contains(car_sha + "  " + member + "\n"));
  bool listed = false;
  const json parsed = json::parse(meta);
  for (const auto& d : parsed.at("data"))
    listed = listed || (d["member"] == member && d["role"] == "vehicle" && d["sha256"] == car_sha);
  CHECK(listed);

  // Verified from its own data, the car identical to the installed one.
  const BundleVerifyOptions installed{.engine = c.options(), .trusted_keys = {}};
  const BundleVerification v = verify_bundle(bytes, "test.rsb", installed);
  CHECK(v.replay.reproduced);
  CHECK(v.ok());
  const auto status_of = [&](const BundleVerification& w) {
    for (const auto& f : w.files)
      if (f.member == member) return f.installed;
    FAIL("no status for " << member);
    return BundleFileStatus::Installed::absent;
  };
  CHECK(status_of(v) == BundleFileStatus::Installed::identical);

  // A vehicle member swapped, its manifest made again: refused by the edition's recorded hash.
  auto swapped = members;
  for (auto& m : swapped)
    if (m.name == member) m.data += "# changed\n";
  CHECK_THAT(refusal(remade(swapped), installed),
             Catch::Contains("its vehicle file " + member + " has SHA-256") &&
                 Catch::Contains("derived from the file with SHA-256 " + car_sha));
  // ... or left out.
  std::vector<detail::TarMember> without;
  for (const auto& m : members)
    if (m.name != member) without.push_back(m);
  CHECK_THAT(refusal(remade(without), installed), Catch::Contains("which the bundle does not hold"));

  // The installed car changed since: verify says that it differs (not verified) on the command
  // line too; and no new bundle is made of the edition with that car.
  runsafe::test::write_file(c.car, runsafe::test::read_file(c.car) + "# edited after the derivation\n");
  const BundleVerification d = verify_bundle(bytes, "test.rsb", installed);
  CHECK(d.replay.reproduced);
  CHECK(status_of(d) == BundleFileStatus::Installed::differs);
  CHECK_FALSE(d.ok());
  const auto rsb = c.fx.root / "car.rsb", err = c.fx.root / "err.txt";
  runsafe::test::write_file(rsb, bytes);
  const auto r = runsafe::test::run_cli_command(
      fmt::format("verify '{}' --builtin-plugins --provisions '{}' --ground-dir '{}'", rsb.string(),
                  (c.data / "provisions").string(), c.fx.ground.string()),
      err);
  INFO(r.out << r.err);
  CHECK(r.rc == 1);
  CHECK_THAT(r.out, Catch::Contains("DIFFERS: " + member + " (vehicle shinkansen-200-type.yaml)"));
  Engine engine(c.options());
  CHECK_THROWS_WITH(make_bundle(engine, t), Catch::Contains("is not the one the edition " + c.edition + " was derived from"));
}
