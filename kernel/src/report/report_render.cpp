// HTML and Markdown audit reports of one trace (no timestamps: same trace → same report).
#include <fmt/format.h>

#include <cctype>

#include "runsafe/report.hpp"
#include "svg_chart.hpp"

namespace runsafe {

namespace {

using report::xml_escape;

std::string num(double v) { return fmt::format("{}", v); }  // round-trip, as in the trace
std::string short_num(double v) { return fmt::format("{:.6g}", v); }

std::string upper(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string status_text(const Trace& t) {
  if (t.status == "pass") return "PASS";
  if (t.status == "fail") return "FAIL";
  if (t.status == "not_applicable") return "NOT APPLICABLE";
  return upper(t.status);
}

std::string quantity_list(const std::vector<TraceQuantity>& qs, bool html) {
  std::string o;
  for (const auto& q : qs) {
    const std::string line = fmt::format("{} = {}{}{}", q.name, num(q.value), q.unit.empty() || q.unit == "1" ? "" : " ",
                                         q.unit == "1" ? "" : q.unit);
    if (html)
      o += fmt::format("<div>{}</div>", xml_escape(line));
    else
      o += (o.empty() ? "" : "<br>") + line;
  }
  return o;
}

// Markdown table cells must not contain '|' or newlines.
std::string md(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '|') o += "\\|";
    else if (c == '\n') o += ' ';
    else o += c;
  }
  return o;
}

std::string strip_prolog(const std::string& svg) {
  if (svg.rfind("<?xml", 0) == 0) {
    const auto e = svg.find("?>");
    if (e != std::string::npos) return svg.substr(svg.find_first_not_of("\r\n", e + 2));
  }
  return svg;
}

struct Row {
  std::string key, value;
};

std::vector<Row> request_rows(const Trace& t) {
  const auto& r = t.request;
  std::vector<Row> rows{{"Edition", r.edition + " — " + t.edition_title}};
  if (r.user_motion) {
    rows.push_back({"Ground motion", fmt::format("user motion {} (dt {} s, {} samples)", r.motion_source,
                                                 num(r.motion_dt), r.motion_samples)});
    rows.push_back({"Motion file SHA-256", r.motion_file_sha256.empty() ? "(none)" : r.motion_file_sha256});
    rows.push_back({"Motion samples SHA-256", r.motion_samples_sha256});
  } else {
    rows.push_back({"Ground class", r.ground_class});
    rows.push_back({"Seismic level", r.level});
  }
  rows.push_back({"T_eq", num(r.teq_s) + " s"});
  rows.push_back({"Index", t.index});
  rows.push_back({"Response definition", t.si_definition.empty() ? t.index : t.si_definition});
  rows.push_back({"Combination of design motions", t.combination});
  rows.push_back({"Request SHA-256", t.request_sha256});
  rows.push_back({"Edition file SHA-256", t.edition_sha256});
  rows.push_back({"Engine", "runsafe " + t.engine_version + ", trace schema " + t.schema});
  return rows;
}

std::vector<Row> verdict_rows(const Trace& t) {
  std::vector<Row> rows{{"Verdict", status_text(t)}, {"Message", t.message}};
  if (t.status == "pass" || t.status == "fail") {
    rows.push_back({"Response " + t.index, short_num(t.response) + " " + t.unit + "  (" + num(t.response) + ")"});
    rows.push_back({"Limit " + t.index + "_L", short_num(t.limit) + " " + t.unit + "  (" + num(t.limit) + ")"});
    rows.push_back({"Utilisation", fmt::format("{:.4f}", t.utilisation)});
    rows.push_back({"Margin (limit − response)", short_num(t.margin) + " " + t.unit});
  }
  return rows;
}

std::string plugin_text(const TracePlugin& p) {
  if (p.name.empty()) return "(none)";
  return fmt::format("{} {} (kind {}, index {}, ABI {} {}, {}{})", p.name, p.version, p.kind, p.index,
                     p.abi_version, p.abi_tag, p.builtin ? "built-in " : "module ", p.file);
}

const char* kCss = R"(body{font-family:"DejaVu Sans",Arial,Helvetica,sans-serif;margin:24px;color:#111;max-width:1100px}
h1{font-size:24px;margin-bottom:4px}h2{font-size:19px;margin-top:28px;border-bottom:1px solid #ccc}
table{border-collapse:collapse;width:100%;font-size:13px}th,td{border:1px solid #bbb;padding:4px 6px;vertical-align:top;text-align:left}
th{background:#eee}td.k{width:230px;font-weight:bold}code,.hash{font-family:"DejaVu Sans Mono",monospace;font-size:12px;word-break:break-all}
.verdict{font-size:22px;font-weight:bold;padding:10px 14px;border-radius:6px;display:inline-block;margin:8px 0}
.pass{background:#d9f2d9;border:2px solid #2e7d32}.fail{background:#fbdada;border:2px solid #c62828}
.na{background:#fff3cd;border:2px solid #b28704}.error{background:#eeeeee;border:2px solid #555}
.warn{color:#a15c00}.small{font-size:12px;color:#444}figure{margin:12px 0}svg{max-width:100%;height:auto}
)";

}  // namespace

std::string report_html(const Trace& t, const ReportContext& c) {
  const std::string cls = t.status == "pass" ? "pass" : t.status == "fail" ? "fail"
                          : t.status == "not_applicable" ? "na" : "error";
  std::string o;
  o += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  o += fmt::format("<title>runsafe audit report — {} — {}</title>\n", xml_escape(t.request.edition),
                   status_text(t));
  o += "<style>\n" + std::string(kCss) + "</style>\n</head>\n<body>\n";
  o += "<h1>Running-safety assessment — audit report</h1>\n";
  o += fmt::format("<div class=\"small\">Edition {} · T_eq {} s · {}</div>\n", xml_escape(t.request.edition),
                   num(t.request.teq_s),
                   xml_escape(t.request.user_motion ? "user motion " + t.request.motion_source
                                                    : "ground class " + t.request.ground_class + ", level " + t.request.level));
  o += fmt::format("<div id=\"verdict\" class=\"verdict {}\">Verdict: {}</div>\n", cls, status_text(t));
  o += fmt::format("<p id=\"verdict-message\">{}</p>\n", xml_escape(t.message));
  o += "<table>\n";
  for (const auto& r : verdict_rows(t))
    o += fmt::format("<tr><td class=\"k\">{}</td><td>{}</td></tr>\n", xml_escape(r.key), xml_escape(r.value));
  o += "</table>\n";

  o += "<h2>Request</h2>\n<table>\n";
  for (const auto& r : request_rows(t))
    o += fmt::format("<tr><td class=\"k\">{}</td><td{}>{}</td></tr>\n", xml_escape(r.key),
                     r.key.find("SHA-256") != std::string::npos ? " class=\"hash\"" : "", xml_escape(r.value));
  o += "</table>\n";

  o += "<h2>Nomogram</h2>\n";
  if (!c.figure_svg.empty()) o += fmt::format("<figure>\n{}</figure>\n", strip_prolog(c.figure_svg));
  for (const auto& n : c.figure_notes) o += fmt::format("<p class=\"small\">{}</p>\n", xml_escape(n));

  o += "<h2>Assessment steps</h2>\n<table>\n<tr><th>#</th><th>Step</th><th>Clause</th><th>Description</th>"
       "<th>Inputs</th><th>Outputs (intermediate values, limit, margin)</th></tr>\n";
  for (std::size_t i = 0; i < t.steps.size(); ++i) {
    const auto& s = t.steps[i];
    std::string outs = quantity_list(s.outputs, true);
    for (const auto& w : s.warnings) outs += fmt::format("<div class=\"warn\">warning: {}</div>", xml_escape(w));
    o += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", i + 1,
                     xml_escape(s.id), xml_escape(s.clause), xml_escape(s.description),
                     quantity_list(s.inputs, true), outs);
  }
  o += "</table>\n";

  if (!t.motions.empty()) {
    o += "<h2>Design motions</h2>\n<table>\n<tr><th>Label</th><th>File</th><th>SHA-256</th><th>Response</th></tr>\n";
    for (const auto& m : t.motions)
      o += fmt::format("<tr><td>{}</td><td>{}</td><td class=\"hash\">{}</td><td>{} {}</td></tr>\n",
                       xml_escape(m.label), xml_escape(m.file), xml_escape(m.sha256), num(m.response),
                       xml_escape(m.unit));
    o += "</table>\n";
  }
  o += "<h2>Data files and plugin</h2>\n<table>\n<tr><th>Role</th><th>File</th><th>SHA-256</th></tr>\n";
  for (const auto& f : t.data_files)
    o += fmt::format("<tr><td>{}</td><td>{}</td><td class=\"hash\">{}</td></tr>\n", xml_escape(f.role),
                     xml_escape(f.name), xml_escape(f.sha256.empty() ? "(none)" : f.sha256));
  o += fmt::format("<tr><td>provision plugin</td><td>{}</td><td class=\"hash\">{}</td></tr>\n",
                   xml_escape(plugin_text(t.plugin)),
                   xml_escape(t.plugin.sha256.empty() ? "(built-in: no module file)" : t.plugin.sha256));
  o += "</table>\n";

  o += "<h2>Assumptions of the edition</h2>\n";
  if (t.assumptions.empty()) o += "<p>(none recorded)</p>\n";
  else {
    o += "<ul>\n";
    for (const auto& a : t.assumptions) o += fmt::format("<li>{}</li>\n", xml_escape(a));
    o += "</ul>\n";
  }
  if (c.verify) {
    o += "<h2>Replay with the data installed now</h2>\n";
    if (c.verify->reproduced)
      o += "<p id=\"replay\"><b>reproduced</b>: verdict, every value (to the last bit) and every hash match.</p>\n";
    else {
      o += fmt::format("<p id=\"replay\"><b>not reproduced</b>: {} difference(s).</p>\n<table>\n"
                       "<tr><th>Kind</th><th>Field</th><th>Recorded</th><th>Now</th></tr>\n",
                       c.verify->differences.size());
      for (const auto& d : c.verify->differences)
        o += fmt::format("<tr><td>{}</td><td>{}</td><td class=\"hash\">{}</td><td class=\"hash\">{}</td></tr>\n",
                         xml_escape(d.kind), xml_escape(d.field), xml_escape(d.recorded), xml_escape(d.now));
      o += "</table>\n";
    }
  }
  o += fmt::format("<p class=\"small\">Generated by runsafe report from trace {} (schema {}). Replay: "
                   "<code>runsafe verify TRACE.json</code>.</p>\n",
                   xml_escape(t.request_sha256), xml_escape(t.schema));
  o += "</body>\n</html>\n";
  return o;
}

std::string report_markdown(const Trace& t, const ReportContext& c) {
  std::string o;
  o += "# Running-safety assessment — audit report\n\n";
  o += fmt::format("**Verdict: {}** — {}\n\n", status_text(t), md(t.message));
  o += "| | |\n|---|---|\n";
  for (const auto& r : verdict_rows(t)) o += fmt::format("| {} | {} |\n", md(r.key), md(r.value));
  o += "\n## Request\n\n| | |\n|---|---|\n";
  for (const auto& r : request_rows(t))
    o += fmt::format("| {} | {} |\n", md(r.key),
                     r.key.find("SHA-256") != std::string::npos ? fmt::format("`{}`", md(r.value)) : md(r.value));
  o += "\n## Nomogram\n\n";
  if (!c.figure_file.empty()) o += fmt::format("![Nomogram with the check point]({})\n\n", c.figure_file);
  for (const auto& n : c.figure_notes) o += fmt::format("_{}_\n\n", md(n));
  o += "## Assessment steps\n\n| # | Step | Clause | Description | Inputs | Outputs |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < t.steps.size(); ++i) {
    const auto& s = t.steps[i];
    std::string outs = quantity_list(s.outputs, false);
    for (const auto& w : s.warnings) outs += fmt::format("{}warning: {}", outs.empty() ? "" : "<br>", w);
    o += fmt::format("| {} | {} | {} | {} | {} | {} |\n", i + 1, md(s.id), md(s.clause), md(s.description),
                     md(quantity_list(s.inputs, false)), md(outs));
  }
  if (!t.motions.empty()) {
    o += "\n## Design motions\n\n| Label | File | SHA-256 | Response |\n|---|---|---|---|\n";
    for (const auto& m : t.motions)
      o += fmt::format("| {} | {} | `{}` | {} {} |\n", md(m.label), md(m.file), m.sha256, num(m.response), m.unit);
  }
  o += "\n## Data files and plugin\n\n| Role | File | SHA-256 |\n|---|---|---|\n";
  for (const auto& f : t.data_files)
    o += fmt::format("| {} | {} | `{}` |\n", md(f.role), md(f.name), f.sha256.empty() ? "(none)" : f.sha256);
  o += fmt::format("| provision plugin | {} | {} |\n", md(plugin_text(t.plugin)),
                   t.plugin.sha256.empty() ? "(built-in: no module file)" : fmt::format("`{}`", t.plugin.sha256));
  o += "\n## Assumptions of the edition\n\n";
  if (t.assumptions.empty()) o += "(none recorded)\n";
  for (const auto& a : t.assumptions) o += fmt::format("- {}\n", md(a));
  if (c.verify) {
    o += "\n## Replay with the data installed now\n\n";
    if (c.verify->reproduced)
      o += "**reproduced**: verdict, every value (to the last bit) and every hash match.\n";
    else {
      o += fmt::format("**not reproduced**: {} difference(s).\n\n| Kind | Field | Recorded | Now |\n|---|---|---|---|\n",
                       c.verify->differences.size());
      for (const auto& d : c.verify->differences)
        o += fmt::format("| {} | {} | {} | {} |\n", md(d.kind), md(d.field), md(d.recorded), md(d.now));
    }
  }
  o += fmt::format("\n_Generated by runsafe report from trace `{}` (schema {}). Replay: `runsafe verify TRACE.json`._\n",
                   t.request_sha256, t.schema);
  return o;
}

}  // namespace runsafe
