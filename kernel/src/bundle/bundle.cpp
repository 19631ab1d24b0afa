// The audit bundle (runsafe/bundle.hpp, docs/bundle.md): making one from a trace that reproduces,
// and verifying one by replaying it from its own data.
#include "runsafe/bundle.hpp"

#include <fmt/format.h>
#include <stdlib.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "../read_file.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/confine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/paths.hpp"
#include "runsafe/strict_json.hpp"
#include "runsafe/units.hpp"
#include "runsafe/version.hpp"
#include "sign.hpp"
#include "ustar.hpp"

namespace runsafe {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kMagicMember = "RUNSAFE-BUNDLE";
constexpr const char* kMagicText = "runsafe audit bundle 1\n";
constexpr const char* kManifest = "MANIFEST.sha256";
constexpr const char* kSignature = "MANIFEST.sig";
constexpr const char* kSigner = "SIGNER.pem";

std::string read_whole(const fs::path& file, const std::string& what) {
  std::string text;
  if (detail::read_file(file, text) != detail::ReadStatus::ok) throw Error(what + " " + file.string() + ": cannot be read");
  return text;
}

// `file` below `dir`, as a '/'-separated relative path; empty when it is not below it.
std::string below(const fs::path& dir, const fs::path& file) {
  const fs::path rel = fs::weakly_canonical(file).lexically_relative(fs::weakly_canonical(dir));
  if (rel.empty() || *rel.begin() == "..") return {};
  return rel.generic_string();
}

// A member name of a user record: its position and its file name reduced to portable characters.
std::string motion_member(std::size_t i, const fs::path& file) {
  std::string name;
  for (const char c : file.filename().string())
    name += ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
             c == '-')
                ? c
                : '_';
  if (name.empty() || name == "." || name == "..") name = "record";
  return fmt::format("data/motions/{}-{}", i + 1, name);
}

std::string manifest_of(const std::vector<detail::TarMember>& members) {
  std::vector<std::pair<std::string, std::string>> lines;
  for (const auto& m : members) lines.emplace_back(m.name, sha256_hex(m.data));
  std::sort(lines.begin(), lines.end());
  std::string out;
  for (const auto& [name, sum] : lines) out += sum + "  " + name + "\n";
  return out;
}

[[noreturn]] void refuse_bundle(const std::string& what, const std::string& why) {
  throw InputError(what, 0, "bundle refused: " + why);
}

// Removes its directory (and everything in it) when it goes out of scope.
struct TempDir {
  fs::path dir;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "runsafe-bundle-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw Error("bundle: cannot create a temporary directory in " + fs::temp_directory_path().string());
    dir = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

}  // namespace

bool BundleVerification::ok() const {
  if (!replay.reproduced || !self_check.empty()) return false;
  if (trusted.has_value() && !*trusted) return false;
  return std::none_of(files.begin(), files.end(),
                      [](const BundleFileStatus& f) { return f.installed == BundleFileStatus::Installed::differs; });
}

bool looks_like_bundle(std::string_view bytes) {
  return bytes.size() >= 512 && bytes.compare(0, std::char_traits<char>::length(kMagicMember), kMagicMember) == 0 &&
         bytes[std::char_traits<char>::length(kMagicMember)] == '\0' && bytes.compare(257, 5, "ustar") == 0;
}

std::string ed25519_public_pem(const fs::path& private_key) { return detail::ed25519_public_of(private_key); }

std::string make_bundle(Engine& engine, const Trace& trace, const BundleOptions& options) {
  // 1. The trace must reproduce with the data found now: then the files found are the trace's own.
  std::vector<Motion> motions;
  for (const auto& m : options.motions) motions.push_back(read_record(m.file, m.options));
  const VerifyResult replay = verify_trace(engine, trace, motions);
  if (!replay.reproduced)
    throw Error("the trace does not reproduce with the data and plugins installed now (" + replay.root_cause +
                "): a bundle carries the data the trace was computed with, so it is made only of a trace that "
                "reproduces (runsafe verify lists the differences)");

  std::vector<detail::TarMember> members;
  json data = json::array();
  auto add_file = [&](const std::string& member, const fs::path& file, const std::string& role, const std::string& name) {
    if (std::any_of(members.begin(), members.end(), [&](const auto& m) { return m.name == member; })) return;
    std::string bytes = read_whole(file, role + " file");
    data.push_back({{"member", member}, {"role", role}, {"name", name}, {"sha256", sha256_hex(bytes)}});
    members.push_back({member, std::move(bytes)});
  };

  // 2. The edition and defaults.yaml, at their place in the edition directory.
  const EditionCatalog& editions = engine.editions();
  const fs::path edir = editions.directory();
  const Edition& edition = editions.at(trace.request.edition);
  const std::string erel = below(edir, edition.file);
  if (erel.empty()) throw Error("bundle: the edition file " + edition.file.string() + " is not in " + edir.string());
  add_file("data/provisions/" + erel, edition.file, "edition", edition.file.filename().string());
  if (!editions.defaults_file().empty())
    add_file("data/provisions/" + below(edir, editions.defaults_file()), editions.defaults_file(), "defaults",
             editions.defaults_file().filename().string());
  // The vehicle file the limit was derived from (basis.vehicle_file), below the edition's data
  // root, as data/<path>: it must be the very file the edition records.
  if (!edition.basis_vehicle_file.empty()) {
    const fs::path root = edition.file.parent_path().parent_path();
    const std::string member = "data/" + edition.basis_vehicle_file;
    if (std::any_of(members.begin(), members.end(), [&](const auto& m) { return m.name == member; }))
      throw Error("bundle: the edition's basis.vehicle_file " + edition.basis_vehicle_file + " names another data file");
    const fs::path file = resolve_confined(root, edition.basis_vehicle_file);
    const std::string sum = sha256_file(file);
    if (sum != edition.basis_vehicle_file_sha256)
      throw Error(fmt::format("bundle: the vehicle file {} is not the one the edition {} was derived from: its SHA-256 "
                              "is {}, basis.vehicle_file.sha256 says {} (the vehicle file was changed after the "
                              "derivation, or the edition is out of date: re-derive it)",
                              file.string(), edition.id, sum, edition.basis_vehicle_file_sha256));
    add_file(member, file, "vehicle", file.filename().string());
  }

  // 3. The ground class with every motion file it names (the catalog checks that they all exist)
  //    and the directory's index.yaml.
  if (!trace.request.user_motion) {
    if (!engine.ground()) throw Error("bundle: no ground-class data: " + engine.ground_error());
    const GroundClass& gc = engine.ground()->at(trace.request.ground_class);
    const fs::path gdir = gc.file.parent_path();
    add_file("data/ground_classes/" + gc.file.filename().string(), gc.file, "ground-class", gc.file.filename().string());
    if (fs::exists(gdir / "index.yaml"))
      add_file("data/ground_classes/index.yaml", gdir / "index.yaml", "ground-index", "index.yaml");
    for (const auto& level : gc.levels)
      for (const auto& ref : level.motions) {
        const std::string rel = below(gdir, ref.file);
        if (rel.empty()) throw Error("bundle: the design motion " + ref.file.string() + " is not below " + gdir.string());
        add_file("data/ground_classes/" + rel, ref.file, "design-motion", ref.file.filename().string());
      }
  }

  // 4. The user records with the options they are read with.
  json user = json::array();
  for (std::size_t i = 0; i < options.motions.size(); ++i) {
    const auto& m = options.motions[i];
    const std::string member = motion_member(i, m.file);
    add_file(member, m.file, "user-motion", m.file.filename().string());
    json o = {{"member", member}, {"name", m.file.filename().string()}, {"format", m.options.format},
              {"column", m.options.column}, {"component", m.options.component},
              {"nied_remove_mean", m.options.nied_remove_mean}};
    o["unit"] = m.options.unit ? json(std::string(unit_name(*m.options.unit))) : json(nullptr);
    o["dt"] = m.options.dt ? json(*m.options.dt) : json(nullptr);
    user.push_back(std::move(o));
  }

  // 5. Every data file the trace names must be among them, with the hash the trace recorded.
  for (const auto& f : trace.data_files) {
    const bool found = std::any_of(data.begin(), data.end(), [&](const json& d) {
      return d["name"] == f.name && d["sha256"] == f.sha256;
    });
    if (!found) throw Error(fmt::format("bundle: the trace's {} file {} (SHA-256 {}) was not found in the data", f.role, f.name, f.sha256));
  }

  const auto& p = trace.plugin;
  json meta = {{"format", "runsafe-bundle/1"},
               {"created_by", std::string("runsafe ") + kEngineVersion},
               {"trace", "trace.json"},
               {"report", "report.md"},
               {"data", data},
               {"user_motions", user},
               {"plugin", {{"name", p.name}, {"version", p.version}, {"kind", p.kind}, {"index", p.index},
                           {"abi_version", p.abi_version}, {"abi_tag", p.abi_tag}, {"builtin", p.builtin},
                           {"file", p.file}, {"sha256", p.sha256}}}};
  ReportContext ctx = options.report;
  ctx.verify = replay;
  std::vector<detail::TarMember> head = {{kMagicMember, kMagicText},
                                         {"bundle.json", meta.dump(2) + "\n"},
                                         {"trace.json", to_json(trace)},
                                         {"report.md", report_markdown(trace, ctx)}};
  members.insert(members.begin(), std::make_move_iterator(head.begin()), std::make_move_iterator(head.end()));
  const std::string manifest = manifest_of(members);
  members.push_back({kManifest, manifest});
  if (!options.sign_key.empty()) {
    const auto s = detail::ed25519_sign(options.sign_key, manifest);
    members.push_back({kSignature, s.signature});
    members.push_back({kSigner, s.public_pem});
  }
  return detail::write_ustar(members);
}

BundleVerification verify_bundle(const std::string& bytes, const std::string& what, const BundleVerifyOptions& options) {
  auto refuse = [&](const std::string& why) { refuse_bundle(what, why); };
  const std::vector<detail::TarMember> members = detail::read_ustar(bytes, what);
  std::map<std::string, const std::string*> by_name;
  for (const auto& m : members) by_name[m.name] = &m.data;
  auto member = [&](const std::string& name) -> const std::string& {
    const auto it = by_name.find(name);
    if (it == by_name.end()) refuse_bundle(what, "it has no " + name);
    return *it->second;
  };
  if (members.empty() || members.front().name != kMagicMember || members.front().data != kMagicText)
    refuse(std::string("its first member is not ") + kMagicMember + " (\"" + std::string(kMagicText, 22) + "\")");

  BundleVerification v;
  v.members = members.size();
  // 1. The manifest lists every other member exactly once, with its SHA-256.
  const std::string& manifest = member(kManifest);
  v.manifest_sha256 = sha256_hex(manifest);
  std::set<std::string> listed;
  for (std::size_t pos = 0, line = 1; pos < manifest.size(); ++line) {
    const std::size_t nl = manifest.find('\n', pos);
    if (nl == std::string::npos) refuse(fmt::format("{} line {} has no line end", kManifest, line));
    const std::string l = manifest.substr(pos, nl - pos);
    pos = nl + 1;
    if (l.size() < 67 || l[64] != ' ' || l[65] != ' ')
      refuse(fmt::format("{} line {} is not \"<sha256>  <member>\"", kManifest, line));
    const std::string sum = l.substr(0, 64), name = l.substr(66);
    if (name == kManifest || name == kSignature || name == kSigner || !listed.insert(name).second)
      refuse(fmt::format("{} line {} lists {} (again, or a member it cannot cover)", kManifest, line, name));
    const auto it = by_name.find(name);
    if (it == by_name.end()) refuse(fmt::format("{} lists {}, which the bundle does not hold", kManifest, name));
    if (sha256_hex(*it->second) != sum)
      refuse(fmt::format("{} was changed after the bundle was made: its SHA-256 is {}, the manifest says {}", name,
                         sha256_hex(*it->second), sum));
  }
  for (const auto& m : members)
    if (m.name != kManifest && m.name != kSignature && m.name != kSigner && !listed.count(m.name))
      refuse(fmt::format("the member {} is not in {} (added after the bundle was made)", m.name, kManifest));

  // 2. The signature covers the manifest's bytes (so every listed member).
  const bool has_sig = by_name.count(kSignature), has_signer = by_name.count(kSigner);
  if (has_sig != has_signer) refuse(std::string("it has one of ") + kSignature + " and " + kSigner + " without the other");
  if (has_sig) {
    const std::string& pem = member(kSigner);
    std::string raw;
    try {
      raw = detail::ed25519_raw_public(pem);
    } catch (const Error& e) {
      refuse(std::string(kSigner) + ": " + e.what());
    }
    if (!detail::ed25519_verify(pem, manifest, member(kSignature)))
      refuse("the signature does not match the manifest (the manifest was changed after signing, or the "
             "signature was not made with the key in SIGNER.pem)");
    v.signed_ = true;
    v.signer_fingerprint = sha256_hex(raw);
  }
  if (!options.trusted_keys.empty()) {
    std::error_code ec;
    if (!fs::is_directory(options.trusted_keys, ec))
      throw Error("--trusted-keys " + options.trusted_keys.string() + ": not a directory");
    v.trusted = false;
    if (v.signed_) {
      std::vector<fs::path> keys;
      for (const auto& e : fs::directory_iterator(options.trusted_keys))
        if (e.is_regular_file() && e.path().extension() == ".pem") keys.push_back(e.path());
      std::sort(keys.begin(), keys.end());
      for (const auto& k : keys) {
        std::string raw;
        try {
          raw = detail::ed25519_raw_public(read_whole(k, "trusted key"));
        } catch (const Error&) {
          continue;  // not an Ed25519 public key: not a key this bundle could be trusted by
        }
        if (sha256_hex(raw) == v.signer_fingerprint) {
          v.trusted = true;
          v.trusted_as = k.filename().string();
          break;
        }
      }
    }
  }

  // 3. What the bundle says it holds.
  json meta;
  try {
    // Strict: a repeated key (which member is the record, the edition...) is refused, not read
    // last-wins (issue 23 item 4).
    meta = parse_json_strict(member("bundle.json"), "bundle.json");
    if (meta.at("format") != "runsafe-bundle/1") refuse("bundle.json: format is not runsafe-bundle/1");
    v.created_by = meta.value("created_by", "");
  } catch (const InputError& e) {
    refuse(e.what());
  } catch (const json::exception& e) {
    refuse(std::string("bundle.json: ") + e.what());
  }
  Trace recorded;
  try {
    recorded = trace_from_json(member("trace.json"));
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    refuse(std::string("trace.json: ") + e.what());
  }

  // 4. Unpack the data into a private directory and replay from it with the installed plugins.
  TempDir tmp;
  for (const auto& m : members) {
    if (m.name.rfind("data/", 0) != 0) continue;
    const fs::path out = tmp.dir / m.name;  // a safe relative name (read_ustar checked it)
    std::error_code ec;
    fs::create_directories(out.parent_path(), ec);
    if (ec || fs::is_directory(out, ec))  // "data/a" and "data/a/b" cannot both be files
      refuse_bundle(what, "the member " + m.name + " clashes with another member's folder");
    std::ofstream f(out, std::ios::binary);
    f.write(m.data.data(), static_cast<std::streamsize>(m.data.size()));
    if (!f) throw Error("bundle: cannot write " + out.string());
  }
  std::vector<Motion> motions;
  try {
    std::size_t index = 0;
    for (const auto& u : meta.at("user_motions")) {
      RecordOptions o;
      o.format = u.at("format").get<std::string>();
      o.column = u.at("column").get<int>();
      o.component = u.at("component").get<std::string>();
      o.nied_remove_mean = u.at("nied_remove_mean").get<bool>();
      if (!u.at("unit").is_null()) o.unit = parse_accel_unit(u.at("unit").get<std::string>());
      if (!u.at("dt").is_null()) o.dt = u.at("dt").get<double>();
      const std::string name = u.at("member").get<std::string>();
      if (!by_name.count(name) || name.rfind("data/motions/", 0) != 0) refuse("bundle.json names a record it does not hold: " + name);
      // The record is read under the file name it had when checked (the trace names it by that
      // name, e.g. SI[kob.ns]), not under its member name: in a folder of its own, so that any
      // two records' names can be equal. A name is one plain path component.
      const std::string file_name = u.at("name").get<std::string>();
      if (file_name.empty() || file_name == "." || file_name == ".." || file_name.find('/') != std::string::npos ||
          file_name.find('\0') != std::string::npos)
        refuse("bundle.json user_motions: the record name \"" + file_name + "\" is not a plain file name");
      const fs::path dir = tmp.dir / "records" / std::to_string(++index);
      fs::create_directories(dir);
      const fs::path file = dir / file_name;
      std::ofstream f(file, std::ios::binary);
      const std::string& record = *by_name.at(name);
      f.write(record.data(), static_cast<std::streamsize>(record.size()));
      f.close();
      if (!f) throw Error("bundle: cannot write " + file.string());
      motions.push_back(read_record(file, o));
    }
  } catch (const json::exception& e) {
    refuse(std::string("bundle.json user_motions: ") + e.what());
  }
  EngineOptions eo = options.engine;
  eo.provisions_dir = tmp.dir / "data" / "provisions";
  eo.ground_dir = tmp.dir / "data" / "ground_classes";
  {
    Engine engine(eo);
    v.replay = verify_trace(engine, recorded, std::move(motions));
    // The vehicle file the bundled edition was derived from: the bundle holds it, with the hash
    // that edition records (a member swapped with a manifest made again would pass step 1).
    if (const Edition* e = engine.editions().find(v.replay.replay.request.edition); e && !e->basis_vehicle_file.empty()) {
      const std::string name = "data/" + e->basis_vehicle_file;
      const auto it = by_name.find(name);
      if (it == by_name.end())
        refuse(fmt::format("the edition {} was derived from the vehicle file {} (basis.vehicle_file), which the "
                           "bundle does not hold",
                           e->id, e->basis_vehicle_file));
      if (const std::string sum = sha256_hex(*it->second); sum != e->basis_vehicle_file_sha256)
        refuse(fmt::format("its vehicle file {} has SHA-256 {}, but the edition {} was derived from the file with "
                           "SHA-256 {} (basis.vehicle_file.sha256)",
                           name, sum, e->id, e->basis_vehicle_file_sha256));
    }
  }
  v.self_check = trace_self_check(recorded);

  // 5. Each bundled data file against the verifier's installed copy at the same place.
  const fs::path installed_editions = resolve_data_directory(DataKind::editions, options.engine.provisions_dir).path;
  const fs::path installed_ground = resolve_data_directory(DataKind::ground_classes, options.engine.ground_dir).path;
  try {
    for (const auto& d : meta.at("data")) {
      BundleFileStatus s;
      s.member = d.at("member").get<std::string>();
      s.role = d.at("role").get<std::string>();
      s.name = d.at("name").get<std::string>();
      const auto it = by_name.find(s.member);
      if (it == by_name.end()) refuse("bundle.json names a data file it does not hold: " + s.member);
      s.sha256 = sha256_hex(*it->second);
      fs::path installed;
      if (s.role == "vehicle")  // data/<path below the edition's data root>
        installed = installed_editions.parent_path() / s.member.substr(5);
      else if (s.member.rfind("data/provisions/", 0) == 0)
        installed = installed_editions / s.member.substr(16);
      else if (s.member.rfind("data/ground_classes/", 0) == 0)
        installed = installed_ground / s.member.substr(20);
      else
        continue;  // a user record is no part of an installation
      std::error_code ec;
      if (fs::is_regular_file(installed, ec)) {
        s.installed_path = installed.string();
        s.installed = sha256_file(installed) == s.sha256 ? BundleFileStatus::Installed::identical
                                                         : BundleFileStatus::Installed::differs;
      }
      v.files.push_back(std::move(s));
    }
  } catch (const json::exception& e) {
    refuse(std::string("bundle.json data: ") + e.what());
  }
  return v;
}

}  // namespace runsafe
