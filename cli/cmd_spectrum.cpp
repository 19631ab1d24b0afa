// runsafe spectrum: PGA, PGV, the check's SI (the edition's definition) first, then the named
// presets and a user definition; CSV spectrum.
#include <fmt/format.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "engine_options.hpp"
#include "motion_args.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/demo.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/error.hpp"
#include "runsafe/messages.hpp"
#include "runsafe/records.hpp"
#include "runsafe/si.hpp"
#include "runsafe/signal.hpp"
#include "runsafe/spectrum.hpp"

namespace runsafe::cli {
namespace {

struct SpectrumArgs {
  std::string file;
  std::string lang = "en";  // --lang: the language of its messages
  std::string format = "auto";
  std::string units;
  double dt = 0.0;
  bool dt_given = false;  // --dt present (so --dt 0 or --dt -1 reaches validation)
  std::string column, time_column, decimal;
  std::string component;
  bool json = false;
  std::string csv;
  // user-defined SI
  std::string si_kind = "PSV";
  double si_damping = 0.05;
  double si_t1 = 0.1, si_t2 = 2.5, si_step = 0.01;
  std::string si_norm = "none";
  double csv_damping = 0.05;
  std::string edition;     // whose SI comes first (default: defaults.yaml's edition)
  std::string provisions;  // edition directory (default: the data-location policy's)
};

nlohmann::json si_json(const SiResult& r) {
  const auto& d = r.definition;
  return nlohmann::json{{"name", d.name},
          {"value", r.display_value()},
          {"unit", d.display_unit()},
          {"definition",
           {{"spectrum", spectrum_kind_name(d.spectrum)},
            {"damping", d.damping},
            {"t1_s", d.t1},
            {"t2_s", d.t2},
            {"step_s", d.step},
            {"rule", d.rule},
            {"normalisation", d.normalisation == SiNormalisation::none ? "1" : "1/(T2-T1)"},
            {"text", d.describe()}}}};
}

int run(const SpectrumArgs& a) {
  Motion m = [&] {
    if (a.file.empty()) return demo_motion();
    RecordOptions o;
    o.format = a.format;
    if (!a.units.empty()) o.unit = parse_accel_unit(a.units);
    if (a.dt_given) o.dt = a.dt;
    apply_plain_options(o, a.column, a.time_column, a.decimal);
    o.component = a.component;
    return read_record(a.file, o);
  }();

  SiDefinition user;
  user.name = "user";
  user.spectrum = parse_spectrum_kind(a.si_kind);
  user.damping = a.si_damping;
  user.t1 = a.si_t1;
  user.t2 = a.si_t2;
  user.step = a.si_step;
  if (a.si_norm == "none")
    user.normalisation = SiNormalisation::none;
  else if (a.si_norm == "range")
    user.normalisation = SiNormalisation::per_range;
  else
    throw Error(fmt::format("--si-norm must be 'none' or 'range', got '{}'", a.si_norm));

  // The check's SI first, taken from the edition itself (never retyped here), so what this command
  // calls "SI" is what a check compares with SI_L; the presets and the user's follow, by name.
  const EditionCatalog catalog = EditionCatalog::open(
      a.provisions.empty() ? EditionCatalog::default_directory() : std::filesystem::path(a.provisions));
  const std::string edition_id = a.edition.empty() ? catalog.default_edition() : a.edition;
  if (edition_id.empty())
    throw Error("the edition directory names no default edition (defaults.yaml); give --edition");
  const SiDefinition check_si = check_si_definition(catalog.at(edition_id));
  const std::string applies = "of this record; the check applies it to the crest response";
  const std::vector<SiDefinition> defs = {check_si, housner_si(0.05), japanese_si(), user};
  std::vector<SiResult> res;
  for (const auto& d : defs) res.push_back(spectral_intensity(m, d));
  const double pga = m.pga(), v = pgv(m);

  if (!a.csv.empty()) {
    const auto periods = period_grid(0.1, 2.5, 0.01);
    const Spectrum s = response_spectrum(m, periods, a.csv_damping);
    std::string out = fmt::format("# response spectrum of {} (h = {:g})\n", m.provenance().source, a.csv_damping);
    out += "T_s,SD_m,SV_mps,PSV_mps,PSA_mps2,SA_mps2\n";
    for (std::size_t k = 0; k < periods.size(); ++k)
      out += fmt::format("{:.4f},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}\n", periods[k], s.sd[k], s.sv[k],
                         s.psv[k], s.psa[k], s.sa[k]);
    write_output_file(a.csv, out);  // nothing half-written; never over the record itself
  }

  if (a.json) {
    nlohmann::json j;
    j["motion"] = {{"source", m.provenance().source},
                   {"format", m.provenance().format},
                   {"sha256", m.provenance().sha256},
                   {"dt_s", m.dt()},
                   {"samples", m.size()},
                   {"duration_s", m.duration()}};
    j["pga"] = {{"value", pga * 100.0}, {"unit", "cm/s2"}};
    j["pgv"] = {{"value", v * 100.0}, {"unit", "cm/s"}, {"baseline", "none"}};
    j["si"] = nlohmann::json::array();
    for (const auto& r : res) j["si"].push_back(si_json(r));
    j["si"][0]["edition"] = edition_id;
    j["si"][0]["applies_to"] = applies;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  // --lang ja: the labels and sentences by the catalogue, the SI definitions' words translated
  // (response_definition_text); numbers, names and symbols as they are.
  const Language lang = message_language();
  const auto say = [&](const std::string& id, const MessageArgs& args) { return message_text(id, args, lang); };
  std::cout << say("spectrum.motion", {{"source", m.provenance().source}}) << "\n";
  std::cout << say("spectrum.samples", {{"n", std::to_string(m.size())},
                                        {"dt", fmt::format("{:g}", m.dt())},
                                        {"duration", fmt::format("{:.2f}", m.duration())}})
            << "\n";
  std::cout << say("spectrum.pga", {{"value", fmt::format("{:10.3f}", pga * 100.0)}}) << "\n";
  std::cout << say("spectrum.pgv", {{"value", fmt::format("{:10.3f}", v * 100.0)}}) << "\n";
  for (std::size_t k = 0; k < res.size(); ++k) {
    const auto& r = res[k];
    std::cout << fmt::format("SI {:<7}{:10.3f} {:<5} {}\n", r.definition.name, r.display_value(),
                             r.definition.display_unit(), response_definition_text(r.definition.describe(), lang));
    if (k == 0) std::cout << say("spectrum.check_si", {{"edition", edition_id}}) << "\n";
  }
  return 0;
}

const Registrar reg_spectrum("spectrum", 10, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<SpectrumArgs>();
  auto* c = app.add_subcommand("spectrum", "PGA, PGV and SI of a record (or the built-in demo motion); the first SI is the check's "
                               "(the edition's definition) of this record; the check applies it to the crest response");
  c->add_option("file", args->file, "record file (plain text/CSV: t,a or one column with --motion-dt); "
                                    "omit for the built-in demo motion");
  // The same spellings as check/verify/report (--motion-*); the short forms stay accepted.
  c->add_option("--motion-format,--format", args->format, "record format (auto, plain, ...)")->capture_default_str();
  c->add_option("--motion-units,--units", args->units,
                "acceleration unit of a file that states none: gal, m/s2, g (no default)");
  auto* dt_opt = c->add_option("--motion-dt,--dt", args->dt, "time step of a one-column file [s]");
  // The same column options as check, simulate and batch (a header-row name, or a number from 1).
  add_plain_options(c, args->column, args->time_column, args->decimal);
  c->add_option("--component", args->component, "component of a multi-component file (NS, EW, UD)");
  c->add_option("--edition", args->edition,
                "edition whose SI definition comes first (default: the default edition)");
  c->add_option("--provisions", args->provisions, "Edition directory (default: $RUNSAFE_PROVISIONS_DIR, "
                                                  "else the shipped provisions/)");
  c->add_flag("--json", args->json, "print JSON with units and each SI's definition");
  c->add_option("--csv", args->csv, "write the spectrum T, SD, SV, PSV, PSA, SA (0.1-2.5 s) to this CSV");
  c->add_option("--csv-damping", args->csv_damping, "damping of the CSV spectrum")->capture_default_str();
  c->add_option("--si-kind", args->si_kind, "user SI: spectrum PSV or SV")->capture_default_str();
  c->add_option("--si-damping", args->si_damping, "user SI: damping ratio")->capture_default_str();
  c->add_option("--si-t1", args->si_t1, "user SI: lower period [s]")->capture_default_str();
  c->add_option("--si-t2", args->si_t2, "user SI: upper period [s]")->capture_default_str();
  c->add_option("--si-step", args->si_step, "user SI: period step [s]")->capture_default_str();
  c->add_option("--si-norm", args->si_norm, "user SI: normalisation 'none' (c=1) or 'range' (c=1/(T2-T1))")
      ->capture_default_str();
  add_lang_option(c, args->lang,
                  "Language of the output and the messages (the JSON stays English): en (default) or ja");
  c->footer(
      "Examples:\n"
      "  runsafe spectrum                                  # built-in demo motion\n"
      "  runsafe spectrum kob.ns --motion-units gal --json\n"
      "  runsafe spectrum acc.txt --motion-dt 0.01 --motion-units g --csv spectrum.csv\n"
      "  runsafe spectrum rec.csv --si-kind SV --si-damping 0.2 --si-norm range");
  c->callback([args, dt_opt, &exit_code] {
    set_message_language(parse_language(args->lang));
    args->dt_given = dt_opt->count() > 0;
    exit_code = run(*args);
  });
});

}  // namespace
}  // namespace runsafe::cli
