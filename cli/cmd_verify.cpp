// runsafe verify: replay a trace with the data and plugins installed now; "reproduced" only when the
// verdict, every value (bit for bit) and every hash match.
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "engine_options.hpp"
#include "motion_args.hpp"
#include "runsafe/bundle.hpp"
#include "runsafe/strict_json.hpp"
#include "runsafe/confine.hpp"
#include "runsafe/records.hpp"
#include "runsafe/report.hpp"
#include "runsafe/summary.hpp"
#include "runsafe/text.hpp"
#include "runsafe/units.hpp"
#include "runsafe/output_file.hpp"

namespace runsafe::cli {

int verify_bundle_file(const std::string& file, const std::string& bytes, const EngineOptions& engine,
                       const std::string& trusted_keys, bool quiet, bool detail);  // cmd_bundle.cpp

namespace {
// Paths of the keys of `file` that `written` (the parsed trace written back) lacks.
void unread_keys(const nlohmann::json& file, const nlohmann::json& written, const std::string& at,
                 std::vector<std::string>& out) {
  if (file.is_object() && written.is_object()) {
    for (auto it = file.begin(); it != file.end(); ++it) {
      const std::string path = at.empty() ? it.key() : at + "." + it.key();
      const auto w = written.find(it.key());
      if (w == written.end())
        out.push_back(utf8_or_escaped(path));
      else
        unread_keys(it.value(), *w, path, out);
    }
  } else if (file.is_array() && written.is_array()) {
    for (std::size_t i = 0; i < file.size() && i < written.size(); ++i)
      unread_keys(file[i], written[i], fmt::format("{}[{}]", at, i), out);
  }
}
}  // namespace

/// Reads a trace JSON file (shared with cmd_report.cpp).
Trace read_trace_file(const std::string& file) {
  note_input_file(file);  // no output of this run may replace it
  // a directory or FIFO is named as such (it was "not valid JSON ... unexpected end of input")
  require_regular_file(file, kMaxTraceBytes, "trace");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, "cannot open the trace file");
  std::ostringstream ss;
  ss << in.rdbuf();
  try {
    Trace t = trace_from_json(ss.str());
    // Keys the reader does not know are neither read nor verified: say so (review, minor list).
    std::vector<std::string> extra;
    unread_keys(parse_json_strict(ss.str(), file), nlohmann::json::parse(to_json(t)), "", extra);
    if (!extra.empty()) {
      // In the command's --lang (verify, report): the keys are the file's own and stay as written.
      const Language lang = message_language();
      std::string list;
      for (std::size_t i = 0; i < extra.size() && i < 5; ++i) list += (i ? ", " : "") + extra[i];
      if (extra.size() > 5) list += message_text("verify.more_keys", {{"n", std::to_string(extra.size() - 5)}}, lang);
      // The keys after the row, not as an argument: a key that is an English word the catalogue
      // knows ("time") would be translated as one.
      const std::string w = message_text("verify.unread_keys", {{"file", file}}, lang) + list;
      std::cerr << message_text("check.warning", {{"warning", w}}, lang) << "\n";
    }
    return t;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(file, 0, e.what());
  }
}

namespace {

struct VerifyArgs {
  EngineArgs engine;
  MotionArgs motions;
  std::string trace, json, trusted_keys;
  std::string lang = "en";  // --lang: the language of its messages
  bool quiet = false, detail = false;
};

// A bundle (`runsafe bundle`, cmd_bundle.cpp) is told from a trace by its first bytes.
bool is_bundle_file(const std::string& file, std::string& bytes) {
  std::ifstream in(file, std::ios::binary);
  char head[512];
  if (!in.read(head, sizeof head) || !looks_like_bundle(std::string_view(head, sizeof head))) return false;
  require_regular_file(file, kMaxBundleBytes, "bundle");
  in.seekg(0);
  std::ostringstream ss;
  ss << in.rdbuf();
  bytes = ss.str();
  return true;
}

int run(const VerifyArgs& a) {
  if (std::string bytes; is_bundle_file(a.trace, bytes)) {
    if (a.motions.given()) throw Error("verify " + a.trace + ": a bundle carries its own records: leave out --motion");
    if (!a.json.empty()) throw Error("verify " + a.trace + ": --json is for a trace file (a bundle holds its trace.json)");
    return verify_bundle_file(a.trace, bytes, a.engine.options(), a.trusted_keys, a.quiet, a.detail);
  }
  if (!a.trusted_keys.empty()) throw Error("--trusted-keys applies to a bundle (.rsb), not to a trace file");
  const Trace recorded = read_trace_file(a.trace);
  std::vector<Motion> motions = a.motions.read();
  Engine engine(a.engine.options());
  const VerifyResult r = verify_trace(engine, recorded, std::move(motions));
  if (!a.json.empty()) write_text_file(a.json, to_json(r.replay));
  // In --lang (the catalogue's verify.* rows): the verdict words and the causes by the catalogue;
  // the differences are the trace's field names and values, listed as they are.
  const Language lang = message_language();
  const bool ja = lang == Language::ja;
  if (r.reproduced) {
    if (!a.quiet)
      fmt::print("{}\n", message_text("verify.reproduced",
                                      {{"headline", verdict_headline(r.replay, lang)},
                                       {"comparison", verdict_comparison(r.replay, {4, lang, {}})},
                                       {"steps", plural(r.replay.steps.size(), "step")},
                                       {"files", plural(r.replay.data_files.size(), "data file")},
                                       {"n", std::to_string(r.replay.steps.size())},
                                       {"n_files", std::to_string(r.replay.data_files.size())}},
                                      lang));
    return 0;
  }
  if (!a.quiet) {
    // The root cause first, in words; then the consequences, numbered as in the report.
    fmt::print("{}\n", message_text("verify.not_reproduced", {{"cause", translate_message(r.root_cause, lang)}}, lang));
    fmt::print("{}\n", message_text("verify.differences",
                                    {{"recorded", ja ? verdict_word(recorded.status, lang) : recorded.status},
                                     {"replayed", ja ? verdict_word(r.replay.status, lang) : r.replay.status},
                                     {"differences", plural(r.differences.size(), "difference")},
                                     {"n", std::to_string(r.differences.size())}},
                                    lang));
    for (const auto& d : r.differences) fmt::print("  - {}\n", d.describe(a.detail));
    if (r.replay.status == "error")
      fmt::print("{}\n", message_text("bundle.v.replay_error", {{"message", translate_message(r.replay.message, lang)}},
                                      lang));
  }
  return 1;
}

const Registrar reg_verify("verify", 80, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<VerifyArgs>();
  auto* c = app.add_subcommand(
      "verify", "Replay a trace with the data and plugins installed now: exit 0 reproduced (verdict, "
                "values to the last bit and hashes match), 1 not reproduced (differences listed), 3 error");
  c->add_option("trace", args->trace, "Trace JSON written by `runsafe check --json`, or a bundle written by "
                                      "`runsafe bundle` (replayed from its own data)")->required();
  args->motions.add(c, false, "the trace was computed with");
  c->add_option("--trusted-keys", args->trusted_keys, "Bundle: a directory of trusted Ed25519 public keys (*.pem); "
                                                      "the bundle must be signed by one of them");
  c->add_option("--json", args->json, "Write the replayed trace to FILE ('-' = stdout)");
  c->add_flag("--detail", args->detail, "Also show each numeric difference bit by bit (absolute "
                                        "difference, units in the last place, IEEE-754 bits)");
  c->add_flag("-q,--quiet", args->quiet, "No output; the exit code tells");
  add_lang_option(c, args->lang,
                  "Language of the output and the messages (the JSON stays English): en (default) or ja");
  args->engine.add(c);
  c->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = run(*args);
  });
});

}  // namespace
}  // namespace runsafe::cli
