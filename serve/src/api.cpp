// Request parsing and response bodies of the HTTP API (docs/http-api.md).
#include "api.hpp"

#include "runsafe/strict_json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "engine_options.hpp"
#include "runsafe/display.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/plausibility.hpp"
#include "runsafe/records.hpp"
#include "runsafe/text.hpp"
#include "runsafe/units.hpp"
#include "runsafe/version.hpp"

namespace runsafe::serve {

using nlohmann::json;

namespace {

int cli_exit_code_of(const std::string& kind) {
  if (kind == "usage") return 64;
  if (kind == "input") return 3;
  if (kind == "not_applicable") return 2;
  if (kind == "internal") return 4;
  return -1;
}

const char* type_name(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "a list";
    case json::value_t::object: return "an object";
    case json::value_t::discarded: return "nothing";
    default: return "a number";
  }
}

// The fields of one request object: unknown fields, duplicated aliases and wrong types are
// usage errors (the CLI's exit 64), named with the endpoint.
class Fields {
 public:
  Fields(const std::string& body, std::string where, std::vector<std::string> accepted)
      : where_(std::move(where)), accepted_(std::move(accepted)) {
    try {
      // Strict: a repeated name is refused (with both positions), not "the last one wins"; the
      // server's json_bounds have already bounded size, nesting and values.
      j_ = parse_json_strict(body, "the body");
    } catch (const Error& e) {
      throw ApiError{400, "usage", fmt::format("{}: the body is not valid JSON: {}", where_, e.what())};
    } catch (const json::exception& e) {
      throw ApiError{400, "usage", fmt::format("{}: the body is not valid JSON: {}", where_, e.what())};
    }
    if (!j_.is_object())
      throw ApiError{400, "usage", fmt::format("{}: expected a JSON object of request fields, got {}", where_,
                                               type_name(j_))};
    for (const auto& [k, v] : j_.items()) {
      (void)v;
      if (std::find(accepted_.begin(), accepted_.end(), k) == accepted_.end())
        throw ApiError{400, "usage", fmt::format("{}: unknown field \"{}\" (accepted: {})", where_, k,
                                                 fmt::join(accepted_, ", "))};
    }
  }
  const json* get(const std::string& name) const {
    const auto it = j_.find(name);
    return it == j_.end() ? nullptr : &*it;
  }
  // One of two names of the same field (the trace's and the CLI's).
  std::pair<const json*, std::string> alias(const std::string& a, const std::string& b) const {
    const json* x = get(a);
    const json* y = get(b);
    if (x && y) throw usage(fmt::format("give \"{}\" or \"{}\" (the same field), not both", a, b));
    return x ? std::pair{x, a} : std::pair{y, y ? b : a};
  }
  std::optional<std::string> text(const std::string& name) const { return text_of(get(name), name); }
  std::optional<std::string> text_of(const json* v, const std::string& name) const {
    if (!v) return std::nullopt;
    if (!v->is_string()) throw usage(fmt::format("field \"{}\" must be a string, got {}", name, type_name(*v)));
    return v->get<std::string>();
  }
  std::optional<bool> boolean(const std::string& name) const {
    const json* v = get(name);
    if (!v) return std::nullopt;
    if (!v->is_boolean()) throw usage(fmt::format("field \"{}\" must be true or false, got {}", name, type_name(*v)));
    return v->get<bool>();
  }
  std::optional<double> number(const std::string& name) const {
    const json* v = get(name);
    if (!v) return std::nullopt;
    if (!v->is_number()) throw usage(fmt::format("field \"{}\" must be a number, got {}", name, type_name(*v)));
    const double d = v->get<double>();
    if (!std::isfinite(d)) throw usage(fmt::format("field \"{}\" must be a finite number", name));
    return d;
  }
  // A list of strings, or one comma-separated string (the CLI's form).
  std::optional<std::vector<std::string>> list(const json* v, const std::string& name) const {
    if (!v) return std::nullopt;
    std::vector<std::string> out;
    if (v->is_string()) {
      const std::string s = v->get<std::string>();
      std::size_t pos = 0;
      while (pos <= s.size()) {
        const auto c = s.find(',', pos);
        const std::string item = s.substr(pos, c == std::string::npos ? std::string::npos : c - pos);
        if (!item.empty()) out.push_back(item);
        if (c == std::string::npos) break;
        pos = c + 1;
      }
      return out;
    }
    if (!v->is_array())
      throw usage(fmt::format("field \"{}\" must be a list of strings (or one comma-separated string), got {}",
                              name, type_name(*v)));
    for (const auto& x : *v) {
      if (!x.is_string()) throw usage(fmt::format("field \"{}\": every item must be a string, got {}", name, type_name(x)));
      out.push_back(x.get<std::string>());
    }
    return out;
  }
  // A period: a number or a text, checked as the CLI checks --teq (finite, > 0; else an input error).
  double period(const std::string& a, const std::string& b) const {
    const auto [v, name] = alias(a, b);
    if (!v) throw usage(fmt::format("field \"{}\" (T_eq [s]) is required", a));
    if (v->is_string()) return input_period(name, v->get<std::string>());
    if (!v->is_number())
      throw usage(fmt::format("field \"{}\" must be a number (T_eq [s]), got {}", name, type_name(*v)));
    const double d = v->get<double>();
    if (!std::isfinite(d)) return input_period(name, fmt::format("{}", d));  // defensive: JSON numbers are finite
    if (!(d > 0.0)) return input_period(name, v->dump());
    return d;
  }
  const json& root() const { return j_; }
  ApiError usage(const std::string& what) const { return ApiError{400, "usage", where_ + ": " + what}; }

 private:
  static double input_period(const std::string& name, const std::string& text) {
    try {
      return cli::parse_period_option(name, text);
    } catch (const Error& e) {
      throw ApiError{400, "input", e.what()};
    }
  }
  json j_;
  std::string where_;
  std::vector<std::string> accepted_;
};

}  // namespace

namespace {
std::vector<PathAlias>& message_directories() {
  static std::vector<PathAlias> dirs;
  return dirs;
}
}  // namespace

void set_message_directories(const Engine& engine, const std::vector<std::filesystem::path>& plugin_dirs) {
  auto& d = message_directories();
  d.clear();
  d.push_back({engine.editions().directory(), "<editions>"});
  if (engine.ground()) d.push_back({engine.ground()->directory(), "<ground classes>"});
  for (const auto& p : plugin_dirs) d.push_back({p, "<plugins>"});
  for (auto& a : d) {
    std::error_code ec;
    const auto abs = std::filesystem::absolute(a.dir, ec);
    if (!ec) a.dir = abs;
  }
}

Reply error_reply(int status, const std::string& kind, const std::string& raw_message, const std::string& extra) {
  // First as the engine words an error verdict's message (so the message equals the trace's),
  // then the server's own directories elsewhere.
  const std::string message = relative_paths(relative_paths(raw_message), message_directories(), false);
  json e;
  e["status"] = status;
  e["class"] = kind;
  if (const int code = cli_exit_code_of(kind); code >= 0) e["cli_exit_code"] = code;
  e["message"] = message;
  // The same message for the page's Japanese view (the catalogue of runsafe/messages.hpp; a text
  // it does not know is the English one marked "(英語)").
  e["message_ja"] = translate_message(message, Language::ja);
  Reply r;
  r.status = status;
  r.body = "{\"error\": " + e.dump() + (extra.empty() ? std::string() : ",\n" + extra) + "}\n";
  return r;
}

namespace {
// The uploaded record's fields ("motion" and its options), as /api/check reads them; false when
// no record was given (its option fields are then refused).
bool read_motion_fields(const Fields& f, const ApiLimits& limits, std::optional<std::string>& text,
                        std::string& name, RecordOptions& options) {
  text = f.text("motion");
  if (!text) {
    for (const char* k : {"motion_name", "motion_format", "motion_units", "motion_dt"})
      if (f.get(k)) throw f.usage(fmt::format("field \"{}\" is only for an uploaded record (field \"motion\")", k));
    return false;
  }
  if (text->size() > limits.max_record_bytes)
    throw ApiError{413, "too_large",
                   fmt::format("field \"motion\": the record is {} bytes, the limit is {} bytes (max_record_bytes)",
                               text->size(), limits.max_record_bytes)};
  name = f.text("motion_name").value_or("upload");
  // A name only: it stands for the file in messages and the trace, and is never opened.
  if (name.empty() || name.find_first_of("/\\") != std::string::npos || name.size() > 255)
    throw f.usage("field \"motion_name\" must be a file name without directories (1-255 characters)");
  // It is echoed in messages and the trace: a NUL would cut a message, a line break forge a line.
  const auto control = [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; };
  if (std::any_of(name.begin(), name.end(), control))
    throw f.usage("field \"motion_name\" must not contain control characters (a NUL, line break or tab)");
  options.format = f.text("motion_format").value_or("auto");
  if (const auto u = f.text("motion_units")) {
    try {
      options.unit = parse_accel_unit(*u);
    } catch (const Error& e) {
      throw ApiError{400, "input", e.what()};
    }
  }
  if (const auto dt = f.number("motion_dt"); dt && *dt > 0.0) options.dt = *dt;
  return true;
}

std::optional<Motion> read_uploaded(const std::optional<std::string>& text, const std::string& name,
                                    const RecordOptions& options, const ApiLimits& limits) {
  if (!text) return std::nullopt;
  Motion m = parse_record(*text, name, options);
  // As read_record does for a file: an implausible time step is refused (fail closed).
  check_record_dt(m.dt(), utf8_or_escaped(name));
  if (m.size() > limits.max_record_samples)
    throw ApiError{413, "too_large", fmt::format("{}: the record has {} samples, the limit is {} (max_record_samples)",
                                                 name, m.size(), limits.max_record_samples)};
  return m;
}
}  // namespace

CheckInput parse_check(const std::string& body, const ApiLimits& limits, bool report, Language lang) {
  std::vector<std::string> accepted = {"edition", "ground_class", "ground",      "level",        "teq_s",
                                       "teq",     "motion",       "motion_name", "motion_format", "motion_units",
                                       "motion_dt", "lang", "strict"};
  if (report)
    for (const char* k : {"title", "precision", "figure_ground_classes", "no_figure", "no_verify"})
      accepted.push_back(k);
  const Fields f(body, report ? "/api/report" : "/api/check", accepted);
  CheckInput in;
  in.lang = lang;  // the server's --lang unless the request names one
  in.request.edition = f.text("edition").value_or("");
  const auto [g, gname] = f.alias("ground_class", "ground");
  in.request.ground_class = f.text_of(g, gname).value_or("");
  in.request.level = f.text("level").value_or("");
  in.request.teq_s = f.period("teq_s", "teq");
  // The CLI's --strict: a verdict resting on a plausibility warning is an error verdict (400).
  in.request.strict = f.boolean("strict").value_or(false);
  if (!read_motion_fields(f, limits, in.motion_text, in.motion_name, in.motion_options)) {
    if (in.request.ground_class.empty())
      throw f.usage("give \"ground_class\" (e.g. G3) or \"motion\" (the text of a ground-motion record)");
  }
  // The words of the summary view and of the report: "en" or "ja".
  if (const auto l = f.text("lang")) {
    try {
      in.lang = parse_language(*l);
    } catch (const Error& e) {
      throw f.usage(e.what());
    }
  }
  if (report) {
    if (const json* t = f.get("title")) {
      if (!t->is_object()) throw f.usage(fmt::format("field \"title\" must be an object, got {}", type_name(*t)));
      const std::pair<const char*, std::string TitleBlock::*> keys[] = {
          {"project", &TitleBlock::project},   {"structure_id", &TitleBlock::structure_id},
          {"structure_name", &TitleBlock::structure_name}, {"engineer", &TitleBlock::engineer},
          {"checker", &TitleBlock::checker},   {"date", &TitleBlock::date},
          {"revision", &TitleBlock::revision}};
      for (const auto& [k, v] : t->items()) {
        const std::string& key = k;  // clang 14 cannot capture a structured binding in a lambda
        const auto* hit = std::find_if(std::begin(keys), std::end(keys), [&](const auto& p) { return key == p.first; });
        if (hit == std::end(keys))
          throw f.usage(fmt::format("title: unknown key \"{}\" (expected project, structure_id, structure_name, "
                                    "engineer, checker, date, revision)", k));
        if (!v.is_string()) throw f.usage(fmt::format("title.{} must be a string, got {}", k, type_name(v)));
        in.title.*(hit->second) = v.get<std::string>();
      }
    }
    if (const auto p = f.number("precision")) {
      if (*p != std::floor(*p) || *p < 1 || *p > 17) throw f.usage("field \"precision\" must be a whole number 1-17");
      in.precision = static_cast<int>(*p);
    }
    in.report.classes = f.list(f.get("figure_ground_classes"), "figure_ground_classes").value_or(std::vector<std::string>{});
    in.report.no_figure = f.boolean("no_figure").value_or(false);
    in.report.no_verify = f.boolean("no_verify").value_or(false);
    in.report.motion_given = in.motion_text.has_value();
    in.report.threads = 1;  // the worker is the unit of concurrency
  }
  return in;
}

std::optional<Motion> read_uploaded_motion(const CheckInput& in, const ApiLimits& limits) {
  return read_uploaded(in.motion_text, in.motion_name, in.motion_options, limits);
}

std::optional<Motion> read_uploaded_motion(const NomogramInput& in, const ApiLimits& limits) {
  return read_uploaded(in.motion_text, in.motion_name, in.motion_options, limits);
}

Nomogram site_record_nomogram(Engine& engine, const NomogramInput& in, const ApiLimits& limits) {
  const std::optional<Motion> m = read_uploaded_motion(in, limits);
  if (!m) throw ApiError{400, "input", "/api/nomogram: no site record (field \"motion\") given"};
  NomogramOptions o = in.options;
  o.threads = 1;  // the worker is the unit of concurrency
  Nomogram n = build_nomogram(engine, o);
  // The record's own level (none when not given), as `runsafe nomogram --motion` draws it.
  if (!o.class_curves) n.level = o.level.empty() ? std::string() : canonical_level_id(o.level);
  add_site_curves(n, engine, o, std::span<const Motion>(&*m, 1), {in.motion_name}, std::nullopt);
  return n;
}

Reply check_reply(const Verdict& v, bool summary, Language lang, const std::filesystem::path& editions_dir) {
  const Trace& t = v.trace;
  const std::string trace = to_json(t);
  std::string extra;
  if (summary) {
    json s;
    DisplayOptions words;
    words.lang = lang;
    words.editions_dir = editions_dir;
    s["summary"] = cli::verdict_summary(v, words);
    s["headline"] = verdict_headline(t, lang);
    s["edition_title"] = cli::verdict_edition_title(t, words);  // the page's words (verdict and comparison column)
    s["comparison"] = t.message.empty() ? std::string() : verdict_comparison(t, words);
    s["vehicle"] = t.edition_vehicle;  // the edition's basis.vehicle ("" when it names none)
    s["status"] = t.status;
    s["indicative"] = t.indicative;
    std::vector<std::string> reasons;
    for (const auto& r : t.indicative_reasons) reasons.push_back(indicative_reason(t, r, lang));
    s["indicative_reasons"] = reasons;
    s["warnings"] = t.warnings;  // the verdict's plausibility warnings (also verdict.warnings in the trace)
    // The governing motion: the largest response (for "max" the one the verdict takes).
    if (!t.motions.empty()) {
      const auto it = std::max_element(t.motions.begin(), t.motions.end(),
                                       [](const TraceMotion& a, const TraceMotion& b) { return a.response < b.response; });
      s["governing_motion"] = {{"label", it->label}, {"file", it->file}, {"response", it->response},
                               {"unit", it->unit}, {"combination", t.combination}, {"motions", t.motions.size()}};
    } else {
      s["governing_motion"] = nullptr;
    }
    std::string d = s.dump();
    d.pop_back();  // the closing brace: the trace follows as raw JSON
    extra = d.substr(1) + ",\n\"trace\": " + trace;
  }
  Reply r;
  r.headers = {{"X-Runsafe-Verdict", t.status},
               {"X-Runsafe-Exit-Code", std::to_string(exit_code(v.status))},
               {"X-Runsafe-Warnings", std::to_string(t.warnings.size())}};
  if (v.status == VerdictStatus::pass || v.status == VerdictStatus::fail) {
    r.body = summary ? "{" + extra + "}\n" : trace;
    return r;
  }
  const bool na = v.status == VerdictStatus::not_applicable;
  Reply e = error_reply(na ? 422 : 400, na ? "not_applicable" : "input", v.message,
                        summary ? extra : "\"trace\": " + trace);
  e.headers = r.headers;
  return e;
}

CompareInput parse_compare(const std::string& body, Language lang) {
  const Fields f(body, "/api/compare", {"ground_class", "ground", "level", "teq_s", "teq", "lang"});
  CompareInput in;
  in.lang = lang;
  if (const auto l = f.text("lang")) {  // as /api/check: the words of the summary view
    try {
      in.lang = parse_language(*l);
    } catch (const Error& e) {
      throw f.usage(e.what());
    }
  }
  const auto [g, gname] = f.alias("ground_class", "ground");
  in.ground = f.text_of(g, gname).value_or("");
  if (in.ground.empty()) throw f.usage("field \"ground_class\" (e.g. G3) is required");
  in.level = f.text("level").value_or("");
  in.teq = f.period("teq_s", "teq");
  return in;
}

Reply compare_reply(const std::vector<Verdict>& verdicts, bool summary, Language lang,
                    const std::filesystem::path& editions_dir) {
  const std::string list = cli::traces_json_array(verdicts);
  std::string extra = "\"traces\": " + list;
  if (summary) {
    // The words of `runsafe compare --lang`: a row per edition, in the order of the traces.
    DisplayOptions words;
    words.lang = lang;
    words.editions_dir = editions_dir;
    const json rows = cli::compare_rows_json(verdicts, words, &cli::shown);
    extra = "\"rows\": " + rows.dump() + ",\n" + extra;
  }
  for (const auto& v : verdicts)
    if (v.status == VerdictStatus::error)
      return error_reply(400, "input", fmt::format("{}: {}", v.trace.request.edition, v.message), extra);
  Reply r;
  r.body = summary ? "{" + extra + "}\n" : list;
  return r;
}

NomogramInput parse_nomogram(const std::string& body, const ApiLimits& limits, Language lang) {
  const Fields f(body, "/api/nomogram",
                 {"editions", "ground_classes", "ground", "level", "index", "teq_min", "teq_max", "teq_step", "mark",
                  "mark_label", "per_motion", "format", "lang", "width", "class_curves", "motion", "motion_name",
                  "motion_format", "motion_units", "motion_dt"});
  NomogramInput in;
  // A site record (the page's upload): its own response curve over T_eq (site_record_nomogram()).
  (void)read_motion_fields(f, limits, in.motion_text, in.motion_name, in.motion_options);
  NomogramOptions& o = in.options;
  o.editions = f.list(f.get("editions"), "editions").value_or(std::vector<std::string>{});
  const auto [g, gname] = f.alias("ground_classes", "ground");
  o.ground_classes = f.list(g, gname).value_or(std::vector<std::string>{});
  o.level = f.text("level").value_or("");
  try {
    o.index = cli::parse_index(f.text("index").value_or("SI"), "index");
  } catch (const Error& e) {
    throw f.usage(e.what());
  }
  o.teq_first = f.number("teq_min").value_or(o.teq_first);
  o.teq_last = f.number("teq_max").value_or(o.teq_last);
  o.teq_step = f.number("teq_step").value_or(o.teq_step);
  // The grid size before teq_grid() allocates it (a tiny step must not allocate gigabytes).
  if (o.teq_first > 0.0 && o.teq_last >= o.teq_first && o.teq_step > 0.0) {
    const double n = std::floor((o.teq_last - o.teq_first) / o.teq_step) + 1.0;
    if (n > static_cast<double>(limits.max_grid_points))
      throw ApiError{400, "input", fmt::format("/api/nomogram: the T_eq grid {}–{} s step {} s has {} points, the "
                                               "limit is {} (max_grid_points): give a larger teq_step",
                                               o.teq_first, o.teq_last, o.teq_step, n, limits.max_grid_points)};
  }
  try {
    (void)teq_grid(o.teq_first, o.teq_last, o.teq_step);  // its own message for a bad grid
  } catch (const Error& e) {
    throw ApiError{400, "input", e.what()};
  }
  o.per_motion_curves = f.boolean("per_motion").value_or(false);
  // false: the limit lines only (the page's figure of an uploaded site record, whose point is not
  // on any class's curve)
  o.class_curves = f.boolean("class_curves").value_or(true);
  if (const json* m = f.get("mark")) {
    try {
      if (m->is_string()) {
        in.mark = cli::parse_mark(m->get<std::string>(), "mark");
      } else if (m->is_array() && m->size() == 2 && (*m)[0].is_number() && (*m)[1].is_number()) {
        in.mark = cli::parse_mark(fmt::format("{},{}", (*m)[0].get<double>(), (*m)[1].get<double>()), "mark");
      } else {
        throw f.usage(fmt::format("field \"mark\" must be \"TEQ,VALUE\" or [TEQ, VALUE], got {}", m->dump()));
      }
    } catch (const Error& e) {
      throw ApiError{400, "input", e.what()};
    }
  }
  in.mark_label = f.text("mark_label").value_or("");
  o.lang = lang == Language::ja ? "ja" : "";  // the server's --lang unless the request names one
  if (const auto l = f.text("lang")) {
    if (*l != "en" && *l != "ja") throw f.usage(fmt::format("field \"lang\" must be en or ja, got \"{}\"", *l));
    o.lang = *l == "ja" ? "ja" : "";
  }
  if (const auto wd = f.number("width")) {  // the SVG's width, for the page on a narrow screen
    if (!(*wd >= 360 && *wd <= 1600)) throw f.usage(fmt::format("field \"width\" must be 360 … 1600, got {}", *wd));
    o.figure_width = *wd;
  }
  in.format = f.text("format").value_or("json");
  if (in.format != "json" && in.format != "svg" && in.format != "csv")
    throw f.usage(fmt::format("field \"format\" must be json, svg or csv, got \"{}\"", in.format));
  json key = {{"editions", o.editions}, {"classes", o.ground_classes}, {"level", o.level},
              {"index", to_string(o.index)}, {"first", o.teq_first}, {"last", o.teq_last},
              {"step", o.teq_step}, {"per_motion", o.per_motion_curves}, {"class_curves", o.class_curves}};
  in.cache_key = key.dump();
  return in;
}

std::string nomogram_json(const Nomogram& n) {
  json j;
  j["index"] = to_string(n.index);
  j["level"] = n.level;
  j["unit"] = n.unit;
  j["limits"] = json::array();
  for (const auto& l : n.limits)
    j["limits"].push_back({{"edition", l.edition}, {"title", l.title}, {"unit", l.unit}, {"clause", l.clause},
                           {"plugin", l.plugin}, {"teq_min", l.teq_min}, {"teq_max", l.teq_max},
                           {"teq", l.teq}, {"value", l.value}});
  j["responses"] = json::array();
  for (const auto& r : n.responses) {
    json x = {{"ground_class", r.ground_class}, {"site_records", r.site_records}, {"level", r.level},
              {"combination", to_string(r.combination)},
              {"definition", r.definition},     {"editions", r.editions}, {"motion_labels", r.motion_labels},
              {"teq", r.teq},                    {"combined", r.combined}};
    if (n.per_motion_curves) x["per_motion"] = r.per_motion;
    j["responses"].push_back(std::move(x));
  }
  if (n.mark_teq)
    j["mark"] = {{"teq", *n.mark_teq}, {"value", *n.mark_value}, {"label", n.mark_label}};
  else
    j["mark"] = nullptr;
  j["notes"] = n.notes;
  return j.dump(2) + "\n";
}

std::string editions_json(const Engine& engine) {
  const EditionCatalog& c = engine.editions();
  json j;
  j["default_edition"] = c.default_edition();
  j["default_level"] = c.default_level();
  j["editions"] = json::array();
  for (const auto& e : c.editions())
    j["editions"].push_back({{"id", e.id},
                             {"title", e.title},
                             {"document", e.document},
                             {"publisher", e.publisher},
                             {"year", e.year},
                             {"index", e.response.symbol()},
                             {"unit", e.response.unit()},
                             {"plugin", e.plugin_name},
                             {"status", to_string(e.status)},
                             {"design_grade", design_grade(e.status)},
                             {"levels", e.levels},
                             {"basis_kind", e.basis_kind},
                             {"basis_vehicle", e.basis_vehicle},
                             {"combination", to_string(e.combination)},
                             {"teq_min", e.teq_min},
                             {"teq_max", e.teq_max},
                             {"file", e.file.filename().string()},
                             {"sha256", e.file_sha256}});
  return j.dump(2) + "\n";
}

std::string grounds_json(const Engine& engine) {
  json j;
  j["classes"] = json::array();
  j["not_shipped"] = {{"classes", json::array()}, {"levels", json::array()}};
  const GroundCatalog* g = engine.ground();
  if (!g) {
    j["error"] = engine.ground_error();
    return j.dump(2) + "\n";
  }
  for (const auto& c : g->classes()) {
    json levels = json::array();
    for (const auto& l : c.levels) {
      json motions = json::array();
      for (const auto& m : l.motions) motions.push_back(m.label);
      levels.push_back({{"id", l.id}, {"description", l.description}, {"status", to_string(l.status)},
                        {"design_grade", design_grade(l.status)}, {"motions", motions}});
    }
    j["classes"].push_back({{"id", c.id}, {"name", c.name}, {"description", c.description},
                            {"status", to_string(c.status)}, {"file", c.file.filename().string()},
                            {"sha256", c.file_sha256}, {"levels", levels}});
  }
  for (const auto& n : g->classes_not_shipped())
    j["not_shipped"]["classes"].push_back({{"id", n.id}, {"name", n.name}, {"reason", n.reason}});
  for (const auto& n : g->levels_not_shipped())
    j["not_shipped"]["levels"].push_back({{"id", n.id}, {"name", n.name}, {"reason", n.reason}});
  return j.dump(2) + "\n";
}

}  // namespace runsafe::serve
