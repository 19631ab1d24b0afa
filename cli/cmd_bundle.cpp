// runsafe bundle: one file for an auditor (runsafe/bundle.hpp, docs/bundle.md); and the bundle half
// of `runsafe verify` (verify_bundle_file, called by cmd_verify.cpp for a .rsb file).
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "engine_options.hpp"
#include "motion_args.hpp"
#include "runsafe/bundle.hpp"
#include "runsafe/confine.hpp"
#include "runsafe/summary.hpp"

namespace runsafe::cli {

Trace read_trace_file(const std::string& file);  // cmd_verify.cpp

namespace {

// The --motion records with the options MotionArgs::read() would read them with.
std::vector<BundleMotion> bundle_motions(const MotionArgs& m) {
  std::vector<BundleMotion> out;
  (void)m.read();  // the same checks of the option counts, and the same errors
  for (std::size_t i = 0; i < m.files.size(); ++i) {
    auto pick = [&](const auto& v) { return v.size() == 1 ? v.front() : v.at(i); };
    BundleMotion b;
    b.file = m.files[i];
    b.options.format = m.formats.empty() ? std::string("auto") : pick(m.formats);
    if (!m.units.empty()) b.options.unit = parse_accel_unit(pick(m.units));
    if (!m.dts.empty() && pick(m.dts) > 0.0) b.options.dt = pick(m.dts);
    out.push_back(std::move(b));
  }
  return out;
}

struct BundleArgs {
  std::string lang = "en";  // --lang: the language of its messages
  EngineArgs engine;
  MotionArgs motions;
  std::string trace, out, sign, public_key;
  bool quiet = false;
};

int run_bundle(const BundleArgs& a) {
  const Trace t = read_trace_file(a.trace);
  Engine engine(a.engine.options());
  BundleOptions o;
  o.motions = bundle_motions(a.motions);
  o.sign_key = a.sign;
  const std::string bytes = make_bundle(engine, t, o);
  write_text_file(a.out, bytes);
  if (!a.public_key.empty()) write_text_file(a.public_key, ed25519_public_pem(a.sign));
  if (!a.quiet)
    fmt::print("bundle {}: {} ({}), {} KiB, {}\n", a.out, verdict_headline(t), verdict_comparison(t),
               (bytes.size() + 1023) / 1024, a.sign.empty() ? "unsigned" : "signed with " + a.sign);
  return 0;
}

}  // namespace

/// `runsafe verify BUNDLE`: prints what was checked and returns the exit code (0 ok, 1 not).
int verify_bundle_file(const std::string& file, const std::string& bytes, const EngineOptions& engine,
                       const std::string& trusted_keys, bool quiet, bool detail) {
  BundleVerifyOptions o;
  o.engine = engine;
  o.trusted_keys = trusted_keys;
  const BundleVerification v = verify_bundle(bytes, file, o);
  if (quiet) return v.ok() ? 0 : 1;
  fmt::print("bundle    {}: {}, each matching MANIFEST.sha256 (manifest sha256 {}); made by {}\n", file,
             plural(v.members, "member"), v.manifest_sha256.substr(0, 16), v.created_by);
  if (!v.signed_)
    fmt::print("signed    no: nothing says who made this bundle (runsafe bundle --sign KEY signs one)\n");
  else if (!v.trusted)
    fmt::print("signed    by Ed25519 key sha256:{} (valid signature; give --trusted-keys DIR to decide trust)\n",
               v.signer_fingerprint);
  else if (*v.trusted)
    fmt::print("signed    by Ed25519 key sha256:{}: trusted ({} in {})\n", v.signer_fingerprint, v.trusted_as, trusted_keys);
  else
    fmt::print("signed    by Ed25519 key sha256:{}: NOT trusted (no key in {} matches)\n", v.signer_fingerprint,
               trusted_keys);
  if (v.signed_ == false && v.trusted.has_value())
    fmt::print("trust     NOT trusted: the bundle is unsigned and --trusted-keys asks for a trusted signer\n");
  const auto& r = v.replay;
  if (!v.self_check.empty()) fmt::print("trace     NOT consistent: {}\n", v.self_check);
  if (r.reproduced)
    fmt::print("replay    reproduced from the bundle's own data: {} ({}), {}, every value and hash identical\n",
               verdict_headline(r.replay), verdict_comparison(r.replay), plural(r.replay.steps.size(), "step"));
  else {
    fmt::print("replay    NOT reproduced from the bundle's own data: {}\n", r.root_cause);
    for (const auto& d : r.differences) fmt::print("  - {}\n", d.describe(detail));
    if (r.replay.status == "error") fmt::print("  replay error: {}\n", r.replay.message);
  }
  std::size_t same = 0, absent = 0;
  std::vector<const BundleFileStatus*> differ;
  for (const auto& f : v.files) {
    if (f.installed == BundleFileStatus::Installed::identical) ++same;
    else if (f.installed == BundleFileStatus::Installed::absent) ++absent;
    else differ.push_back(&f);
  }
  fmt::print("installed {} identical to this installation's, {} different, {} not installed here\n",
             plural(same, "data file"), differ.size(), absent);
  for (const auto* f : differ)
    fmt::print("  - DIFFERS: {} ({} {}): the bundle's SHA-256 {}, the installed {} has another\n", f->member, f->role,
               f->name, f->sha256.substr(0, 16), f->installed_path);
  fmt::print("{}\n", v.ok() ? "verified: the bundle reproduces from its own data, which matches this installation's"
                            : "NOT verified (above)");
  return v.ok() ? 0 : 1;
}

namespace {

const Registrar reg_bundle("bundle", 81, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BundleArgs>();
  auto* c = app.add_subcommand(
      "bundle", "Write one audit file of a trace: the trace, every data file it names, the plugin's identity and "
                "hash, the report and a SHA-256 manifest, optionally Ed25519-signed; `runsafe verify FILE.rsb` "
                "replays it (docs/bundle.md; exit 0 written, 3 error)");
  c->add_option("trace", args->trace, "Trace JSON written by `runsafe check --json`")->required();
  c->add_option("--out", args->out, "The bundle file to write (e.g. check.rsb)")->required();
  args->motions.add(c, false, "the trace was computed with");
  c->add_option("--sign", args->sign, "Sign the manifest with this Ed25519 private key (PEM: `openssl genpkey "
                                      "-algorithm ed25519 -out KEY`)");
  c->add_option("--public-key", args->public_key,
                "Also write the signing key's public half (PEM) to FILE, for the auditor's --trusted-keys directory")
      ->needs(c->get_option("--sign"));
  c->add_flag("-q,--quiet", args->quiet, "No output; the exit code tells");
  args->engine.add(c);
  add_lang_option(c, args->lang, "Language of the messages: en (default) or ja");
  c->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = run_bundle(*args);
  });
});

}  // namespace

}  // namespace runsafe::cli
