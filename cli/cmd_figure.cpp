// runsafe figure: renders a figure described in JSON (schema runsafe-figure/1) through the one
// figure layer (runsafe/figure.hpp) as SVG, or PNG/PDF through rsvg-convert (librsvg2-bin). The
// scripts that draw from tables (scripts/stability-compare.py) use it, so every chart of the
// project has the same ticks, palette and layout rules.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "engine_options.hpp"
#include "figure_output.hpp"
#include "runsafe/error.hpp"
#include "runsafe/figure.hpp"
#include "runsafe/strict_json.hpp"

namespace runsafe::cli {
namespace {

using nlohmann::json;

// Strict reading: an unknown key is an error naming the accepted ones.
void check_keys(const json& j, const std::string& where, std::initializer_list<const char*> keys) {
  if (!j.is_object()) throw Error(fmt::format("figure spec: {} must be an object", where));
  for (const auto& [k, v] : j.items()) {
    bool ok = false;
    for (const char* a : keys) ok = ok || k == a;
    if (!ok) throw Error(fmt::format("figure spec: {}: unknown key '{}' (accepted: {})", where, k, fmt::join(keys, ", ")));
  }
}

template <class T>
T get(const json& j, const char* k, T def, const std::string& where) {
  if (!j.contains(k)) return def;
  try {
    return j.at(k).get<T>();
  } catch (const std::exception&) {
    throw Error(fmt::format("figure spec: {}.{}: wrong type ({})", where, k, j.at(k).type_name()));
  }
}

figure::Style style_of(const json& j, const std::string& where, figure::Style s = {}) {
  check_keys(j, where, {"colour", "width", "dash", "marker"});
  s.colour = get<std::string>(j, "colour", s.colour, where);
  s.width = get<double>(j, "width", s.width, where);
  s.dash = get<std::string>(j, "dash", s.dash, where);
  s.marker = get<std::string>(j, "marker", s.marker, where);
  return s;
}

figure::Axis axis_of(const json& j, const std::string& where) {
  check_keys(j, where, {"label", "min", "max", "log", "include_zero", "minor_grid"});
  figure::Axis a;
  a.label = get<std::string>(j, "label", "", where);
  if (j.contains("min")) a.min = get<double>(j, "min", 0, where);
  if (j.contains("max")) a.max = get<double>(j, "max", 0, where);
  a.log = get<bool>(j, "log", false, where);
  a.include_zero = get<bool>(j, "include_zero", true, where);
  a.minor_grid = get<bool>(j, "minor_grid", true, where);
  return a;
}

figure::Figure figure_of(const json& j) {
  check_keys(j, "figure", {"schema", "title", "subtitle", "panels", "columns", "width", "panel_height",
                           "shared_legend", "notes", "lang"});
  if (get<std::string>(j, "schema", "", "figure") != "runsafe-figure/1")
    throw Error("figure spec: \"schema\" must be \"runsafe-figure/1\"");
  figure::Figure f;
  f.title = get<std::string>(j, "title", "", "figure");
  f.subtitle = get<std::string>(j, "subtitle", "", "figure");
  f.columns = get<int>(j, "columns", 1, "figure");
  f.width = get<double>(j, "width", 1000, "figure");
  f.panel_height = get<double>(j, "panel_height", 420, "figure");
  f.shared_legend = get<bool>(j, "shared_legend", false, "figure");
  f.notes = get<std::vector<std::string>>(j, "notes", {}, "figure");
  f.lang = get<std::string>(j, "lang", "", "figure");
  if (!j.contains("panels") || !j.at("panels").is_array() || j.at("panels").empty())
    throw Error("figure spec: \"panels\" must be a non-empty array");
  std::size_t k = 0;
  for (const auto& pj : j.at("panels")) {
    const std::string w = fmt::format("panels[{}]", k++);
    check_keys(pj, w, {"title", "x", "y", "y2", "series", "rules", "bands", "marks", "height"});
    figure::Panel p;
    p.title = get<std::string>(pj, "title", "", w);
    p.height = get<double>(pj, "height", 0, w);
    if (pj.contains("x")) p.x = axis_of(pj.at("x"), w + ".x");
    if (pj.contains("y")) p.y = axis_of(pj.at("y"), w + ".y");
    if (pj.contains("y2")) p.y2 = axis_of(pj.at("y2"), w + ".y2");
    std::size_t i = 0;
    for (const auto& sj : pj.value("series", json::array())) {
      const std::string ws = fmt::format("{}.series[{}]", w, i);
      check_keys(sj, ws, {"label", "x", "y", "style", "style_index", "right_axis"});
      figure::Series s;
      s.label = get<std::string>(sj, "label", "", ws);
      s.x = get<std::vector<double>>(sj, "x", {}, ws);
      s.y = get<std::vector<double>>(sj, "y", {}, ws);
      if (s.x.size() != s.y.size()) throw Error(fmt::format("figure spec: {}: x and y differ in length", ws));
      s.style = figure::series_style(static_cast<std::size_t>(get<int>(sj, "style_index", static_cast<int>(i), ws)));
      if (sj.contains("style")) s.style = style_of(sj.at("style"), ws + ".style", s.style);
      s.right_axis = get<bool>(sj, "right_axis", false, ws);
      p.series.push_back(std::move(s));
      ++i;
    }
    i = 0;
    for (const auto& rj : pj.value("rules", json::array())) {
      const std::string wr = fmt::format("{}.rules[{}]", w, i++);
      check_keys(rj, wr, {"value", "vertical", "label", "style", "right_axis", "legend"});
      figure::Rule r;
      r.value = get<double>(rj, "value", 0, wr);
      r.vertical = get<bool>(rj, "vertical", false, wr);
      r.label = get<std::string>(rj, "label", "", wr);
      if (rj.contains("style")) r.style = style_of(rj.at("style"), wr + ".style", r.style);
      r.right_axis = get<bool>(rj, "right_axis", false, wr);
      r.legend = get<bool>(rj, "legend", false, wr);
      p.rules.push_back(std::move(r));
    }
    i = 0;
    for (const auto& bj : pj.value("bands", json::array())) {
      const std::string wb = fmt::format("{}.bands[{}]", w, i++);
      check_keys(bj, wb, {"lo", "hi", "label", "fill", "right_axis"});
      figure::Band b;
      b.lo = get<double>(bj, "lo", 0, wb);
      b.hi = get<double>(bj, "hi", 0, wb);
      b.label = get<std::string>(bj, "label", "", wb);
      b.fill = get<std::string>(bj, "fill", b.fill, wb);
      b.right_axis = get<bool>(bj, "right_axis", false, wb);
      p.bands.push_back(std::move(b));
    }
    i = 0;
    for (const auto& mj : pj.value("marks", json::array())) {
      const std::string wm = fmt::format("{}.marks[{}]", w, i++);
      check_keys(mj, wm, {"x", "y", "label", "colour", "legend", "ring"});
      figure::Mark m;
      m.x = get<double>(mj, "x", 0, wm);
      m.y = get<double>(mj, "y", 0, wm);
      m.label = get<std::string>(mj, "label", "", wm);
      m.colour = get<std::string>(mj, "colour", m.colour, wm);
      m.legend = get<bool>(mj, "legend", true, wm);
      m.ring = get<bool>(mj, "ring", false, wm);
      p.marks.push_back(std::move(m));
    }
    f.panels.push_back(std::move(p));
  }
  return f;
}

struct FigureArgs {
  std::string spec, out;
  std::string lang = "en";  // --lang: the language of its messages
};

int run(const FigureArgs& a) {
  const std::string text = read_text_file(a.spec);
  // Strict: a repeated key is an error naming both positions, not its last value (issue 23).
  const json j = parse_json_strict(text, a.spec);
  const std::string svg = figure::render(figure_of(j)).svg;
  write_figure(a.out, svg);
  return 0;
}

const Registrar reg_figure("figure", 62, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<FigureArgs>();
  auto* c = app.add_subcommand("figure",
                               "Render a figure described in JSON (schema runsafe-figure/1, docs/figures.md) as SVG, "
                               "PNG or PDF (exit 0 written, 3 error)");
  c->add_option("--spec", args->spec, "the figure as JSON")->required();
  c->add_option("--out", args->out, "FILE.svg, FILE.png or FILE.pdf (PNG/PDF through rsvg-convert)")->required();
  add_lang_option(c, args->lang, "Language of the messages: en (default) or ja");
  c->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));
    exit_code = run(*args);
  });
});

}  // namespace
}  // namespace runsafe::cli
