// Plain-text presentation of traces: rounding for display, yes/no, plurals, verdict headline.
#include "runsafe/summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "runsafe/data_status.hpp"
#include "runsafe/error.hpp"

namespace runsafe {

Language parse_language(const std::string& text) {
  if (text == "en") return Language::en;
  if (text == "ja") return Language::ja;
  throw Error(fmt::format("unknown language '{}' (choices: en, ja)", text));
}

std::string display_number(double v, int significant) {
  if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : (v > 0 ? "inf" : "-inf");
  significant = std::clamp(significant, 1, 17);
  if (v == 0.0) return "0";
  const double a = std::fabs(v);
  if (a >= 1e15 || a < 1e-6) return fmt::format("{:.{}g}", v, significant);
  const int mag = static_cast<int>(std::floor(std::log10(a)));
  int decimals = std::max(0, significant - 1 - mag);
  std::string s = fmt::format("{:.{}f}", v, decimals);
  // Rounding can carry into a new digit (99.996 → "100.00"): one decimal fewer then.
  if (decimals > 0) {
    const double r = std::fabs(std::stod(s));
    if (r > 0 && static_cast<int>(std::floor(std::log10(r))) > mag) s = fmt::format("{:.{}f}", v, decimals - 1);
  }
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string motion_description(const TraceMotion& m, const DisplayOptions& o) {
  if (m.samples == 0) return {};
  const bool ja = o.lang == Language::ja;
  const std::string origin = m.unit_origin == "header"   ? (ja ? "ファイルの記載" : "stated in the file")
                             : m.unit_origin == "option" ? (ja ? "利用者の指定" : "given by the user")
                                                         : (ja ? "生成時" : "as generated");
  if (ja)
    return fmt::format("最大加速度 {} gal、dt {} s、継続時間 {} s（{} 点）、単位 {}（{}）", display_number(m.pga_gal, o.precision),
                       display_number(m.dt_s, o.precision), display_number(m.duration_s, o.precision), m.samples,
                       m.input_unit, origin);
  return fmt::format("PGA {} gal, dt {} s, {} s ({}), read in {} ({})", display_number(m.pga_gal, o.precision),
                     display_number(m.dt_s, o.precision), display_number(m.duration_s, o.precision),
                     plural(m.samples, "sample"), m.input_unit, origin);
}

namespace {
bool is_boolean(const TraceQuantity& q) {
  return q.unit == "bool" || ((q.name == "applicable" || q.name == "pass") && q.unit == "1");
}
}  // namespace

std::string display_quantity(const TraceQuantity& q, const DisplayOptions& o) {
  if (is_boolean(q)) {
    const bool yes = q.value != 0.0;
    if (o.lang == Language::ja) return yes ? "はい" : "いいえ";
    return yes ? "yes" : "no";
  }
  const std::string n = display_number(q.value, o.precision);
  if (q.unit.empty() || q.unit == "1" || q.unit == "-") return n;
  return n + " " + q.unit;
}

std::string plural(std::size_t count, const std::string& singular, const std::string& plural_form) {
  return fmt::format("{} {}", count, count == 1 ? singular : (plural_form.empty() ? singular + "s" : plural_form));
}

std::string verdict_word(const std::string& status, Language lang) {
  if (lang == Language::ja) {
    if (status == "pass") return "合格";
    if (status == "fail") return "不合格";
    if (status == "not_applicable") return "適用外";
    return "エラー";
  }
  if (status == "pass") return "PASS";
  if (status == "fail") return "FAIL";
  if (status == "not_applicable") return "NOT APPLICABLE";
  std::string s = status;
  for (auto& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s.empty() ? "ERROR" : s;
}

namespace {

// The Japanese words of an indicative reason, by the data status it was made from.
std::string limit_reason_ja(DataStatus s) {
  switch (s) {
    case DataStatus::printed:
    case DataStatus::digitised: return {};
    case DataStatus::transcribed_unverified: return "限界SIは第三者による転記で、印刷された基準と照合していない";
    case DataStatus::reconstructed: return "限界SIは runsafe が手法から再構成した値で、印刷された曲線ではない";
    case DataStatus::derived: return "限界SIは runsafe が導出した値で、印刷された基準の値ではない";
    case DataStatus::fixture: return "限界SIは試験用データで、設計用データではない";
  }
  return {};
}

std::string spectrum_reason_ja(DataStatus s, const std::string& ground_class, const std::string& level) {
  const std::string what = fmt::format("地盤種別 {} の {} 設計スペクトルは", ground_class, level);
  switch (s) {
    case DataStatus::printed:
    case DataStatus::digitised: return {};
    case DataStatus::transcribed_unverified: return what + "第三者による転記で、印刷された基準と照合していない";
    case DataStatus::reconstructed: return what + "再構成した値で、印刷された基準の値ではない";
    case DataStatus::derived: return what + "runsafe が導出した値で、印刷された基準の値ではない";
    case DataStatus::fixture: return what + "試験用データで、設計用データではない";
  }
  return {};
}

}  // namespace

std::string indicative_reason(const Trace& t, const std::string& reason, Language lang) {
  if (lang != Language::ja) return reason;
  // A reason is one of the engine's sentences for the trace's data status; an unknown sentence
  // (a newer engine's) is kept as written rather than guessed at.
  if (const auto es = parse_data_status(t.edition_status); es && reason == limit_status_reason(*es)) {
    std::string ja = limit_reason_ja(*es);
    if (t.index == "PV") {
      const auto at = ja.find("限界SI");
      if (at != std::string::npos) ja.replace(at, std::string("限界SI").size(), "限界PV");
    }
    return ja;
  }
  if (const auto gs = parse_data_status(t.ground_status);
      gs && reason == spectrum_status_reason(*gs, t.request.ground_class, t.request.level))
    return spectrum_reason_ja(*gs, t.request.ground_class, t.request.level);
  return reason;
}

std::string verdict_headline(const Trace& t, Language lang) {
  std::string h = verdict_word(t.status, lang);
  if (!t.indicative) return h;
  std::string why;
  for (const auto& r : t.indicative_reasons)
    why += (why.empty() ? "" : lang == Language::ja ? "。" : "; ") + indicative_reason(t, r, lang);
  if (lang == Language::ja)
    return h + " — 参考値（印刷された基準のデータによる照査ではない）：" + why;
  return h + " — indicative: " + why;
}

std::string verdict_comparison(const Trace& t, const DisplayOptions& o) {
  if (t.status != "pass" && t.status != "fail") return t.message;
  // Enough digits that the two sides differ when the values do (87.07 > 87.07 would mislead).
  int p = o.precision;
  while (p < 17 && t.response != t.limit && display_number(t.response, p) == display_number(t.limit, p)) ++p;
  return fmt::format("{0} = {1} {3} {4} {0}_L = {2} {3}", t.index, display_number(t.response, p),
                     display_number(t.limit, p), t.unit, t.status == "pass" ? "<=" : ">");
}

bool clause_unknown(const std::string& clause) {
  return clause.find("clause TBD") != std::string::npos || clause.find("clause not known") != std::string::npos;
}

}  // namespace runsafe
