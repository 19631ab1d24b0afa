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
  // In verify's --lang (the catalogue's bundle.v.* rows): ids, hashes, paths and the differences'
  // field names as they are.
  const Language lang = message_language();
  const auto say = [&](const std::string& id, const MessageArgs& args = {}) {
    fmt::print("{}\n", message_text(id, args, lang));
  };
  say("bundle.v.head", {{"file", file},
                        {"members", plural(v.members, "member")},
                        {"n", std::to_string(v.members)},
                        {"manifest", v.manifest_sha256.substr(0, 16)},
                        {"by", v.created_by}});
  if (!v.signed_)
    say("bundle.v.unsigned");
  else if (!v.trusted)
    say("bundle.v.signed", {{"key", v.signer_fingerprint}});
  else if (*v.trusted)
    say("bundle.v.trusted", {{"key", v.signer_fingerprint}, {"as", v.trusted_as}, {"dir", trusted_keys}});
  else
    say("bundle.v.not_trusted", {{"key", v.signer_fingerprint}, {"dir", trusted_keys}});
  if (v.signed_ == false && v.trusted.has_value()) say("bundle.v.unsigned_untrusted");
  const auto& r = v.replay;
  if (!v.self_check.empty()) say("bundle.v.inconsistent", {{"why", translate_message(v.self_check, lang)}});
  if (r.reproduced) {
    DisplayOptions d;
    d.lang = lang;
    say("bundle.v.reproduced", {{"headline", verdict_headline(r.replay, lang)},
                                {"comparison", verdict_comparison(r.replay, d)},
                                {"steps", plural(r.replay.steps.size(), "step")},
                                {"n", std::to_string(r.replay.steps.size())}});
  } else {
    say("bundle.v.not_reproduced", {{"cause", translate_message(r.root_cause, lang)}});
    for (const auto& d : r.differences) fmt::print("  - {}\n", d.describe(detail));
    if (r.replay.status == "error") say("bundle.v.replay_error", {{"message", translate_message(r.replay.message, lang)}});
  }
  std::size_t same = 0, absent = 0;
  std::vector<const BundleFileStatus*> differ;
  for (const auto& f : v.files) {
    if (f.installed == BundleFileStatus::Installed::identical) ++same;
    else if (f.installed == BundleFileStatus::Installed::absent) ++absent;
    else differ.push_back(&f);
  }
  say("bundle.v.installed", {{"files", plural(same, "data file")},
                             {"n", std::to_string(same)},
                             {"differ", std::to_string(differ.size())},
                             {"absent", std::to_string(absent)}});
  for (const auto* f : differ)
    say("bundle.v.differs", {{"member", f->member},
                             {"role", f->role},
                             {"name", f->name},
                             {"sha256", f->sha256.substr(0, 16)},
                             {"path", f->installed_path}});
  say(v.ok() ? "bundle.v.verified" : "bundle.v.not_verified");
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
