// runsafe editions list|show ID: the editions in the provisions directory.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "engine_options.hpp"
#include "runsafe/hash.hpp"

namespace runsafe::cli {
namespace {

struct EditionsArgs {
  EngineArgs engine;
  std::string id;
  std::string lang = "en";  // --lang: the language of its messages
};

// `runsafe editions import`: a digitised SI_L (or PV_L) curve plus its provenance → an edition.
struct ImportArgs {
  EngineArgs engine;
  std::string csv, index = "SI", id, title, document, publisher = "Railway Technical Research Institute (RTRI)",
                   figure, method, error, digitised_by, out, levels_source, clause_limit;
  std::vector<std::string> levels{"L1"};
  int year = 0;
  bool force = false;
};

std::string q(const std::string& s) { return nlohmann::json(s).dump(); }  // a YAML double-quoted scalar

// Reads "T_eq,value" rows (a header line and '#' comments allowed). Errors name file and line.
void read_curve(const std::string& file, std::vector<double>& teq, std::vector<double>& val) {
  note_input_file(file);  // no output of this run may replace it
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, "cannot open the digitised curve");
  std::string line;
  std::size_t n = 0;
  bool header_seen = false;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::vector<std::string> f;
    std::size_t pos = 0;
    while (true) {
      const auto c = line.find_first_of(",;\t", pos);
      std::string x = line.substr(pos, c == std::string::npos ? std::string::npos : c - pos);
      x.erase(0, x.find_first_not_of(' '));
      x.erase(x.find_last_not_of(' ') + 1);
      f.push_back(x);
      if (c == std::string::npos) break;
      pos = c + 1;
    }
    auto number = [&](const std::string& x, double& v) {
      const auto r = std::from_chars(x.data(), x.data() + x.size(), v);
      return r.ec == std::errc() && r.ptr == x.data() + x.size() && std::isfinite(v);
    };
    double t = 0.0, v = 0.0;
    if (f.size() != 2)
      throw InputError(file, n, fmt::format("expected 2 fields (T_eq [s], value), got {}", f.size()));
    if (!number(f[0], t) || !number(f[1], v)) {
      if (!header_seen && teq.empty()) {  // one header line, e.g. "T_eq_s,SI_L_cm_s"
        header_seen = true;
        continue;
      }
      throw InputError(file, n, fmt::format("expected two numbers (T_eq [s], value), got \"{}\"", line));
    }
    if (!(t > 0.0)) throw InputError(file, n, fmt::format("T_eq must be > 0 s, got {}", f[0]));
    if (!(v > 0.0)) throw InputError(file, n, fmt::format("the limit value must be > 0, got {}", f[1]));
    if (!teq.empty() && !(t > teq.back()))
      throw InputError(file, n, fmt::format("T_eq must increase strictly: {} s after {} s", f[0], teq.back()));
    teq.push_back(t);
    val.push_back(v);
  }
  if (teq.size() < 2) throw InputError(file, 0, fmt::format("needs at least 2 points, found {}", teq.size()));
}

std::string numbers(const std::vector<double>& v) {
  std::string o;
  for (double x : v) o += (o.empty() ? "" : ", ") + fmt::format("{}", x);
  return o;
}

int import_curve(const ImportArgs& a) {
  if (a.index != "SI" && a.index != "PV") throw Error("editions import: --index must be SI or PV");
  std::vector<double> teq, val;
  read_curve(a.csv, teq, val);
  const bool si = a.index == "SI";
  const std::string quantity = si ? "SI_L" : "PV_L";
  std::string levels;
  for (const auto& l : a.levels) levels += (levels.empty() ? "" : ", ") + l;
  const std::string source = fmt::format("digitised from {}, {} ({}); estimated error {}", a.document, a.figure,
                                         a.method, a.error);
  std::string y;
  y += fmt::format("# {} digitised from the printed standard ({}, {}) with `runsafe editions import`.\n", quantity,
                   a.document, a.figure);
  y += "# Status digitised: verdicts on it are decided if the ground-class data is printed or digitised too.\n";
  y += "schema: runsafe-edition/1\n";
  y += fmt::format("id: {}\ntitle: {}\ndocument: {}\npublisher: {}\nyear: {}\n", a.id, q(a.title), q(a.document),
                   q(a.publisher), a.year);
  y += "status: digitised\n";
  y += fmt::format("scope:\n  levels: [{}]\n  source: {}\n", levels, q(a.levels_source));
  y += fmt::format("basis:\n  kind: standard\n");
  y += fmt::format("plugin: {{name: {}, min_version: \"1.0.0\"}}\n", si ? "si-envelope" : "pv-table");
  y += fmt::format("index: {}\n", a.index);
  // The SI definition of the RSA editions (docs/authoring-editions.md); stated as an assumption.
  y += "si_definition: {spectrum: PSV, damping: 0.05, t1_s: 0.1, t2_s: 2.5, step_s: 0.01,\n"
       "                normalisation: per_range, rule: trapezoid}\n";
  y += "structure: {damping: 0.05}\ncombination: max\n";
  y += fmt::format("teq_range_s: [{}, {}]\n", teq.front(), teq.back());
  const std::string clause = a.clause_limit.empty() ? a.document + ", clause not known" : a.clause_limit;
  y += fmt::format("clauses:\n  response: {}\n  limit: {}\n  verdict: {}\n", q(fmt::format("{}: response {}", clause, a.index)),
                   q(fmt::format("{}: {} ({})", clause, quantity, a.figure)),
                   q(fmt::format("{}: running safety holds if {} <= {}", clause, a.index, quantity)));
  y += fmt::format("limit:\n  teq_s: [{}]\n  values: [{}]\n  unit: cm/s\n  interpolation: linear\n  source: {}\n",
                   numbers(teq), numbers(val), q(source));
  y += "assumptions:\n";
  y += "  - id: si-definition\n    text: \"the response index uses runsafe's RSA definition (PSV, h = 0.05, 0.1-2.5 s, "
       "divided by 2.4 s, max over the design motions); check it against the standard's text\"\n"
       "    alternatives: [\"edit si_definition and combination to the standard's definition\"]\n";
  y += "  - id: interpolation\n    text: \"linear interpolation in T_eq between the digitised points\"\n"
       "    alternatives: [\"log-log interpolation\", \"more digitised points\"]\n";
  y += "provenance:\n";
  y += fmt::format("  document: {}\n  figure: {}\n  method: {}\n  estimated_error: {}\n", q(a.document), q(a.figure),
                   q(a.method), q(a.error));
  if (!a.digitised_by.empty()) y += fmt::format("  digitised_by: {}\n", q(a.digitised_by));
  y += fmt::format("  curve_file: {}\n  curve_sha256: {}\n  points: \"{}\"\n",
                   q(std::filesystem::path(a.csv).filename().string()), sha256_file(a.csv), teq.size());

  // Validated like any other edition: parsed by the strict loader and bound to its plugin, in a
  // directory of its own, before the output file exists.
  const std::filesystem::path out(a.out);
  std::error_code ec;
  if (std::filesystem::exists(out, ec) && !a.force)
    throw Error(fmt::format("editions import: '{}' exists (give --force to replace it)", a.out));
  const auto dir = std::filesystem::temp_directory_path() /
                   fmt::format("runsafe-import-{}", std::hash<std::string>{}(a.out + y));
  std::filesystem::create_directories(dir);
  const auto probe = dir / (a.id + ".yaml");
  write_text_file(probe.string(), y);
  try {
    EngineOptions o = a.engine.options();
    o.provisions_dir = dir;
    Engine engine(o);
    engine.provision(a.id);
  } catch (...) {
    std::filesystem::remove_all(dir, ec);
    throw;
  }
  std::filesystem::remove_all(dir, ec);
  write_text_file(a.out, y);
  fmt::print("wrote {}: edition {} ({} from {} points, T_eq {}–{} s, status digitised, levels {})\n", a.out, a.id,
             quantity, teq.size(), teq.front(), teq.back(), levels);
  return 0;
}

EditionCatalog catalog(const EngineArgs& a) {
  return EditionCatalog::load(a.provisions.empty() ? EditionCatalog::default_directory()
                                                   : std::filesystem::path(a.provisions));
}

int list(const EditionsArgs& a) {
  const EditionCatalog c = catalog(a.engine);
  fmt::print("{}\n", shown(fmt::format("editions in {}", c.directory().string())));
  // Columns as wide as their longest entry (ids of 34 characters and more stay aligned).
  std::size_t wid = 7, wplug = 6, wstat = 6;
  for (const auto& e : c.editions()) {
    wid = std::max(wid, e.id.size());
    wplug = std::max(wplug, e.plugin_name.size());
    wstat = std::max(wstat, std::string(to_string(e.status)).size());
  }
  fmt::print("  {:<{}} {:>5} {:>5} {:<{}} {:<{}} {}\n", "edition", wid, "year", "index", "plugin", wplug, "status",
             wstat, "title");
  for (const auto& e : c.editions())
    fmt::print("{} {:<{}} {:>5} {:>5} {:<{}} {:<{}} {}\n", e.id == c.default_edition() ? "*" : " ", e.id, wid, e.year,
               e.response.symbol(), e.plugin_name, wplug, to_string(e.status), wstat,
               edition_title(e.id, e.title, message_language(), c.directory()));  // --lang ja: the translations file's
  if (!c.default_edition().empty()) fmt::print("(* default edition, from {})\n", c.defaults_file().filename().string());
  return 0;
}

// The limit's parameters as text: a T_eq table (teq_s plus the arrays of its length) as aligned
// columns, several (T_eq, value) pairs a line; scalars and parameter maps one a line.
std::string limit_text(const Edition& e) {
  const nlohmann::json j = nlohmann::json::parse(e.limit_json);
  auto scalar = [](const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); };
  std::string o;
  std::vector<std::string> cols;  // the table's columns: teq_s first
  std::size_t rows = 0;
  if (j.contains("teq_s") && j["teq_s"].is_array()) {
    rows = j["teq_s"].size();
    cols.push_back("teq_s");
    for (const auto& [k, v] : j.items())
      if (k != "teq_s" && v.is_array() && v.size() == rows) cols.push_back(k);
  }
  for (const auto& [k, v] : j.items()) {
    if (std::find(cols.begin(), cols.end(), k) != cols.end()) continue;
    if (v.is_object()) {
      std::string parts;
      for (const auto& [pk, pv] : v.items()) parts += (parts.empty() ? "" : ", ") + pk + ": " + scalar(pv);
      o += fmt::format("  {}: {}\n", k, parts);
    } else {
      o += fmt::format("  {}: {}\n", k, scalar(v));
    }
  }
  if (rows == 0) return o;
  const std::string unit = j.contains("unit") && j["unit"].is_string() ? j["unit"].get<std::string>() : "";
  const std::string sym = std::string(e.response.symbol()) + "_L";
  // Headings: "T_eq [s]", "SI_L [cm/s]" for `values`, the key for any other column.
  std::vector<std::string> head;
  for (const auto& c : cols)
    head.push_back(c == "teq_s" ? "T_eq [s]" : c == "values" ? sym + (unit.empty() ? "" : " [" + unit + "]") : c);
  std::vector<std::size_t> w(cols.size());
  for (std::size_t i = 0; i < cols.size(); ++i) {
    w[i] = head[i].size();
    for (const auto& v : j[cols[i]]) w[i] = std::max(w[i], scalar(v).size());
  }
  const std::size_t per_line = cols.size() <= 2 ? 4 : 2;  // (T_eq, value) groups side by side
  const std::size_t lines = (rows + per_line - 1) / per_line;
  auto group = [&](auto cell) {
    std::string g;
    for (std::size_t i = 0; i < cols.size(); ++i) g += fmt::format("{}{:>{}}", i == 0 ? "" : "  ", cell(i), w[i]);
    return g;
  };
  o += "  ";
  for (std::size_t k = 0; k < std::min(per_line, rows); ++k)
    o += (k ? "    " : "") + group([&](std::size_t i) { return head[i]; });
  o += "\n";
  // Column-major: read down the first group of columns, then the next.
  for (std::size_t r = 0; r < lines; ++r) {
    std::string line = "  ";
    for (std::size_t k = 0; k < per_line; ++k) {
      const std::size_t idx = k * lines + r;
      if (idx >= rows) break;
      line += (k ? "    " : "") + group([&](std::size_t i) { return scalar(j[cols[i]][idx]); });
    }
    o += line + "\n";
  }
  return o;
}

int show(const EditionsArgs& a) {
  const EditionCatalog c = catalog(a.engine);
  const Edition& e = c.at(a.id);
  fmt::print("id           {}\ntitle        {}\ndocument     {}\npublisher    {}\nyear         {}\n", e.id,
             edition_title(e.id, e.title, message_language(), c.directory()), e.document, e.publisher, e.year);
  std::string levels;
  for (const auto& l : e.levels) levels += (levels.empty() ? "" : ", ") + l;
  fmt::print("status       {}{}\nlevels       {} ({})\nbasis        {}{}{}\n", to_string(e.status),
             design_grade(e.status) ? "" : " (verdicts on it are indicative)", levels, e.levels_source, e.basis_kind,
             e.basis_vehicle.empty() ? std::string() : fmt::format("; vehicle: {}", e.basis_vehicle),
             e.basis_criterion.empty() ? std::string() : fmt::format("; criterion: {}", e.basis_criterion));
  fmt::print("file         {}\nsha256       {}\n", shown(e.file.string()), e.file_sha256);
  fmt::print("plugin       {} (>= {})\nindex        {}\n", e.plugin_name, e.plugin_min_version,
             e.response.symbol());
  fmt::print("response     {}\n", e.response.describe());
  fmt::print("combination  {}\nT_eq range   [{}, {}] s\n", to_string(e.combination), e.teq_min, e.teq_max);
  fmt::print("clauses      response: {}\n             limit: {}\n             verdict: {}\n",
             e.clause("response"), e.clause("limit"), e.clause("verdict"));
  fmt::print("limit\n{}", limit_text(e));
  fmt::print("assumptions\n");
  for (const auto& x : e.assumptions) {
    fmt::print("  - {}: {}\n", x.id, x.text);
    for (const auto& alt : x.alternatives) fmt::print("      alternative: {}\n", alt);
  }
  if (!e.provenance.empty()) fmt::print("provenance\n");
  for (const auto& [k, v] : e.provenance) fmt::print("  {}: {}\n", k, v);
  return 0;
}

const Registrar reg_editions("editions", 22, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<EditionsArgs>();
  auto* c = app.add_subcommand("editions", "List the editions (also `runsafe editions` alone), show one, or import a "
                                           "digitised curve");
  c->require_subcommand(0, 1);
  auto* l = c->add_subcommand("list", "List the editions (the default is starred)");
  auto* s = c->add_subcommand("show", "Show one edition: definition, limit data, assumptions");
  s->add_option("id", args->id, "Edition id")->required();
  args->engine.add(l);
  args->engine.add(s);
  // Before or after the subcommand (fallthrough), for list, show and import alike.
  add_lang_option(c, args->lang, "Language of the messages: en (default) or ja");
  l->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = list(*args);
  });
  args->engine.add(c);  // `runsafe editions --provisions DIR` lists too
  c->callback([c, args, &exit_code] {
    set_message_language(parse_language(args->lang));
    if (c->get_subcommands().empty()) exit_code = list(*args);
  });
  s->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = show(*args);
  });

  auto ia = std::make_shared<ImportArgs>();
  auto* im = c->add_subcommand("import", "Turn a digitised SI_L (or PV_L) curve (CSV: T_eq [s], value [cm/s]) and "
                                         "its digitisation provenance into an edition file with status digitised "
                                         "(validated like any other edition)");
  im->add_option("curve", ia->csv, "CSV of the digitised points: T_eq [s], value [cm/s] (one header line allowed)")
      ->required();
  im->add_option("--out", ia->out, "Edition file to write (e.g. provisions/my-edition.yaml)")->required();
  im->add_option("--id", ia->id, "Edition id ([a-z0-9._-]+)")->required();
  im->add_option("--title", ia->title, "Edition title")->required();
  im->add_option("--document", ia->document, "The printed document digitised (title, edition)")->required();
  im->add_option("--year", ia->year, "Year of the document")->required();
  im->add_option("--figure", ia->figure, "Figure or table digitised (e.g. 'Fig. 7.3.2')")->required();
  im->add_option("--method", ia->method, "How it was digitised (tool, manual points, scan resolution)")->required();
  im->add_option("--error", ia->error, "Estimated digitisation error (e.g. '±2 cm/s')")->required();
  im->add_option("--levels-source", ia->levels_source, "Where the seismic levels of the check come from")->required();
  im->add_option("--level", ia->levels, "Seismic level the edition applies to (repeatable; default L1)");
  im->add_option("--index", ia->index, "SI (default) or PV")->check(CLI::IsMember({"SI", "PV"}));
  im->add_option("--publisher", ia->publisher, "Publisher (default RTRI)");
  im->add_option("--digitised-by", ia->digitised_by, "Who digitised it");
  im->add_option("--clause", ia->clause_limit, "Clause reference of the limit (default: \"<document>, clause not known\")");
  im->add_flag("--force", ia->force, "Replace an existing --out file");
  ia->engine.add(im);
  im->callback([ia, args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = import_curve(*ia);
  });
});

}  // namespace
}  // namespace runsafe::cli
