// HTML and Markdown audit reports of one trace (no timestamps: same trace → same report). The top
// of the page is what a one-page printout must not get wrong: the title block, whether the trace
// was reproduced (a trace that was not gets no verdict badge), and whether the verdict is only
// indicative. Numbers are shown rounded; full precision stays in the trace JSON (and in the HTML
// title attributes).
#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "runsafe/messages.hpp"
#include "runsafe/report.hpp"
#include "runsafe/summary.hpp"
#include "runsafe/figure.hpp"

namespace runsafe {

namespace {

using figure::xml_escape;

std::string num(double v) { return fmt::format("{}", v); }  // round-trip, as in the trace

// English or Japanese (the standard's own terms).
std::string W(Language l, const char* en, const char* ja) { return l == Language::ja ? ja : en; }

// The Japanese name of a step quantity (the trace keeps the English id).
std::string quantity_name(const std::string& n, Language l) {
  if (l != Language::ja) return n;
  static const std::pair<const char*, const char*> names[] = {
      {"structure_damping", "構造物の減衰定数"}, {"teq_min", "T_eq 下限"}, {"teq_max", "T_eq 上限"},
      {"applicable", "適用可"}, {"utilisation", "照査値"}, {"margin", "余裕"}, {"pass", "合格"},
      {"input_highpass_hz", "入力ハイパス周波数"}, {"input_highpass_order", "入力ハイパス次数"}};
  for (const auto& [en, ja] : names)
    if (n == en) return ja;
  return n;
}

std::string quantity_text(const TraceQuantity& q, const DisplayOptions& d) {
  return fmt::format("{} = {}", quantity_name(q.name, d.lang), display_quantity(q, d));
}

// A data status in words (the file's token in English, a phrase in Japanese).
std::string status_text(const std::string& s, Language l) {
  if (l != Language::ja) return s;
  static const std::pair<const char*, const char*> words[] = {
      {"printed", "設計標準の原典値"}, {"digitised", "印刷図からのデジタイズ値"},
      {"transcribed-unverified", "転記値（印刷版と未照合）"}, {"reconstructed", "runsafe による再構成値"},
      {"derived", "runsafe による導出値"}, {"fixture", "試験用データ"}};
  for (const auto& [en, ja] : words)
    if (s == en) return ja;
  return s;
}

std::string rule_text(const std::string& r, Language l) {
  if (l != Language::ja) return r;
  return r == "max" ? "最大値" : r == "mean" ? "平均値" : r;
}

// Step names and descriptions: the trace's English, or Japanese rebuilt from the trace's own
// fields (the English stays in the HTML title attribute).
std::string step_name(const std::string& id, Language l) {
  if (l != Language::ja) return id;
  static const std::pair<const char*, const char*> names[] = {
      {"request", "照査条件"}, {"validity", "適用範囲"}, {"limit", "限界値"},
      {"response", "応答"},    {"combination", "組合せ"}, {"verdict", "判定"}};
  for (const auto& [en, ja] : names)
    if (id == en) return ja;
  return id;
}

std::string step_description(const Trace& t, const TraceStep& s, Language l) {
  if (l != Language::ja) return s.description;
  const std::string sym = t.index.empty() ? "SI" : t.index;
  if (s.id == "request") {
    if (t.request.user_motion)
      return fmt::format("版 {}；サイト観測記録 {}{}", t.request.edition, t.request.motion_source,
                         t.request.level.empty() ? "" : "，レベル " + t.request.level);
    return fmt::format("版 {}；地盤種別 {}，地震動レベル {}", t.request.edition, t.request.ground_class, t.request.level);
  }
  if (s.id == "validity")
    return fmt::format("T_eq が版の適用範囲内にあること；版の適用する地震動レベル：{}", fmt::join(t.edition_levels, ", "));
  if (s.id == "limit") return fmt::format("照査プラグイン {} による限界値 {}_L(T_eq)", t.plugin.name, sym);
  if (s.id == "response")
    return fmt::format("各地震動に対する構造物天端の絶対加速度の応答{}（定義：{}）", sym,
                       t.si_definition.empty() ? sym : response_definition_text(t.si_definition, l));
  if (s.id == "combination")
    return fmt::format("{}波の応答を{}で組み合わせる", s.inputs.size(), rule_text(t.combination, l));
  if (s.id == "verdict") return fmt::format("{0} ≤ {0}_L ならば合格", sym);
  return s.description;
}

std::string quantity_list(const std::vector<TraceQuantity>& qs, bool html, const DisplayOptions& d) {
  std::string o;
  for (const auto& q : qs) {
    const std::string line = quantity_text(q, d);
    if (html)
      o += fmt::format("<div class=\"q\" title=\"{}\">{}</div>", xml_escape(num(q.value)), xml_escape(line));
    else
      o += (o.empty() ? "" : "\n") + line;  // Markdown: md_lines() escapes each line, joins with <br>
  }
  return o;
}

// Markdown table cells must not contain '|' or newlines, and no text of a trace or title block
// may become HTML in the rendered page (Markdown passes raw HTML through): <, > and & are
// written as entities (issue 23, N17).
std::string md(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '|') o += "\\|";
    else if (c == '\n' || c == '\r') o += ' ';
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

// A Markdown cell of several lines: each escaped by md(), joined with the one tag we write.
std::string md_lines(const std::string& s) {
  std::string o;
  std::size_t at = 0;
  for (;;) {
    const std::size_t nl = s.find('\n', at);
    o += md(s.substr(at, nl == std::string::npos ? std::string::npos : nl - at));
    if (nl == std::string::npos) break;
    o += "<br>";
    at = nl + 1;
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
  std::string key, value, full;  // full: the round-trip value (HTML title), if different
};

std::string join_list(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string o;
  for (const auto& x : v) o += (o.empty() ? "" : sep) + x;
  return o;
}

// The replay state of the report.
struct Replay {
  enum State { reproduced, not_reproduced, not_verified } state = not_verified;
  std::string cause;  // root cause (not reproduced) or why not verified
};

Replay replay_state(const Trace& t, const ReportContext& c) {
  Replay r;
  const std::string self = trace_self_check(t);
  if (c.verify) {
    if (c.verify->reproduced && self.empty()) r.state = Replay::reproduced;
    else {
      r.state = Replay::not_reproduced;
      r.cause = c.verify->root_cause.empty() ? self : c.verify->root_cause;
    }
  } else if (!self.empty()) {
    r.state = Replay::not_reproduced;
    r.cause = self;
  } else {
    r.cause = c.verify_error.empty() ? "the report was made without a replay" : c.verify_error;
  }
  return r;
}

std::vector<Row> title_rows(const ReportContext& c) {
  const Language l = c.lang;
  auto v = [&](const std::string& s) { return s.empty() ? W(l, "not given", "記載なし") : s; };
  std::string structure = c.title.structure_id;
  if (!c.title.structure_name.empty()) structure += (structure.empty() ? "" : " — ") + c.title.structure_name;
  return {{W(l, "Project", "件名"), v(c.title.project), {}},
          {W(l, "Structure", "構造物"), v(structure), {}},
          {W(l, "Engineer", "設計者"), v(c.title.engineer), {}},
          {W(l, "Checker", "照査者"), v(c.title.checker), {}},
          {W(l, "Date", "日付"), v(c.title.date), {}},
          {W(l, "Revision", "版"), v(c.title.revision), {}}};
}

std::vector<Row> request_rows(const Trace& t, const ReportContext& c) {
  const Language l = c.lang;
  const auto& r = t.request;
  std::vector<Row> rows{{W(l, "Edition", "基準（版）"), r.edition + " — " + edition_title(r.edition, t.edition_title, l, c.editions_dir), {}}};
  if (!t.edition_status.empty())
    rows.push_back({W(l, "Data status of the limit", "限界値データの状態"), status_text(t.edition_status, l), {}});
  // The car the limit comes from (issue 21). A trace written before edition.vehicle existed has
  // none; its reproduced replay (same edition file) names it.
  const std::string& vehicle = !t.edition_vehicle.empty() || !c.verify || !c.verify->reproduced
                                   ? t.edition_vehicle
                                   : c.verify->replay.edition_vehicle;
  if (!vehicle.empty()) rows.push_back({W(l, "Vehicle model behind the limit", "限界値の根拠の車両モデル"), vehicle, {}});
  if (!t.ground_status.empty())
    rows.push_back({W(l, "Data status of the ground-class spectra", "地盤種別スペクトルの状態"),
                    status_text(t.ground_status, l), {}});
  if (!t.edition_levels.empty())
    rows.push_back({W(l, "Seismic levels the edition applies to", "適用する地震動レベル"), join_list(t.edition_levels), {}});
  if (r.user_motion) {
    rows.push_back({W(l, "Ground motion", "地震動"),
                    fmt::format("{} {} (dt {} s, {} samples)", W(l, "site record", "サイト観測記録"), r.motion_source,
                                num(r.motion_dt), r.motion_samples),
                    {}});
    rows.push_back({"Motion file SHA-256", r.motion_file_sha256.empty() ? "(none)" : r.motion_file_sha256, {}});
    rows.push_back({"Motion samples SHA-256", r.motion_samples_sha256, {}});
    // A set of site records: every further record with its hashes.
    for (std::size_t i = 0; i < r.more_motions.size(); ++i) {
      const auto& m = r.more_motions[i];
      rows.push_back({fmt::format("{} {}", W(l, "Ground motion", "地震動"), i + 2),
                      fmt::format("{} {} (dt {} s, {} samples)", W(l, "site record", "サイト観測記録"), m.source,
                                  num(m.dt), m.samples),
                      {}});
      rows.push_back({fmt::format("Motion {} file SHA-256", i + 2), m.file_sha256.empty() ? "(none)" : m.file_sha256, {}});
      rows.push_back({fmt::format("Motion {} samples SHA-256", i + 2), m.samples_sha256, {}});
    }
  }
  if (!r.ground_class.empty()) rows.push_back({W(l, "Ground class", "地盤種別"), r.ground_class, {}});
  if (!r.level.empty()) rows.push_back({W(l, "Seismic level", "地震動レベル"), r.level, {}});
  rows.push_back({W(l, "Equivalent natural period T_eq", "等価固有周期 T_eq"), num(r.teq_s) + " s", {}});
  rows.push_back({W(l, "Index", "指標"), t.index, {}});
  rows.push_back({W(l, "Response definition", "応答の定義"), t.si_definition.empty() ? t.index : t.si_definition, {}});
  rows.push_back({r.user_motion ? W(l, "Combination of the motions", "地震動の組合せ")
                                : W(l, "Combination of design motions", "設計地震動の組合せ"),
                  rule_text(t.combination, l), {}});
  rows.push_back({W(l, "Request SHA-256", "照査条件の SHA-256"), t.request_sha256, {}});
  rows.push_back({W(l, "Edition file SHA-256", "版ファイルの SHA-256"), t.edition_sha256, {}});
  rows.push_back({W(l, "Engine", "エンジン"), "runsafe " + t.engine_version + ", trace schema " + t.schema, {}});
  return rows;
}

// The verdict word with "indicative" but without the reasons: those stand once, in the banner.
std::string short_verdict(const Trace& t, Language l) {
  const std::string w = verdict_word(t.status, l);
  if (!t.indicative) return w;
  return w + W(l, " (indicative)", "（参考値）");
}

std::vector<Row> verdict_rows(const Trace& t, const ReportContext& c, const Replay& rp) {
  const Language l = c.lang;
  const int p = c.precision;
  const bool si = t.index == "SI";
  std::vector<Row> rows;
  rows.push_back({rp.state == Replay::reproduced ? W(l, "Verdict", "照査結果") : W(l, "Recorded verdict", "記録された照査結果"),
                  short_verdict(t, l), {}});
  rows.push_back({W(l, "Comparison", "比較"), verdict_comparison(t, {p, l, c.editions_dir}), t.message});
  if (t.status == "pass" || t.status == "fail") {
    rows.push_back({si ? W(l, "Response SI", "応答SI") : W(l, "Response PV", "応答PV"),
                    display_number(t.response, p) + " " + t.unit, num(t.response)});
    rows.push_back({si ? W(l, "Limit SI_L", "限界SI") : W(l, "Limit PV_L", "限界PV"),
                    display_number(t.limit, p) + " " + t.unit, num(t.limit)});
    rows.push_back({W(l, "Utilisation (response / limit)", "照査値（応答／限界）"), display_number(t.utilisation, p),
                    num(t.utilisation)});
    rows.push_back({W(l, "Margin (limit − response)", "余裕（限界 − 応答）"), display_number(t.margin, p) + " " + t.unit,
                    num(t.margin)});
  }
  return rows;
}

// A data file's role (the trace's word, kept in English there) as the report's reader reads it.
std::string role_text(const std::string& role, Language l) {
  if (l != Language::ja) return role;
  static const std::pair<const char*, const char*> kRoles[] = {{"edition", "版"},
                                                               {"ground-class", "地盤種別"},
                                                               {"design-motion", "設計地震動"},
                                                               {"user-motion", "サイト観測記録"},
                                                               {"defaults", "既定値"}};
  for (const auto& [en, ja] : kRoles)
    if (role == en) return ja;
  return role;  // a role of a newer engine: the trace's word
}

std::string plugin_text(const TracePlugin& p, Language l) {
  if (p.name.empty()) return W(l, "(none)", "（なし）");
  if (l == Language::ja)
    return fmt::format("{} {}（種類 {}、指標 {}、ABI {} {}、{}{}）", p.name, p.version, p.kind, p.index, p.abi_version,
                       p.abi_tag, p.builtin ? "組込み " : "モジュール ", p.file);
  return fmt::format("{} {} (kind {}, index {}, ABI {} {}, {}{})", p.name, p.version, p.kind, p.index,
                     p.abi_version, p.abi_tag, p.builtin ? "built-in " : "module ", p.file);
}

// A note on the figure in `l`: the catalogue's Japanese when it knows the note, else as written
// (the Japanese notes are written in Japanese already).
std::string note_text(const std::string& n, Language l) {
  return l == Language::ja && recognise_message(n) ? translate_message(n, l) : n;
}

// "3 differences" / "相違 3 件".
std::string differences_text(std::size_t n, Language l) {
  return l == Language::ja ? fmt::format("相違 {} 件", n) : plural(n, "difference");
}

std::string indicative_text(const Trace& t, Language l) {
  std::vector<std::string> reasons;
  for (const auto& r : t.indicative_reasons) reasons.push_back(indicative_reason(t, r, l));
  return W(l, "Indicative only — ", "参考値のみ — ") + join_list(reasons, l == Language::ja ? "。" : "; ") +
         W(l, ". Not a verdict to the printed standard: load a printed or digitised limit and ground-class data "
              "before using it for design.",
           "。設計標準の原典による照査結果ではない：設計に用いる前に、印刷版またはデジタイズした限界値と地盤種別データを読み込むこと。");
}

const char* kCss = R"(body{font-family:"DejaVu Sans","Noto Sans CJK JP",Arial,Helvetica,sans-serif;margin:24px;color:#111;max-width:1100px}
h1{font-size:24px;margin-bottom:4px}h2{font-size:19px;margin-top:28px;border-bottom:1px solid #ccc}
table{border-collapse:collapse;width:100%;font-size:13px}th,td{border:1px solid #bbb;padding:4px 6px;vertical-align:top;text-align:left;overflow-wrap:break-word;hyphens:manual}
th{background:#eee}td.k{width:230px;font-weight:bold}code,.hash{font-family:"DejaVu Sans Mono",monospace;font-size:12px;word-break:break-all}
.nw{white-space:nowrap}table.steps td.d{min-width:12em;width:38%}table.steps td:first-child{width:1.5em}
.verdict{font-size:22px;font-weight:bold;padding:10px 14px;border-radius:6px;display:inline-block;margin:8px 0}
.pass{background:#d9f2d9;border:2px solid #2e7d32}.fail{background:#fbdada;border:2px solid #c62828}
.na{background:#fff3cd;border:2px solid #b28704}.error{background:#eeeeee;border:2px solid #555}
.banner{font-size:16px;font-weight:bold;padding:10px 14px;margin:10px 0;border-radius:4px}
.notrep{background:#c62828;color:#fff}.notver{background:#555;color:#fff}.indicative{background:#fff3cd;border:2px solid #b28704;color:#5c4400}
.title td{font-size:14px}.warn{color:#a15c00}.small{font-size:12px;color:#444}figure{margin:12px 0}svg{max-width:100%;height:auto}
@page{margin:14mm 12mm}
@media print{body{margin:0;max-width:none;font-size:9.5pt}h1{font-size:16pt}h2{font-size:12pt;page-break-after:avoid;break-after:avoid}
table{font-size:8pt;page-break-inside:auto}tr,figure,.banner,.verdict{page-break-inside:avoid;break-inside:avoid}
thead{display:table-header-group}td.k{width:34%}code,.hash{font-size:7pt}
svg{max-height:120mm;width:auto;max-width:100%}.banner{font-size:10pt}.verdict{font-size:14pt}}
)";

}  // namespace

std::string report_html(const Trace& t, const ReportContext& c) {
  const Language l = c.lang;
  const DisplayOptions d{c.precision, l, c.editions_dir};
  const Replay rp = replay_state(t, c);
  const std::string cls = t.status == "pass" ? "pass" : t.status == "fail" ? "fail"
                          : t.status == "not_applicable" ? "na" : "error";
  std::string o;
  o += fmt::format("<!DOCTYPE html>\n<html lang=\"{}\">\n<head>\n<meta charset=\"utf-8\">\n", l == Language::ja ? "ja" : "en");
  // A verdict word only for a verdict the replay reproduced (issue 23, N3).
  o += fmt::format("<title>runsafe {} — {} — {}</title>\n", W(l, "audit report", "監査報告書"), xml_escape(t.request.edition),
                   rp.state == Replay::not_reproduced ? W(l, "NOT REPRODUCED", "再現されない")
                   : rp.state == Replay::not_verified ? W(l, "NOT VERIFIED", "未検証")
                                                      : verdict_word(t.status, l));
  o += "<style>\n" + std::string(kCss) + "</style>\n</head>\n<body>\n";
  o += fmt::format("<h1>{}</h1>\n", W(l, "Running-safety assessment — audit report", "走行安全性の照査 — 監査報告書"));
  o += fmt::format("<div class=\"small\">{} {} · T_eq {} s · {}</div>\n", W(l, "Edition", "基準"), xml_escape(t.request.edition),
                   num(t.request.teq_s),
                   xml_escape(t.request.user_motion
                                  ? W(l, t.request.more_motions.empty() ? "site record " : "site records ",
                                      "サイト観測記録 ") +
                                        t.request.motion_source +
                                        [&] {
                                          std::string more;
                                          for (const auto& m : t.request.more_motions) more += ", " + m.source;
                                          return more;
                                        }()
                                  : W(l, "ground class ", "地盤種別 ") + t.request.ground_class + ", " +
                                        W(l, "level ", "レベル ") + t.request.level));
  o += "<table id=\"title-block\" class=\"title\">\n";
  for (const auto& r : title_rows(c))
    o += fmt::format("<tr><td class=\"k\">{}</td><td>{}</td></tr>\n", xml_escape(r.key), xml_escape(r.value));
  o += "</table>\n";

  // What a printout must not get wrong, first.
  if (rp.state == Replay::not_reproduced)
    o += fmt::format("<div id=\"not-reproduced\" class=\"banner notrep\">{}: {}. {}</div>\n",
                     W(l, "NOT REPRODUCED", "再現されない"), xml_escape(translate_message(rp.cause, l)),
                     W(l, "This trace's verdict cannot be relied on; no verdict is shown.",
                       "このトレースの照査結果は信頼できないため、照査結果を表示しない。"));
  else if (rp.state == Replay::not_verified)
    o += fmt::format("<div id=\"not-verified\" class=\"banner notver\">{}: {}. {}</div>\n",
                     W(l, "NOT VERIFIED by replay", "再計算による検証なし"), xml_escape(translate_message(rp.cause, l)),
                     W(l, "A verdict that was not replayed is not shown.",
                       "再計算で確認していない照査結果は表示しない。"));
  if (t.indicative)
    o += fmt::format("<div id=\"status-banner\" class=\"banner indicative\">{}</div>\n", xml_escape(indicative_text(t, l)));
  if (rp.state == Replay::reproduced)
    o += fmt::format("<div id=\"verdict\" class=\"verdict {}\">{}: {}</div>\n", cls, W(l, "Verdict", "照査結果"),
                     xml_escape(short_verdict(t, l)));
  if (rp.state == Replay::reproduced) {
    o += "<table id=\"verdict-table\">\n";
    for (const auto& r : verdict_rows(t, c, rp))
      o += fmt::format("<tr><td class=\"k\">{}</td><td{}>{}</td></tr>\n", xml_escape(r.key),
                       r.full.empty() ? "" : fmt::format(" title=\"{}\"", xml_escape(r.full)), xml_escape(r.value));
    o += "</table>\n";
  }

  o += fmt::format("<h2>{}</h2>\n<table>\n", W(l, "Request", "照査条件"));
  for (const auto& r : request_rows(t, c))
    o += fmt::format("<tr><td class=\"k\">{}</td><td{}>{}</td></tr>\n", xml_escape(r.key),
                     r.key.find("SHA-256") != std::string::npos ? " class=\"hash\"" : "", xml_escape(r.value));
  o += "</table>\n";

  o += fmt::format("<h2>{}</h2>\n", W(l, "Nomogram", "ノモグラム"));
  if (!c.figure_svg.empty()) o += fmt::format("<figure>\n{}</figure>\n", strip_prolog(c.figure_svg));
  for (const auto& n : c.figure_notes) o += fmt::format("<p class=\"small\">{}</p>\n", xml_escape(note_text(n, l)));

  const bool no_clauses = std::all_of(t.steps.begin(), t.steps.end(), [](const TraceStep& s) { return clause_unknown(s.clause); });
  o += fmt::format("<h2>{}</h2>\n", W(l, "Assessment steps", "照査の手順"));
  if (no_clauses && !t.steps.empty())
    o += fmt::format("<p class=\"small\">{} {}.</p>\n", W(l, "Clause references:", "条項:"),
                     W(l, "not known (the edition gives no clause numbers)", "不明（版に条項番号の記載なし）"));
  // The recorded steps only when the replay reproduced them: an edited trace's table would show
  // its forged values ("pass = yes"); the differences are in the replay section.
  if (rp.state != Replay::reproduced)
    o += fmt::format("<p id=\"steps-withheld\">{}</p>\n",
                     W(l, "The recorded steps are not shown: the replay did not reproduce them (see the replay section).",
                       "記録された手順は表示しない：再計算で再現されていない（再計算の節を参照）。"));
  else
  o += fmt::format("<table class=\"steps\">\n<thead><tr><th>#</th><th>{}</th>{}<th>{}</th><th>{}</th><th>{}</th></tr></thead>\n",
                   W(l, "Step", "手順"), no_clauses ? std::string() : fmt::format("<th>{}</th>", W(l, "Clause", "条項")),
                   W(l, "Description", "説明"), W(l, "Inputs", "入力"),
                   W(l, "Outputs (intermediate values, limit, margin)", "出力（中間値・限界・余裕）"));
  for (std::size_t i = 0; i < t.steps.size() && rp.state == Replay::reproduced; ++i) {
    const auto& s = t.steps[i];
    std::string outs = quantity_list(s.outputs, true, d);
    for (const auto& w : s.warnings)
      outs += fmt::format("<div class=\"warn\">{}: {}</div>", W(l, "warning", "警告"), xml_escape(translate_message(w, l)));
    o += fmt::format("<tr><td>{}</td><td class=\"nw\">{}</td>{}<td class=\"d\">{}</td><td>{}</td><td>{}</td></tr>\n", i + 1,
                     xml_escape(step_name(s.id, l)),
                     no_clauses ? std::string() : fmt::format("<td>{}</td>", xml_escape(s.clause)),
                     l == Language::ja ? fmt::format("<span title=\"{}\">{}</span>", xml_escape(s.description),
                                                     xml_escape(step_description(t, s, l)))
                                       : xml_escape(s.description),
                     quantity_list(s.inputs, true, d), outs);
  }
  if (rp.state == Replay::reproduced) o += "</table>\n";

  if (!t.motions.empty()) {
    o += fmt::format("<h2>{}</h2>\n<table>\n<thead><tr><th>{}</th><th>{}</th><th>{}</th><th>SHA-256</th><th>{}</th></tr></thead>\n",
                     t.request.user_motion ? W(l, "Site records", "サイト観測記録") : W(l, "Design motions", "設計地震動"),
                     W(l, "Label", "名称"), W(l, "File", "ファイル"), W(l, "Record", "記録"), W(l, "Response", "応答"));
    for (const auto& m : t.motions)
      o += fmt::format("<tr><td class=\"nw\">{}</td><td class=\"nw\">{}</td><td>{}</td><td class=\"hash\">{}</td><td class=\"nw\" title=\"{}\">{} {}</td></tr>\n",
                       xml_escape(m.label), xml_escape(m.file), xml_escape(motion_description(m, d)),
                       xml_escape(m.sha256), rp.state == Replay::reproduced ? num(m.response) : std::string(),
                       rp.state == Replay::reproduced ? display_number(m.response, c.precision) : "—",
                       rp.state == Replay::reproduced ? xml_escape(m.unit) : std::string());
    o += "</table>\n";
  }
  o += fmt::format("<h2>{}</h2>\n<table>\n<thead><tr><th>{}</th><th>{}</th><th>SHA-256</th></tr></thead>\n",
                   W(l, "Data files and plugin", "データファイルとプラグイン"), W(l, "Role", "役割"), W(l, "File", "ファイル"));
  for (const auto& f : t.data_files)
    o += fmt::format("<tr><td>{}</td><td>{}</td><td class=\"hash\">{}</td></tr>\n", xml_escape(role_text(f.role, l)),
                     xml_escape(f.name), f.sha256.empty() ? W(l, "(none)", "（なし）") : xml_escape(f.sha256));
  o += fmt::format("<tr><td>{}</td><td>{}</td><td class=\"hash\">{}</td></tr>\n", W(l, "provision plugin", "照査プラグイン"),
                   xml_escape(plugin_text(t.plugin, l)),
                   t.plugin.sha256.empty() ? W(l, "(built-in: no module file)", "（組込み：モジュールファイルなし）")
                                           : xml_escape(t.plugin.sha256));
  o += "</table>\n";

  o += fmt::format("<h2>{}</h2>\n", W(l, "Assumptions of the edition", "版の仮定"));
  if (t.assumptions.empty()) o += fmt::format("<p>{}</p>\n", W(l, "(none recorded)", "（記録なし）"));
  else {
    o += "<ul>\n";
    for (const auto& a : t.assumptions) o += fmt::format("<li>{}</li>\n", xml_escape(a));
    o += "</ul>\n";
  }
  o += fmt::format("<h2>{}</h2>\n", W(l, "Replay with the data installed now", "現在のデータによる再計算"));
  if (rp.state == Replay::reproduced)
    o += fmt::format("<p id=\"replay\"><b>{}</b>: {}</p>\n", W(l, "reproduced", "再現された"),
                     W(l, "verdict, every value (to the last bit) and every hash match.",
                       "照査結果、すべての値（最後のビットまで）とハッシュが一致した。"));
  else if (rp.state == Replay::not_verified)
    o += fmt::format("<p id=\"replay\"><b>{}</b>: {}.</p>\n", W(l, "not verified", "未検証"), xml_escape(translate_message(rp.cause, l)));
  else {
    const std::size_t n = c.verify ? c.verify->differences.size() : 0;
    o += fmt::format("<p id=\"replay\"><b>{}</b>: {}. {}</p>\n", W(l, "not reproduced", "再現されない"), xml_escape(translate_message(rp.cause, l)),
                     n ? differences_text(n, l) + W(l, ":", "：") : "");
    if (n) {
      o += fmt::format("<table>\n<thead><tr><th>{}</th><th>{}</th><th>{}</th><th>{}</th></tr></thead>\n",
                       W(l, "Kind", "種類"), W(l, "Field", "項目"), W(l, "Recorded", "記録値"), W(l, "Now", "現在値"));
      for (const auto& x : c.verify->differences)
        o += fmt::format("<tr><td>{}</td><td>{}</td><td class=\"hash\">{}</td><td class=\"hash\">{}</td></tr>\n",
                         xml_escape(x.kind), xml_escape(x.field), xml_escape(x.recorded), xml_escape(x.now));
      o += "</table>\n";
    }
  }
  o += fmt::format(fmt::runtime(l == Language::ja ? "<p class=\"small\">runsafe report がトレース {} （スキーマ {}）から作成。再計算："
                                       "<code>runsafe verify TRACE.json</code>。</p>\n"
                                     : "<p class=\"small\">Generated by runsafe report from trace {} (schema {}). Replay: "
                                       "<code>runsafe verify TRACE.json</code>.</p>\n"),
                   xml_escape(t.request_sha256), xml_escape(t.schema));
  o += "</body>\n</html>\n";
  return o;
}

std::string report_markdown(const Trace& t, const ReportContext& c) {
  const Language l = c.lang;
  const DisplayOptions d{c.precision, l, c.editions_dir};
  const Replay rp = replay_state(t, c);
  std::string o;
  o += fmt::format("# {}\n\n", W(l, "Running-safety assessment — audit report", "走行安全性の照査 — 監査報告書"));
  o += "| | |\n|---|---|\n";
  for (const auto& r : title_rows(c)) o += fmt::format("| {} | {} |\n", md(r.key), md(r.value));
  o += "\n";
  if (rp.state == Replay::not_reproduced)
    o += fmt::format("> **{}: {}.** {}\n\n", W(l, "NOT REPRODUCED", "再現されない"), md(translate_message(rp.cause, l)),
                     W(l, "This trace's verdict cannot be relied on; no verdict is shown.",
                       "このトレースの照査結果は信頼できないため、照査結果を表示しない。"));
  else if (rp.state == Replay::not_verified)
    o += fmt::format("> **{}:** {}. {}\n\n", W(l, "NOT VERIFIED by replay", "再計算による検証なし"), md(translate_message(rp.cause, l)),
                     W(l, "A verdict that was not replayed is not shown.", "再計算で確認していない照査結果は表示しない。"));
  if (t.indicative) o += fmt::format("> **{}**\n\n", md(indicative_text(t, l)));
  if (rp.state == Replay::reproduced)
    o += fmt::format("**{}: {}** — {}\n\n", W(l, "Verdict", "照査結果"), md(verdict_headline(t, l)), md(verdict_comparison(t, d)));
  if (rp.state == Replay::reproduced) {
    o += "| | |\n|---|---|\n";
    for (const auto& r : verdict_rows(t, c, rp)) o += fmt::format("| {} | {} |\n", md(r.key), md(r.value));
  }
  o += fmt::format("\n## {}\n\n| | |\n|---|---|\n", W(l, "Request", "照査条件"));
  for (const auto& r : request_rows(t, c))
    o += fmt::format("| {} | {} |\n", md(r.key),
                     r.key.find("SHA-256") != std::string::npos ? fmt::format("`{}`", md(r.value)) : md(r.value));
  o += fmt::format("\n## {}\n\n", W(l, "Nomogram", "ノモグラム"));
  if (!c.figure_file.empty())
    o += fmt::format("![{}]({})\n\n", W(l, "Nomogram with the check point", "照査点を示したノモグラム"), c.figure_file);
  for (const auto& n : c.figure_notes) o += fmt::format("_{}_\n\n", md(note_text(n, l)));
  const bool no_clauses = std::all_of(t.steps.begin(), t.steps.end(), [](const TraceStep& s) { return clause_unknown(s.clause); });
  o += fmt::format("## {}\n\n", W(l, "Assessment steps", "照査の手順"));
  if (no_clauses && !t.steps.empty())
    o += fmt::format("{} {}.\n\n", W(l, "Clause references:", "条項:"),
                     W(l, "not known (the edition gives no clause numbers)", "不明（版に条項番号の記載なし）"));
  if (rp.state != Replay::reproduced)
    o += W(l, "The recorded steps are not shown: the replay did not reproduce them (see the replay section).\n",
           "記録された手順は表示しない：再計算で再現されていない（再計算の節を参照）。\n");
  else
    o += fmt::format("| # | {} |{} {} | {} | {} |\n|---|---|---|---|---|{}\n", W(l, "Step", "手順"),
                     no_clauses ? std::string() : fmt::format(" {} |", W(l, "Clause", "条項")),
                     W(l, "Description", "説明"), W(l, "Inputs", "入力"), W(l, "Outputs", "出力"),
                     no_clauses ? "" : "---|");
  for (std::size_t i = 0; i < t.steps.size() && rp.state == Replay::reproduced; ++i) {
    const auto& s = t.steps[i];
    std::string outs = quantity_list(s.outputs, false, d);
    for (const auto& w : s.warnings)
      outs += fmt::format("{}{}: {}", outs.empty() ? "" : "\n", W(l, "warning", "警告"), translate_message(w, d.lang));
    o += fmt::format("| {} | {} |{} {} | {} | {} |\n", i + 1, md(step_name(s.id, l)),
                     no_clauses ? std::string() : fmt::format(" {} |", md(s.clause)),
                     md(step_description(t, s, l)), md_lines(quantity_list(s.inputs, false, d)), md_lines(outs));
  }
  if (!t.motions.empty()) {
    o += fmt::format("\n## {}\n\n| {} | {} | {} | SHA-256 | {} |\n|---|---|---|---|---|\n",
                     t.request.user_motion ? W(l, "Site records", "サイト観測記録") : W(l, "Design motions", "設計地震動"),
                     W(l, "Label", "名称"), W(l, "File", "ファイル"), W(l, "Record", "記録"), W(l, "Response", "応答"));
    for (const auto& m : t.motions)
      o += fmt::format("| {} | {} | {} | `{}` | {} {} |\n", md(m.label), md(m.file), md(motion_description(m, d)),
                       md(m.sha256), rp.state == Replay::reproduced ? display_number(m.response, c.precision) : "—",
                       rp.state == Replay::reproduced ? md(m.unit) : std::string());
  }
  o += fmt::format("\n## {}\n\n| {} | {} | SHA-256 |\n|---|---|---|\n", W(l, "Data files and plugin", "データファイルとプラグイン"),
                   W(l, "Role", "役割"), W(l, "File", "ファイル"));
  for (const auto& f : t.data_files)
    o += fmt::format("| {} | {} | `{}` |\n", md(role_text(f.role, l)), md(f.name),
                     f.sha256.empty() ? W(l, "(none)", "（なし）") : md(f.sha256));
  o += fmt::format("| {} | {} | {} |\n", W(l, "provision plugin", "照査プラグイン"), md(plugin_text(t.plugin, l)),
                   t.plugin.sha256.empty() ? W(l, "(built-in: no module file)", "（組込み：モジュールファイルなし）")
                                           : fmt::format("`{}`", md(t.plugin.sha256)));
  o += fmt::format("\n## {}\n\n", W(l, "Assumptions of the edition", "版の仮定"));
  if (t.assumptions.empty()) o += "(none recorded)\n";
  for (const auto& a : t.assumptions) o += fmt::format("- {}\n", md(a));
  o += fmt::format("\n## {}\n\n", W(l, "Replay with the data installed now", "現在のデータによる再計算"));
  if (rp.state == Replay::reproduced)
    o += fmt::format("**{}**: {}\n", W(l, "reproduced", "再現された"),
                     W(l, "verdict, every value (to the last bit) and every hash match.",
                       "照査結果、すべての値（最後のビットまで）とハッシュが一致した。"));
  else if (rp.state == Replay::not_verified)
    o += fmt::format("**{}**: {}.\n", W(l, "not verified", "未検証"), md(translate_message(rp.cause, l)));
  else {
    const std::size_t n = c.verify ? c.verify->differences.size() : 0;
    o += fmt::format("**{}**: {}.\n", W(l, "not reproduced", "再現されない"), md(translate_message(rp.cause, l)));
    if (n) {
      o += fmt::format("\n{}{}\n\n| {} | {} | {} | {} |\n|---|---|---|---|\n", differences_text(n, l), W(l, ":", "："),
                       W(l, "Kind", "種類"), W(l, "Field", "項目"), W(l, "Recorded", "記録値"), W(l, "Now", "現在値"));
      for (const auto& x : c.verify->differences)
        o += fmt::format("| {} | {} | {} | {} |\n", md(x.kind), md(x.field), md(x.recorded), md(x.now));
    }
  }
  o += fmt::format(fmt::runtime(l == Language::ja
                                   ? "\n_runsafe report がトレース `{}` （スキーマ {}）から作成。再計算：`runsafe verify TRACE.json`。_\n"
                                   : "\n_Generated by runsafe report from trace `{}` (schema {}). Replay: `runsafe verify TRACE.json`._\n"),
                   md(t.request_sha256), md(t.schema));
  return o;
}

}  // namespace runsafe
