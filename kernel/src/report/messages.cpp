// The message catalogue (see runsafe/messages.hpp). The English templates are the engine's texts
// exactly as motion.cpp, plausibility.cpp, data_status.cpp and the engine's validity step write
// them (test_report "message catalogue" makes each one with the real function and recognises it).
#include "runsafe/messages.hpp"

#include <fmt/format.h>

#include <map>
#include <mutex>

#include "../strict_yaml.hpp"
#include "../yaml_reader.hpp"
#include "runsafe/error.hpp"
#include "runsafe/paths.hpp"

namespace runsafe {

namespace {

struct Entry {
  const char* id;
  const char* en;
  const char* ja;
};

// {name} is an argument. The Japanese texts use the standard's terms (限界SI, 地盤種別, 設計
// スペクトル, 等価固有周期: domain-facts.md §1.1); they are runsafe's own translations.
constexpr Entry kCatalogue[] = {
    {"verdict.pass", "PASS", "合格"},
    {"verdict.fail", "FAIL", "不合格"},
    {"verdict.not_applicable", "NOT APPLICABLE", "適用外"},
    {"verdict.error", "ERROR", "エラー"},
    {"verdict.indicative", "{verdict} — indicative: {reasons}",
     "{verdict} — 参考値（印刷された基準のデータによる照査ではない）：{reasons}"},
    {"verdict.rests_on_warnings",
     "the {verdict} rests on {warnings}; check the record, or run with --strict to make this an error",
     "この{verdict}は妥当性の注意 {count} 件を伴う：記録を確認すること（--strict を付けるとエラーとして扱う）"},
    {"na.level_scope",
     "level {level} is outside the scope of {edition}, which applies to {levels} only (the source of that scope is "
     "the edition's scope.source)",
     "地震動レベル {level} は {edition} の適用範囲外（適用する地震動レベル：{levels}；その根拠は版の scope.source）"},
    {"na.teq_range", "T_eq = {teq} s is outside the validity range of {edition} [{lo}, {hi}] s; the limit is never "
                     "extrapolated",
     "等価固有周期 T_eq = {teq} s は {edition} の適用範囲 [{lo}, {hi}] s の外（限界値は外挿しない）"},
    {"warning.pga_range",
     "PGA {pga} gal of {who} is outside the plausible range of a design check ({lo}-{hi} gal): check its unit "
     "(values read as {unit}, {origin})",
     "{who} の最大加速度 {pga} gal は設計照査として妥当な範囲（{lo}〜{hi} gal）の外：単位を確認すること（読み取り単位 "
     "{unit}、{origin}）"},
    {"warning.mean_period_short",
     "mean period Tm = {tm} s at dt = {dt} s is shorter than real earthquake records' (0.19-2.3 s): check the time "
     "step (a slip to a smaller dt lowers the response)",
     "時間刻み dt = {dt} s での平均周期 Tm = {tm} s は実際の地震記録（0.19〜2.3 s）より短い：時間刻みを確認すること"
     "（小さすぎる dt は応答を小さくする）"},
    {"warning.mean_period_long",
     "mean period Tm = {tm} s at dt = {dt} s is longer than real earthquake records' (0.19-2.3 s): check the time "
     "step (a slip to a larger dt)",
     "時間刻み dt = {dt} s での平均周期 Tm = {tm} s は実際の地震記録（0.19〜2.3 s）より長い：時間刻みを確認すること"
     "（dt が大きすぎる可能性）"},
    {"warning.time_scale_product",
     "mean period Tm = {tm} s times significant duration D5-95 = {d} s at dt = {dt} s is {p} s^2, less than any real "
     "earthquake record's (1.87-54.6 s^2): check the time step (a 2x slip to a smaller dt lowers the response)",
     "時間刻み dt = {dt} s での平均周期 Tm = {tm} s と有効継続時間 D5-95 = {d} s の積 {p} s^2 は実際の地震記録"
     "（1.87〜54.6 s^2）より小さい：時間刻みを確認すること（2 倍小さい dt は応答を小さくする）"},
    {"warning.duration_band",
     "the record lasts {duration} s, less than the index's period band (up to {band} s): the long-period part of "
     "the index is underestimated",
     "記録の継続時間 {duration} s は指標の周期帯（{band} s まで）より短い：指標の長周期側を過小評価する"},
    {"warning.duration_periods",
     "the record lasts {duration} s, less than {n} structure periods ({need} s at T_eq = {teq} s): the response "
     "may not have built up",
     "記録の継続時間 {duration} s は構造物の周期の {n} 倍（T_eq = {teq} s で {need} s）より短い：応答が十分に成長して"
     "いない可能性がある"},
    {"warning.level_unknown",
     "the seismic level of a user motion is not known to runsafe (none was given); the edition applies to {levels} "
     "motions only (give the motion's level to check it)",
     "観測記録の地震動レベルが与えられていない。この版は {levels} の地震動にのみ適用する（照査するには --level で"
     "地震動レベルを与えること）"},
    {"reason.limit.transcribed-unverified",
     "limit transcribed by a third party, not verified against the printed standard",
     "限界{index}は第三者による転記で、印刷された基準と照合していない"},
    {"reason.limit.reconstructed", "limit reconstructed by runsafe from the method, not the printed curve",
     "限界{index}は runsafe が手法から再構成した値で、印刷された曲線ではない"},
    {"reason.limit.derived", "limit derived by runsafe, not the printed standard",
     "限界{index}は runsafe が導出した値で、印刷された基準の値ではない"},
    {"reason.limit.fixture", "limit is test data, not design data", "限界{index}は試験用データで、設計用データではない"},
    {"reason.spectrum.transcribed-unverified",
     "{ground_class} {level} design spectrum transcribed by a third party, not verified against the printed "
     "standard",
     "地盤種別 {ground_class} の {level} 設計スペクトルは第三者による転記で、印刷された基準と照合していない"},
    {"reason.spectrum.reconstructed", "{ground_class} {level} design spectrum reconstructed, not the printed standard",
     "地盤種別 {ground_class} の {level} 設計スペクトルは再構成した値で、印刷された基準の値ではない"},
    {"reason.spectrum.derived", "{ground_class} {level} design spectrum derived by runsafe, not the printed standard",
     "地盤種別 {ground_class} の {level} 設計スペクトルは runsafe が導出した値で、印刷された基準の値ではない"},
    {"reason.spectrum.fixture", "{ground_class} {level} design spectrum is test data, not design data",
     "地盤種別 {ground_class} の {level} 設計スペクトルは試験用データで、設計用データではない"},
};

// Argument values that are English words of the engine (the origin of a unit, a motion's name).
constexpr std::pair<const char*, const char*> kWordsJa[] = {
    {"stated in the file", "ファイルの記載"}, {"given by the caller", "利用者の指定"},
    {"of the motion", "地震動の値"},          {"the motion", "地震動"},
    {"PASS", "合格"},                          {"FAIL", "不合格"}};

const Entry* find_entry(std::string_view id) {
  for (const auto& e : kCatalogue)
    if (id == e.id) return &e;
  return nullptr;
}

// A template as literal text and argument names, alternating (a name is never next to a name).
struct Part {
  std::string text;
  bool arg = false;
};
std::vector<Part> parse_template(std::string_view t) {
  std::vector<Part> parts;
  std::size_t i = 0;
  while (i < t.size()) {
    const auto open = t.find('{', i);
    if (open == std::string_view::npos) {
      parts.push_back({std::string(t.substr(i)), false});
      break;
    }
    if (open > i) parts.push_back({std::string(t.substr(i, open - i)), false});
    const auto close = t.find('}', open);
    parts.push_back({std::string(t.substr(open + 1, close - open - 1)), true});
    i = close + 1;
  }
  return parts;
}

// Matches s[pos..] against parts[i..]; an argument takes the shortest text that lets the rest match.
bool match_from(std::string_view s, std::size_t pos, const std::vector<Part>& parts, std::size_t i,
                MessageArgs& out) {
  if (i == parts.size()) return pos == s.size();
  const Part& p = parts[i];
  if (!p.arg) return s.substr(pos, p.text.size()) == p.text && match_from(s, pos + p.text.size(), parts, i + 1, out);
  if (i + 1 == parts.size()) {
    if (pos >= s.size()) return false;
    out.emplace_back(p.text, std::string(s.substr(pos)));
    return true;
  }
  const std::string& next = parts[i + 1].text;
  for (auto q = s.find(next, pos + 1); q != std::string_view::npos; q = s.find(next, q + 1)) {
    out.emplace_back(p.text, std::string(s.substr(pos, q - pos)));
    if (match_from(s, q, parts, i + 1, out)) return true;
    out.pop_back();
  }
  return false;
}

std::string fill(std::string_view id, std::string_view t, const MessageArgs& args, const MessageArgs& context,
                 bool ja) {
  std::string out;
  for (const Part& p : parse_template(t)) {
    if (!p.arg) {
      out += p.text;
      continue;
    }
    const std::string* v = nullptr;
    for (const auto* list : {&args, &context})
      for (const auto& [k, x] : *list)
        if (!v && k == p.text) v = &x;
    if (!v) throw Error(fmt::format("message '{}': argument '{}' not given", id, p.text));
    std::string value = *v;
    if (ja)
      for (const auto& [en, j] : kWordsJa)
        if (value == en) value = j;
    out += value;
  }
  return out;
}

}  // namespace

std::vector<std::string> message_ids() {
  std::vector<std::string> v;
  for (const auto& e : kCatalogue) v.emplace_back(e.id);
  return v;
}

std::string message_text(std::string_view id, const MessageArgs& args, Language lang, const MessageArgs& context) {
  const Entry* e = find_entry(id);
  if (!e) throw Error(fmt::format("unknown message id '{}'", id));
  return fill(id, lang == Language::ja ? e->ja : e->en, args, context, lang == Language::ja);
}

std::optional<RecognisedMessage> recognise_message(std::string_view english) {
  for (const auto& e : kCatalogue) {
    MessageArgs args;
    if (match_from(english, 0, parse_template(e.en), 0, args)) return RecognisedMessage{e.id, std::move(args)};
  }
  return std::nullopt;
}

std::string translate_message(std::string_view english, Language lang, const MessageArgs& context) {
  if (lang == Language::en) return std::string(english);
  const auto render = [&](std::string_view text) -> std::optional<std::string> {
    const auto m = recognise_message(text);
    if (!m) return std::nullopt;
    try {
      return message_text(m->id, m->args, lang, context);
    } catch (const Error&) {
      return std::nullopt;  // a context argument the caller did not give: the English text stays
    }
  };
  if (auto t = render(english)) return *t;
  // A motion's warning within a set: "G3-L1-2: the record lasts ..." (the label is kept).
  if (const auto colon = english.find(": "); colon != std::string_view::npos && colon > 0)
    if (auto t = render(english.substr(colon + 2))) return std::string(english.substr(0, colon)) + "：" + *t;
  return "(英語) " + std::string(english);
}

namespace {

struct TitleEntry {
  std::string title;
  bool own = true;  // runsafe's own translation (no published Japanese title as its source)
};

// The translations file of an editions directory, read once (its errors: each time the same).
const std::map<std::string, TitleEntry>& titles_of(const std::filesystem::path& dir) {
  static std::mutex m;
  static std::map<std::filesystem::path, std::map<std::string, TitleEntry>> cache;
  const std::lock_guard<std::mutex> lock(m);
  if (const auto it = cache.find(dir); it != cache.end()) return it->second;
  std::map<std::string, TitleEntry> titles;
  const std::filesystem::path f = dir / "translations" / "ja.yaml";
  std::error_code ec;
  if (std::filesystem::is_regular_file(f, ec)) {
    const detail::YamlReader r(f.string());
    const YAML::Node root = detail::load_yaml_strict(f);
    r.keys(root, "", {"schema", "language", "notes", "editions"}, {"schema", "language", "editions"});
    if (r.str(root["schema"], "schema") != "runsafe-translations/1")
      r.fail(root["schema"], "schema", "must be 'runsafe-translations/1'");
    if (r.str(root["language"], "language") != "ja") r.fail(root["language"], "language", "must be 'ja'");
    const YAML::Node eds = root["editions"];
    if (!eds.IsMap()) r.fail(eds, "editions", "must be a map of edition id to {title, source}");
    for (auto it = eds.begin(); it != eds.end(); ++it) {
      const std::string id = r.str(it->first, "editions");
      const std::string where = "editions." + id;
      r.keys(it->second, where, {"title", "source"}, {"title", "source"});
      const std::string source = r.str(it->second["source"], where + ".source");
      titles[id] = {r.str(it->second["title"], where + ".title"), source.rfind("runsafe", 0) == 0};
    }
  }
  return cache.emplace(dir, std::move(titles)).first->second;
}

}  // namespace

std::string edition_title(const std::string& id, const std::string& english, Language lang,
                          const std::filesystem::path& editions_dir) {
  if (lang == Language::en) return english;
  std::filesystem::path dir = editions_dir;
  if (dir.empty()) {
    try {
      dir = resolve_data_directory(DataKind::editions).path;
    } catch (const Error&) {
      return english + "（和訳なし）";  // no editions directory: nothing to translate from
    }
  }
  const auto& titles = titles_of(dir);
  const auto it = titles.find(id);
  if (it == titles.end()) return english + "（和訳なし）";
  return it->second.own ? it->second.title + "（runsafe による訳）" : it->second.title;
}

}  // namespace runsafe
