#pragma once
/// \file bundle.hpp  The audit bundle (docs/bundle.md): one file that carries a check for an
/// auditor — the trace, every data file it names, the plugin's identity and hash, the report, and
/// a manifest of SHA-256 sums, optionally signed with Ed25519 — and its verification: a replay
/// from the bundle's own data, with the differences from the verifier's installed data.
///
///   std::string rsb = make_bundle(engine, trace, {.sign_key = "me.pem"});
///   BundleVerification v = verify_bundle(rsb, "check.rsb", {.trusted_keys = "keys/"});
///
/// The file is a POSIX ustar archive (portable: `tar tf check.rsb`, `sha256sum -c MANIFEST.sha256`
/// after `tar xf`) of regular files only:
///   RUNSAFE-BUNDLE         "runsafe audit bundle 1" (the format and its version)
///   bundle.json            what is where: the data files with role, name, SHA-256, the user
///                          motions' reading options, the plugin identity, the creating engine
///   trace.json             the trace as `runsafe check --json` wrote it
///   report.md              the audit report of the trace (Markdown, as `runsafe report --md`)
///   data/provisions/...    the edition and defaults.yaml; data/vehicles/... the vehicle file the
///                          edition was derived from (basis.vehicle_file); data/ground_classes/... the ground
///                          class, its index and design motions; data/motions/... user records
///   MANIFEST.sha256        "<sha256>  <member>" for every member above (sha256sum's format)
///   MANIFEST.sig, SIGNER.pem  with signing: the Ed25519 signature of MANIFEST.sha256's bytes and
///                          the signer's public key (PEM)
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "runsafe/engine.hpp"
#include "runsafe/records.hpp"
#include "runsafe/report.hpp"
#include "runsafe/trace.hpp"

namespace runsafe {

/// A user motion of the trace: its file and the options it is read with.
struct BundleMotion {
  std::filesystem::path file;
  RecordOptions options;
};

/// What make_bundle needs besides the trace.
struct BundleOptions {
  std::vector<BundleMotion> motions;  ///< every user motion of the trace (none for design motions)
  std::filesystem::path sign_key;     ///< an Ed25519 private key (PEM); empty: unsigned
  ReportContext report;               ///< title block etc. of the bundled report.md
};

/// The bundle of `trace` (the bytes of the archive). The trace is first replayed with `engine`:
/// a bundle is made only of a trace that reproduces with the data found now (so the bundled files
/// are the very files the trace names, which their SHA-256 confirms); throws Error otherwise, or
/// when a named file cannot be found in the engine's edition or ground-class directories.
std::string make_bundle(Engine& engine, const Trace& trace, const BundleOptions& options = {});

/// How a bundle is verified.
struct BundleVerifyOptions {
  EngineOptions engine;  ///< plugins as installed (the data directories are the bundle's own)
  /// A directory of trusted Ed25519 public keys (*.pem); empty: the signature is checked and its
  /// key reported, but no trust is decided.
  std::filesystem::path trusted_keys;
};

/// One data file of the bundle against the verifier's installation.
struct BundleFileStatus {
  std::string member;  ///< "data/provisions/rtri-2006-si-envelope.yaml"
  std::string role, name, sha256;
  enum class Installed { identical, differs, absent } installed = Installed::absent;
  std::string installed_path;  ///< the verifier's file compared with (when present)
};

/// The outcome of verify_bundle.
struct BundleVerification {
  std::size_t members = 0;
  std::string manifest_sha256;          ///< SHA-256 of MANIFEST.sha256 (what a signature covers)
  bool signed_ = false;                 ///< a signature is present and valid (an invalid one throws)
  std::string signer_fingerprint;       ///< SHA-256 of the signer's raw 32-byte public key, hex
  std::optional<bool> trusted;          ///< only with trusted_keys: the signer's key is among them
  std::string trusted_as;               ///< the trusted key file's name (when trusted)
  VerifyResult replay;                  ///< the replay from the bundle's own data
  std::string self_check;               ///< trace_self_check() of the bundled trace (empty: consistent)
  std::vector<BundleFileStatus> files;  ///< every bundled data file against the installation
  std::string created_by;               ///< engine version that made the bundle
  /// Reproduced and self-consistent, and no bundled file differs from an installed one, and (with trusted_keys) the
  /// signer is trusted.
  bool ok() const;
};

/// Verifies the bundle `bytes` (`what` names it in messages): the archive is read strictly (only
/// regular files with safe distinct names, each within the size limits: path traversal, links,
/// duplicates and oversized members are refused), every member is checked against the manifest
/// and the manifest against its signature; then the trace is replayed from the bundle's data
/// (unpacked into a private temporary directory, removed afterwards) with the installed plugins,
/// and each bundled data file is compared with the verifier's installed copy.
/// Throws InputError when the bundle is malformed, altered after it was made, or badly signed.
BundleVerification verify_bundle(const std::string& bytes, const std::string& what,
                                 const BundleVerifyOptions& options = {});

/// The largest bundle file read (the reader's own limits are below it: 256 MiB of members).
inline constexpr std::uintmax_t kMaxBundleBytes = 300ull << 20;

/// True when `bytes` start like a runsafe bundle (a ustar archive whose first member is
/// RUNSAFE-BUNDLE): lets `runsafe verify` accept a trace or a bundle.
bool looks_like_bundle(std::string_view bytes);

/// The Ed25519 public key of a private key file, PEM (what to hand to an auditor's trusted-key
/// directory). Throws Error when the file is not an Ed25519 private key.
std::string ed25519_public_pem(const std::filesystem::path& private_key);

}  // namespace runsafe
