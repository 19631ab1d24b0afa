// runsafe._runsafe: the pybind11 binding of the kernel (docs/python.md). Thin on purpose: every
// number comes from the same kernel call the CLI makes (so Python equals the CLI bit for bit);
// the Pythonic surface (keyword arguments, Result, Record, dask) is in runsafe/__init__.py.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fmt/format.h>

#include <map>
#include <memory>
#include <tuple>
#include <optional>
#include <string>
#include <vector>

#include "command_core.hpp"  // cli/: compare_editions, compare_rows_json (shared with the CLI and serve)
#include "runsafe/batch.hpp"
#include "runsafe/bundle.hpp"
#include "runsafe/builtin_plugins.hpp"
#include "runsafe/data_status.hpp"
#include "runsafe/derive_job.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/paths.hpp"
#include "runsafe/error.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/records.hpp"
#include "runsafe/si.hpp"
#include "runsafe/spectrum.hpp"
#include "runsafe/trace.hpp"
#include "runsafe/units.hpp"
#include "runsafe/version.hpp"

namespace py = pybind11;
using namespace runsafe;

namespace {

py::array_t<double> to_numpy(std::span<const double> v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

std::vector<double> from_numpy(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                               const char* what) {
  if (a.ndim() != 1) throw Error(fmt::format("{}: expected a one-dimensional array, got {} dimensions", what, a.ndim()));
  return {a.data(), a.data() + a.size()};
}

EngineOptions engine_options(const std::vector<std::string>& plugin_dirs, const std::string& plugin_sources,
                             const std::string& provisions_dir, const std::string& ground_dir) {
  EngineOptions o;
  for (const auto& d : plugin_dirs) o.plugin_dirs.emplace_back(d);
  o.provisions_dir = provisions_dir;
  o.ground_dir = ground_dir;
  if (plugin_sources == "auto")
    o.plugin_sources = PluginSources::dynamic_then_builtin;
  else if (plugin_sources == "builtin")
    o.plugin_sources = PluginSources::builtin_only;
  else if (plugin_sources == "modules")
    o.plugin_sources = PluginSources::dynamic_only;
  else
    throw Error(fmt::format("plugins: expected 'auto', 'builtin' or 'modules', got '{}'", plugin_sources));
  return o;
}

py::dict provenance_dict(const Provenance& p) {
  py::dict d;
  d["source"] = p.source;
  d["format"] = p.format;
  d["station"] = p.station;
  d["component"] = p.component;
  d["event"] = p.event;
  d["sha256"] = p.sha256;
  d["notes"] = p.notes;
  d["unit"] = p.unit;
  d["unit_origin"] = p.unit_origin;
  return d;
}

SiDefinition si_definition_from(const py::dict& d) {
  SiDefinition s;
  for (auto item : d) {
    const std::string k = py::str(item.first);
    if (k == "name") s.name = item.second.cast<std::string>();
    else if (k == "spectrum") s.spectrum = parse_spectrum_kind(item.second.cast<std::string>());
    else if (k == "damping") s.damping = item.second.cast<double>();
    else if (k == "t1") s.t1 = item.second.cast<double>();
    else if (k == "t2") s.t2 = item.second.cast<double>();
    else if (k == "step") s.step = item.second.cast<double>();
    else if (k == "normalisation") {
      const auto n = item.second.cast<std::string>();
      if (n == "none") s.normalisation = SiNormalisation::none;
      else if (n == "range" || n == "per_range") s.normalisation = SiNormalisation::per_range;
      else throw Error(fmt::format("SI definition: normalisation must be 'none' or 'range', got '{}'", n));
    } else
      throw Error(fmt::format("SI definition: unknown key '{}' (known: name, spectrum, damping, t1, t2, "
                              "step, normalisation)", k));
  }
  return s;
}

py::dict edition_dict(const Edition& e, const std::string& default_id) {
  py::dict d;
  d["id"] = e.id;
  d["title"] = e.title;
  d["document"] = e.document;
  d["publisher"] = e.publisher;
  d["year"] = e.year;
  d["status"] = to_string(e.status);
  d["levels"] = e.levels;
  d["basis"] = e.basis_kind;
  d["vehicle"] = e.basis_vehicle;  // the vehicle model behind the limit ("" when not stated)
  d["plugin"] = e.plugin_name;
  d["index"] = to_string(e.response.index);
  d["unit"] = e.response.unit();
  d["teq_range_s"] = py::make_tuple(e.teq_min, e.teq_max);
  d["file"] = e.file.string();
  d["default"] = e.id == default_id;
  return d;
}

py::dict ground_class_dict(const GroundClass& g) {
  py::dict d;
  d["id"] = g.id;
  d["name"] = g.name;
  d["status"] = to_string(g.status);
  d["standard"] = g.standard;
  py::list levels;
  for (const auto& l : g.levels) {
    py::dict ld;
    ld["id"] = l.id;
    ld["status"] = to_string(l.status);
    ld["description"] = l.description;
    ld["motions"] = l.motions.size();
    levels.append(ld);
  }
  d["levels"] = levels;
  d["file"] = g.file.string();
  return d;
}

py::dict verdict_dict(const Verdict& v) {
  py::dict d;
  d["status"] = to_string(v.status);
  d["index"] = to_string(v.index);
  d["response"] = v.response;
  d["limit"] = v.limit;
  d["unit"] = v.unit;
  d["utilisation"] = v.utilisation;
  d["margin"] = v.margin;
  d["message"] = v.message;
  d["indicative"] = v.indicative;
  d["indicative_reasons"] = v.indicative_reasons;
  d["warnings"] = v.warnings;
  d["exit_code"] = exit_code(v.status);
  const Trace& t = v.trace;
  d["edition"] = t.request.edition;
  d["edition_status"] = t.edition_status;
  d["vehicle"] = t.edition_vehicle;  // the edition's basis.vehicle ("" when it names none)
  d["edition_title"] = t.edition_title;  // what the limit rests on, as check prints it beside the verdict
  d["edition_levels"] = t.edition_levels;
  d["ground_status"] = t.ground_status;
  d["combination"] = t.combination;
  py::list motions;
  for (const auto& mo : t.motions) {
    py::dict m(py::arg("label") = mo.label, py::arg("file") = mo.file, py::arg("sha256") = mo.sha256,
               py::arg("response") = mo.response, py::arg("unit") = mo.unit);
    if (mo.samples > 0) {  // the record's description, as in the trace JSON
      m["pga_gal"] = mo.pga_gal;
      m["dt_s"] = mo.dt_s;
      m["duration_s"] = mo.duration_s;
      m["samples"] = mo.samples;
      m["input_unit"] = mo.input_unit;
      m["unit_origin"] = mo.unit_origin;
    }
    motions.append(m);
  }
  d["motions"] = motions;
  d["trace_json"] = to_json(t);
  return d;
}

/// Runs rows [begin, end) of a batch file on `engine`; returns the CSV lines, JSON lines and status
/// counts of exactly those rows (the slices of the whole run's outputs, batch.hpp slice_batch_input).
/// The caller holds the engine exclusively; the GIL is released (only kernel objects are touched).
py::dict run_batch_rows(Engine& engine, const std::string& csv, std::size_t begin, std::size_t end,
                        bool allow_outside) {
  std::string out_csv, out_jsonl;
  BatchSummary s;
  std::vector<std::string> extra;
  std::size_t rows = 0;
  {
    py::gil_scoped_release release;
    const BatchInput whole = read_batch_csv(csv);
    rows = batch_row_count(whole);
    extra = whole.extra_columns;
    const BatchInput input = slice_batch_input(whole, begin, end);
    BatchRunner runner(engine);
    runner.allow_motion_outside(allow_outside);
    s = runner.run(input, [&](const BatchResult& r) {
      append_batch_csv_line(out_csv, r);
      append_batch_json_line(out_jsonl, r);
    });
  }
  py::dict d;
  d["csv"] = py::bytes(out_csv);
  d["jsonl"] = py::bytes(out_jsonl);
  d["header"] = batch_csv_header(extra);
  d["rows"] = rows;
  d["counts"] = py::dict(py::arg("pass") = s.pass, py::arg("fail") = s.fail,
                         py::arg("not_applicable") = s.not_applicable, py::arg("error") = s.error,
                         py::arg("invalid") = s.invalid);
  d["assessed"] = s.assessed;
  return d;
}

/// The engine as Python sees it: one kernel Engine, assess() with the GIL held (an Engine is not
/// safe for concurrent assess() calls, and the GIL serialises them).
class PyEngine {
 public:
  PyEngine(const std::vector<std::string>& plugin_dirs, const std::string& plugin_sources,
           const std::string& provisions_dir, const std::string& ground_dir)
      : engine_(engine_options(plugin_dirs, plugin_sources, provisions_dir, ground_dir)) {}

  py::dict assess(const std::string& edition, const std::string& ground, const std::string& level, double teq,
                  const std::optional<Motion>& motion, bool strict) {
    AssessmentRequest r;
    r.strict = strict;
    r.edition = edition;
    r.ground_class = ground;
    r.level = level;
    r.teq_s = teq;
    if (motion) r.motion = *motion;
    else if (ground.empty()) throw Error("check: give ground='G3' (a ground class) or motion=<record>");
    return verdict_dict(engine_.assess(r));
  }
  py::list editions() const {
    py::list l;
    for (const auto& e : engine_.editions().editions()) l.append(edition_dict(e, engine_.editions().default_edition()));
    return l;
  }
  py::list ground_classes() const {
    if (!engine_.ground()) throw Error(engine_.ground_error());
    py::list l;
    for (const auto& g : engine_.ground()->classes()) l.append(ground_class_dict(g));
    return l;
  }
  std::string default_edition() const { return engine_.editions().default_edition(); }
  /// The audit bundle of a trace (runsafe/bundle.hpp): the user records as files, read with the
  /// same options for every file (as `runsafe bundle --motion F --motion-units U`).
  py::bytes bundle(const std::string& trace_json, const std::vector<std::string>& motion_files,
                   const std::string& format, const std::optional<std::string>& units,
                   const std::optional<double>& dt, const std::string& sign_key) {
    BundleOptions o;
    for (const auto& f : motion_files) {
      BundleMotion m;
      m.file = f;
      m.options.format = format;
      if (units) m.options.unit = parse_accel_unit(*units);
      if (dt) m.options.dt = *dt;
      o.motions.push_back(std::move(m));
    }
    o.sign_key = sign_key;
    return py::bytes(make_bundle(engine_, trace_from_json(trace_json), o));
  }
  /// `runsafe compare --all` (every edition, in id order): {"rows": [...], "traces": [...]} as
  /// /api/compare?view=summary answers it, the rows' words in `lang` ("en" or "ja").
  std::string compare(const std::string& ground, const std::string& level, double teq, const std::string& lang) {
    if (ground.empty()) throw Error("compare: give ground='G3' (a ground class)");
    DisplayOptions words;
    words.lang = parse_language(lang);  // "unknown language 'de' (choices: en, ja)"
    words.editions_dir = engine_.editions().directory();
    const auto verdicts = cli::compare_editions(engine_, ground, level, teq);
    return "{\"rows\": " + cli::compare_rows_json(verdicts, words).dump() + ",\n\"traces\": " +
           cli::traces_json_array(verdicts) + "}\n";
  }
  /// A row block on this engine: its response cache carries over to the next block.
  py::dict batch_rows(const std::string& csv, std::size_t begin, std::size_t end, bool allow_outside) {
    return run_batch_rows(engine_, csv, begin, end, allow_outside);
  }

 private:
  Engine engine_;
};

/// run_batch_rows() on an engine of its own.
py::dict batch_rows(const std::string& csv, std::size_t begin, std::size_t end, bool allow_outside,
                    const std::vector<std::string>& plugin_dirs, const std::string& plugin_sources,
                    const std::string& provisions_dir, const std::string& ground_dir) {
  Engine engine(engine_options(plugin_dirs, plugin_sources, provisions_dir, ground_dir));
  return run_batch_rows(engine, csv, begin, end, allow_outside);
}

int batch_exit_code(std::size_t pass, std::size_t fail, std::size_t na, std::size_t error, std::size_t invalid) {
  BatchSummary s;
  s.pass = pass;
  s.fail = fail;
  s.not_applicable = na;
  s.error = error;
  s.invalid = invalid;
  return s.exit_code();
}

DeriveJobSpec derive_spec_from(const py::dict& d) {
  DeriveJobSpec s;
  for (auto item : d) {
    const std::string k = py::str(item.first);
    const py::handle v = item.second;
    if (k == "motions") s.motions = v.cast<std::string>();
    else if (k == "vehicle") s.vehicle = v.cast<std::string>();
    else if (k == "vehicle_config") s.vehicle_config = v.cast<std::string>();
    else if (k == "records") s.records = v.cast<std::string>();
    else if (k == "allow_motion_outside") s.records_anywhere = v.cast<bool>();
    else if (k == "template") s.edition_template = v.cast<std::string>();
    else if (k == "index") s.index = v.cast<std::string>();
    else if (k == "id") s.id = v.cast<std::string>();
    else if (k == "title") s.title = v.cast<std::string>();
    else if (k == "out") s.out = v.cast<std::string>();
    else if (k == "csv") s.csv = v.cast<std::string>();
    else if (k == "report") s.report = v.cast<std::string>();
    else if (k == "teq_min") s.teq_min = v.cast<double>();
    else if (k == "teq_max") s.teq_max = v.cast<double>();
    else if (k == "teq_step") s.teq_step = v.cast<double>();
    else if (k == "threads") s.threads = v.cast<unsigned>();
    else if (k == "si_from_filtered") s.si_from_filtered = v.cast<bool>();
    else if (k == "plugin_dirs") s.engine.plugin_dirs = v.cast<std::vector<std::filesystem::path>>();
    else if (k == "plugins") s.engine.plugin_sources = engine_options({}, v.cast<std::string>(), "", "").plugin_sources;
    else if (k == "ground_dir") s.engine.ground_dir = v.cast<std::string>();
    else throw Error(fmt::format("derive: unknown option '{}'", k));
  }
  return s;
}

/// A derive job kept alive on the Python side (a Dask worker keeps one per spec).
class PyDeriveJob {
 public:
  explicit PyDeriveJob(const py::dict& spec) : job_(std::make_unique<DeriveJob>(derive_spec_from(spec))) {}
  std::size_t motions() const { return job_->motion_count(); }
  std::size_t teq_count() const { return job_->teq_count(); }
  std::string identity() const { return job_->identity(); }
  std::vector<std::string> labels() const { return job_->labels(); }
  std::vector<std::string> skipped() const { return job_->skipped(); }
  std::vector<std::tuple<std::size_t, std::size_t, std::size_t>> units(std::size_t teq_block) const {
    std::vector<std::tuple<std::size_t, std::size_t, std::size_t>> out;
    for (const auto& u : job_->units(teq_block)) out.emplace_back(u.motion, u.teq_begin, u.teq_end);
    return out;
  }
  std::string run_unit(std::size_t motion, std::size_t teq_begin, std::size_t teq_end) const {
    py::gil_scoped_release release;
    return derive_part_json(job_->run_units({{motion, teq_begin, teq_end}}));
  }
  std::string command_line() const { return derive_command_line(job_->spec()); }
  py::dict merge(const std::vector<std::string>& parts) const {
    std::vector<std::pair<std::string, std::string>> files;
    {
      py::gil_scoped_release release;
      std::vector<DerivePart> ps;
      for (const auto& p : parts) ps.push_back(derive_part_from_json(p));
      files = job_->outputs(job_->merge(ps));
    }
    py::dict d;
    for (const auto& [k, v] : files) d[py::str(k)] = py::bytes(v);
    return d;
  }

 private:
  std::unique_ptr<DeriveJob> job_;
};

}  // namespace

PYBIND11_MODULE(_runsafe, m) {
  // The kernel links no plugin: the module brings the built-ins (runsafe/builtin_plugins.hpp).
  initialize_builtin_plugins();
  m.doc() = "runsafe kernel binding (use the runsafe package, not this module)";
  m.attr("__version__") = kEngineVersion;
  auto error = py::register_exception<Error>(m, "Error", PyExc_RuntimeError);
  py::register_exception<InputError>(m, "InputError", error.ptr());

  py::class_<Motion>(m, "Motion")
      .def(py::init([](const py::array_t<double, py::array::c_style | py::array::forcecast>& samples, double dt,
                       const std::string& units, const std::string& source) {
             Provenance p;
             p.source = source;
             p.unit_origin = "option";
             return Motion(from_numpy(samples, "samples"), dt, parse_accel_unit(units), 0.0, p);
           }),
           py::arg("samples"), py::arg("dt"), py::arg("units"), py::arg("source"))
      .def_property_readonly("samples", [](const Motion& mo) { return to_numpy(mo.samples()); })
      .def_property_readonly("dt", &Motion::dt)
      .def_property_readonly("t0", &Motion::t0)
      .def_property_readonly("size", &Motion::size)
      .def_property_readonly("duration", &Motion::duration)
      .def_property_readonly("pga", &Motion::pga)
      .def_property_readonly("provenance", [](const Motion& mo) { return provenance_dict(mo.provenance()); })
      .def("samples_in", [](const Motion& mo, const std::string& u) {
        const auto v = mo.samples_in(parse_accel_unit(u));
        return to_numpy(v);
      })
      .def("samples_sha256", [](const Motion& mo) { return motion_samples_sha256(mo); });

  m.def(
      "read_record",
      [](const std::string& path, const std::string& format, const std::optional<std::string>& units,
         const std::optional<double>& dt, const std::string& column, const std::string& component,
         const std::string& time_column, const std::string& decimal) {
        RecordOptions o;
        o.format = format;
        if (units) o.unit = parse_accel_unit(*units);
        o.dt = dt;
        // The CLI's --column / --time-column / --decimal, read by the same kernel functions (a
        // name or a number from 1; "comma" or "point"), so the messages are the CLI's.
        if (!column.empty()) choose_record_column(o, column, false, "column");
        if (!time_column.empty()) choose_record_column(o, time_column, true, "time_column");
        if (!decimal.empty()) o.decimal = parse_decimal_mark(decimal, "decimal");
        o.component = component;
        return read_record(path, o);
      },
      py::arg("path"), py::arg("format"), py::arg("units"), py::arg("dt"), py::arg("column"), py::arg("component"),
      py::arg("time_column"), py::arg("decimal"));
  m.def("record_formats", &record_formats);
  // The folder of the shipped data this extension reads (runsafe/paths.hpp, resolve_data_root).
  m.def("data_root", [] { return resolve_data_root().path.string(); });

  m.def(
      "spectrum",
      [](const Motion& mo, const py::array_t<double, py::array::c_style | py::array::forcecast>& periods,
         double damping) {
        const Spectrum s = response_spectrum(mo, from_numpy(periods, "periods"), damping);
        py::dict d;
        d["periods"] = to_numpy(s.periods);
        d["sd"] = to_numpy(s.sd);
        d["sv"] = to_numpy(s.sv);
        d["psv"] = to_numpy(s.psv);
        d["psa"] = to_numpy(s.psa);
        d["sa"] = to_numpy(s.sa);
        d["damping"] = s.damping;
        return d;
      },
      py::arg("motion"), py::arg("periods"), py::arg("damping"));
  m.def("period_grid", [](double t1, double t2, double step) { return to_numpy(period_grid(t1, t2, step)); });
  m.def(
      "si",
      [](const Motion& mo, const std::string& preset, const py::dict& custom, const std::string& edition,
         const std::string& provisions_dir) {
        SiDefinition def;
        if (preset == "edition") {
          // The check's SI, read from the edition as `runsafe spectrum` does (its first SI).
          const EditionCatalog cat = EditionCatalog::open(
              provisions_dir.empty() ? EditionCatalog::default_directory() : std::filesystem::path(provisions_dir));
          const std::string id = edition.empty() ? cat.default_edition() : edition;
          if (id.empty()) throw Error("si: the edition directory names no default edition; give edition=");
          def = check_si_definition(cat.at(id));
        } else if (preset == "housner") def = housner_si(0.05);
        else if (preset == "jp-si") def = japanese_si();
        else if (preset == "custom") def = si_definition_from(custom);
        else throw Error(fmt::format("si: definition must be 'edition', 'housner', 'jp-si' or a dict, got '{}'", preset));
        const SiResult r = spectral_intensity(mo, def);
        py::dict d;
        d["value"] = r.display_value();
        d["value_si"] = r.value_si;
        d["unit"] = r.definition.display_unit();
        d["name"] = r.definition.name;
        d["definition"] = r.definition.describe();
        return d;
      },
      py::arg("motion"), py::arg("preset"), py::arg("custom"), py::arg("edition") = "",
      py::arg("provisions_dir") = "");

  py::class_<PyEngine>(m, "Engine")
      .def(py::init<const std::vector<std::string>&, const std::string&, const std::string&, const std::string&>(),
           py::arg("plugin_dirs"), py::arg("plugins"), py::arg("provisions_dir"), py::arg("ground_dir"))
      .def("assess", &PyEngine::assess, py::arg("edition"), py::arg("ground"), py::arg("level"), py::arg("teq"),
           py::arg("motion"), py::arg("strict") = false)
      .def("editions", &PyEngine::editions)
      .def("ground_classes", &PyEngine::ground_classes)
      .def("default_edition", &PyEngine::default_edition)
      .def("compare", &PyEngine::compare, py::arg("ground"), py::arg("level"), py::arg("teq"), py::arg("lang"))
      .def("bundle", &PyEngine::bundle, py::arg("trace_json"), py::arg("motion_files"), py::arg("format"),
           py::arg("units"), py::arg("dt"), py::arg("sign_key"))
      .def("batch_rows", &PyEngine::batch_rows, py::arg("csv"), py::arg("begin"), py::arg("end"),
           py::arg("allow_outside"));

  m.def("batch_rows", &batch_rows, py::arg("csv"), py::arg("begin"), py::arg("end"), py::arg("allow_outside"),
        py::arg("plugin_dirs"), py::arg("plugins"), py::arg("provisions_dir"), py::arg("ground_dir"));
  m.def("batch_exit_code", &batch_exit_code);
  m.def("batch_row_count", [](const std::string& csv) { return batch_row_count(read_batch_csv(csv)); });

  py::class_<PyDeriveJob>(m, "DeriveJob")
      .def(py::init<const py::dict&>(), py::arg("spec"))
      .def_property_readonly("motions", &PyDeriveJob::motions)
      .def_property_readonly("teq_count", &PyDeriveJob::teq_count)
      .def_property_readonly("identity", &PyDeriveJob::identity)
      .def_property_readonly("labels", &PyDeriveJob::labels)
      .def_property_readonly("skipped", &PyDeriveJob::skipped)
      .def("units", &PyDeriveJob::units, py::arg("teq_block"))
      .def("run_unit", &PyDeriveJob::run_unit, py::arg("motion"), py::arg("teq_begin"), py::arg("teq_end"))
      .def_property_readonly("command_line", &PyDeriveJob::command_line)
      .def("merge", &PyDeriveJob::merge, py::arg("parts"));

}
