// The message catalogue's rows for the commands' ordinary output (see runsafe/messages.hpp and
// message_catalogue.hpp): the frame of `compare`'s table, the lines `batch` writes on stderr, and
// the labels and sentences of `grounds`, `paths` and `spectrum`, the log of `serve`, the verdict
// summary of `check` (and of the HTTP service) and what `verify` says of a trace or a bundle. The
// English templates are those commands' texts byte for byte (their English output is made from
// these rows); numbers, ids, file names and the data files' own words are arguments and are shown
// as they are. These rows are looked up by id only, never recognised in a text (messages.cpp,
// find_if_entry).
#include "message_catalogue.hpp"

namespace runsafe::detail {

namespace {

constexpr MessageEntry kOutputMessages[] = {
    // runsafe compare (cli/cmd_compare.cpp): the lines above, in and under the table.
    {"compare.head.design", "T_eq = {teq} s, ground class {ground}, level {level}",
     "T_eq = {teq} s、地盤種別 {ground}、地震動レベル {level}"},
    {"compare.head.record", "T_eq = {teq} s, site record {names}",
     "T_eq = {teq} s、サイト観測記録 {names}"},
    {"compare.head.records", "T_eq = {teq} s, site records {names}",
     "T_eq = {teq} s、サイト観測記録 {names}"},
    {"compare.head.combined", " (combined by {rule})", "（{rule}で合成）"},
    {"compare.head.each_rule", "each edition's rule", "各版の規則"},
    {"compare.rule.mean", "mean", "平均"},
    {"compare.rule.max", "max", "最大"},
    {"compare.head.no_level", ", level not given", "、地震動レベルの指定なし"},
    {"compare.head.level", ", level {level}", "、地震動レベル {level}"},
    {"compare.head.site_class", ", site ground class {ground}", "、サイトの地盤種別 {ground}"},
    {"compare.motion", "motion    {label}: {description}", "観測記録  {label}：{description}"},
    // A record's plausibility warning under the motion lines ({warning}: already in the output's language).
    {"compare.warning", "warning   {warning}", "注意（判定）      {warning}"},
    {"compare.col.edition", "edition", "版"},
    {"compare.col.index", "index", "指標"},
    {"compare.col.response", "response", "応答値"},
    {"compare.col.limit", "limit", "限界値"},
    {"compare.col.unit", "unit", "単位"},
    {"compare.col.utilisation", "util.", "照査値"},
    {"compare.col.verdict", "verdict", "判定"},
    {"compare.kind.standard", "{year} standard ({document})", "{year} 年の基準（{document}）"},
    {"compare.kind.study", "index study of {year} ({document}), not part of any standard",
     "{year} 年の指標の研究（{document}）、どの基準にも含まれない"},
    {"compare.basis", "{what}; data: {status}; vehicle: {vehicle}; criterion: {criterion}",
     "{what}；データ：{status}；車両：{vehicle}；判定基準：{criterion}"},
    {"compare.not_stated", "not stated", "記載なし"},
    {"compare.differ.index", "index", "指標"},
    {"compare.differ.vehicle", "vehicle model", "車両モデル"},
    {"compare.differ.criterion", "vehicle criterion", "車両の判定基準"},
    {"compare.differ.kind", "kind (standard or index study)", "種類（基準か指標の研究か）"},
    {"compare.differ",
     "note: the rows differ in {what}: their limits are not like for like, and the ratio of two "
     "limits says "
     "nothing about how much stricter one standard is",
     "注：各行は{what}"
     "が異なる：限界値は同じ条件で比べたものではなく、二つの限界値の比はある基準がどれだけ"
     "厳しいかを何も示さない"},
    {"compare.not_shown_one",
     "not shown: {n} index study (not part of any standard: {ids}); --all shows every edition",
     "表示しない：指標の研究 {n} 件（どの基準にも含まれない：{ids}）；--all ですべての版を表示"},
    {"compare.not_shown_many",
     "not shown: {n} index studies (not part of any standard: {ids}); --all shows every edition",
     "表示しない：指標の研究 {n} 件（どの基準にも含まれない：{ids}）；--all ですべての版を表示"},

    // runsafe check (cli/command_core.hpp, verdict_summary, which the HTTP summary also uses; and
    // cli/cmd_check.cpp's stderr). Each line of the summary in both languages; the English one
    // alone has the plugin, clause and step lines (the Japanese names the steps' warnings only).
    {"check.edition", "edition   {edition}", "走行安全性の照査  {edition}"},
    {"check.edition_titled", "edition   {edition} — {title}", "走行安全性の照査  {edition} — {title}"},
    // {index}: SI or PV (Japanese only: the English says "limit").
    {"check.data", "data      limit: {status}", "データの状態      限界{index}: {status}"},
    {"check.data_spectra", "data      limit: {status}; {ground} {level} spectra: {spectra}",
     "データの状態      限界{index}: {status}、地盤種別 {ground} {level} の設計スペクトル: {spectra}"},
    {"check.vehicle", "vehicle   {vehicle} — the vehicle model behind the limit",
     "車両モデル        {vehicle}（限界値の根拠）"},
    {"check.structure.design", "structure T_eq = {teq} s", "等価固有周期      T_eq = {teq} s"},
    {"check.structure.ground", ", ground class {ground}", "、地盤種別 {ground}"},
    {"check.structure.record", "structure T_eq = {teq} s, user motion {names}",
     "等価固有周期      T_eq = {teq} s、サイト観測記録 {names}"},
    {"check.structure.records", "structure T_eq = {teq} s, user motions {names}",
     "等価固有周期      T_eq = {teq} s、サイト観測記録 {names}"},
    {"check.structure.level", ", level {level}", "、地震動レベル {level}"},
    {"check.structure.site_class", ", site ground class {ground}", "、サイトの地盤種別 {ground}"},
    // Between two record names of the structure line.
    {"check.list_separator", ", ", "、"},
    {"check.step_warning", "      warning: {warning}", "  注意: {warning}"},
    {"check.motion.design", "motion    {label}: {description}", "設計地震動  {label}: {description}"},
    {"check.motion.design_file", "motion    {label} ({file}): {description}",
     "設計地震動  {label}（{file}）: {description}"},
    {"check.motion.record", "motion    {label}: {description}", "観測記録  {label}: {description}"},
    {"check.motion.record_file", "motion    {label} ({file}): {description}",
     "観測記録  {label}（{file}）: {description}"},
    // {rule}: the combination's word (compare.rule.*), {motions} "3 motions", {n} 3.
    {"check.response", "response  {index} = {response} {unit} ({rule} of {motions})",
     "応答{index}            {response} {unit}（{n}波の{rule}）"},
    {"check.limit", "limit     {index}_L = {limit} {unit}", "限界{index}            {limit} {unit}"},
    {"check.utilisation", "utilisation {utilisation}, margin {margin} {unit}",
     "照査値            {utilisation}（応答／限界）、余裕 {margin} {unit}"},
    {"check.verdict", "verdict   {headline}", "照査結果          {headline}"},
    // A line under the verdict (its comparison, or that it rests on warnings).
    {"check.continued", "          {text}", "                  {text}"},
    {"check.error_on_stderr", "          the error is on stderr", "                  エラーの内容は標準エラー出力"},
    {"check.verdict_warning", "warning   {warning}", "注意（判定）      {warning}"},
    {"check.trace", "trace     {steps}, {files}, request sha256 {sha256}",
     "トレース          {n} 手順、{n_files} データファイル、request sha256 {sha256}"},
    // check's stderr (cli/cmd_check.cpp): a warning of the verdict, and the hint of a record without --level.
    {"check.warning", "runsafe: warning: {warning}", "runsafe: 注意: {warning}"},
    {"check.hint_level",
     "runsafe: hint: add --level {level} if the record is an {level} motion (that also silences this "
     "warning)",
     "runsafe: ヒント: 記録が {level} の地震動なら --level {level} を付けること（この注意も消える）"},
    // The closed list of data statuses (docs/authoring-editions.md): the English is the status id.
    {"data_status.printed", "printed", "設計標準の原典値"},
    {"data_status.digitised", "digitised", "基準の図からデジタイズ"},
    {"data_status.transcribed-unverified", "transcribed-unverified", "第三者による転記（未照合）"},
    {"data_status.reconstructed", "reconstructed", "runsafe による再構成"},
    {"data_status.derived", "derived", "runsafe による導出"},
    {"data_status.fixture", "fixture", "試験用データ"},

    // runsafe verify TRACE (cli/cmd_verify.cpp); a replay error's line is bundle.v.replay_error.
    {"verify.reproduced",
     "reproduced: {headline} ({comparison}), {steps}, {files}, every value and hash identical",
     "再現された：{headline}（{comparison}）、{n} 手順、{n_files} データファイル、すべての値とハッシュが一致"},
    {"verify.not_reproduced", "NOT reproduced: {cause}", "再現されない：{cause}"},
    // A trace's keys the reader does not know (cli/cmd_verify.cpp, read_trace_file; also report's).
    // The keys follow the text as written (cmd_verify.cpp appends them).
    {"verify.unread_keys", "{file}: not part of the trace schema, neither read nor verified: ",
     "{file}：トレースの形式にない項目で、読まれず検証もされない："},
    {"verify.more_keys", " and {n} more", " ほか {n} 件"},
    // {recorded}, {replayed}: the status (English: its id, Japanese: verdict_word); the
    // differences are the trace's field names and values, listed as they are.
    {"verify.differences", "  recorded verdict {recorded}, replayed now {replayed}; {differences}:",
     "  記録された照査結果 {recorded}、現在の再計算 {replayed}；違い {n} 件（トレースの項目名のまま）："},

    // runsafe batch (cli/cmd_batch.cpp): its lines on stderr (the CSV and JSON lines are data).
    {"batch.repeated_id", "{where}: warning: id '{id}' was already used on line {first}",
     "{where}：注意：id '{id}' は {first} 行目で既に使われている"},
    {"batch.row_warning", "{where}: warning: row{id} ({status}): {warning}",
     "{where}：注意：行{id}（{status}）：{warning}"},
    {"batch.invalid_row", "{where}: invalid row{id}: {message}",
     "{where}：無効な行{id}：{message}"},
    {"batch.error_row", "{where}: error row{id}: {message}", "{where}：エラーの行{id}：{message}"},
    {"batch.repeated_ids",
     "batch: warning: {n} rows repeat an earlier id (the first 10 are listed above)",
     "batch：注意：{n} 行が前の行の id を繰り返す（最初の 10 件は上に示した）"},
    {"batch.warned_rows",
     "batch: warning: {n} {rows} rest on a plausibility warning (column `warnings`); --strict "
     "makes them errors",
     "batch：注意：{n} 行の判定が妥当性の注意を伴う（列 `warnings`）；--strict "
     "を付けるとエラーとして扱う"},
    {"batch.edition_title", "batch: edition {edition} — {title}", "batch：基準の版 {edition} — {title}"},
    {"batch.summary",
     "batch: {n} {rows}: {pass} pass, {fail} fail, {na} not applicable, {error} error, {invalid} "
     "invalid ({assessed} "
     "distinct {requests} assessed, {secs} s); exit {exit}",
     "batch：{n} 行：合格 {pass}、不合格 {fail}、適用外 {na}、エラー {error}、無効 "
     "{invalid}（異なる照査 {assessed} "
     "件を計算、{secs} s）；終了コード {exit}"},

    // runsafe serve (cli/cmd_serve.cpp): its log on stdout after the URL line (which stays as it
    // is: tools read the port from it).
    {"serve.loopback",
     "  bound to {address} (loopback): reachable from this machine only; --bind ADDRESS to change",
     "  {address} で待ち受け（ループバック）：このマシンからだけ接続できる；変えるには --bind "
     "ADDRESS"},
    {"serve.exposed",
     "  WARNING: bound to {address}: reachable from other machines; there is no authentication and "
     "no TLS",
     "  警告：{address} で待ち受け：他のマシンから接続できる；認証も TLS もない"},
    {"serve.limits",
     "  {workers} worker(s), {queued} waiting at most; body <= {body} bytes, record <= {record} "
     "bytes, time limit "
     "{limit} s; Ctrl-C stops",
     "  ワーカー {workers}、待ちは最大 {queued}；本文 <= {body} バイト、記録 <= {record} "
     "バイト、制限時間 {limit} s；"
     "Ctrl-C で停止"},
    {"serve.stopped_at_once",
     "runsafe serve: stopped at once (second signal): requests in progress were dropped",
     "runsafe serve：直ちに停止（2 回目のシグナル）：処理中の要求は破棄した"},
    {"serve.stopped",
     "runsafe serve: stopped; every request in progress finished within the stop grace of {grace} "
     "s",
     "runsafe serve：停止；処理中の要求はすべて停止猶予 {grace} s 以内に終わった"},
    {"serve.stopped_at_grace",
     "runsafe serve: stopped at the stop grace deadline ({grace} s): {n} request(s) still in "
     "progress ended and "
     "answered 503{dropped}",
     "runsafe serve：停止猶予の期限（{grace} s）で停止：処理中だった要求 {n} 件を終えて 503 "
     "で答えた{dropped}"},
    {"serve.dropped", "; {n} answer(s) not written within 2 s were dropped",
     "；2 s 以内に書けなかった答え {n} 件は破棄した"},

    // runsafe verify BUNDLE (cli/cmd_bundle.cpp, verify_bundle_file).
    {"bundle.v.head",
     "bundle    {file}: {members}, each matching MANIFEST.sha256 (manifest sha256 {manifest}); "
     "made by {by}",
     "バンドル  {file}：メンバー {n} 個、いずれも MANIFEST.sha256 と一致（manifest sha256 "
     "{manifest}）；作成 {by}"},
    {"bundle.v.unsigned",
     "signed    no: nothing says who made this bundle (runsafe bundle --sign KEY signs one)",
     "署名      なし：このバンドルを誰が作ったかを示すものがない（runsafe bundle --sign KEY "
     "で署名する）"},
    {"bundle.v.signed",
     "signed    by Ed25519 key sha256:{key} (valid signature; give --trusted-keys DIR to decide "
     "trust)",
     "署名      Ed25519 鍵 sha256:{key}（署名は有効；信頼するかどうかは --trusted-keys DIR "
     "で決める）"},
    {"bundle.v.trusted", "signed    by Ed25519 key sha256:{key}: trusted ({as} in {dir})",
     "署名      Ed25519 鍵 sha256:{key}：信頼する（{dir} の {as}）"},
    {"bundle.v.not_trusted",
     "signed    by Ed25519 key sha256:{key}: NOT trusted (no key in {dir} matches)",
     "署名      Ed25519 鍵 sha256:{key}：信頼しない（{dir} に一致する鍵がない）"},
    {"bundle.v.unsigned_untrusted",
     "trust     NOT trusted: the bundle is unsigned and --trusted-keys asks for a trusted signer",
     "信頼      信頼しない：バンドルに署名がなく、--trusted-keys は信頼できる署名者を求めている"},
    {"bundle.v.inconsistent", "trace     NOT consistent: {why}", "トレース  整合しない：{why}"},
    {"bundle.v.reproduced",
     "replay    reproduced from the bundle's own data: {headline} ({comparison}), {steps}, every "
     "value and hash "
     "identical",
     "再計算    バンドル自身のデータから再現された：{headline}（{comparison}）、{n} "
     "手順、すべての値とハッシュが一致"},
    {"bundle.v.not_reproduced", "replay    NOT reproduced from the bundle's own data: {cause}",
     "再計算    バンドル自身のデータから再現されない：{cause}"},
    {"bundle.v.replay_error", "  replay error: {message}", "  再計算のエラー：{message}"},
    {"bundle.v.installed",
     "installed {files} identical to this installation's, {differ} different, {absent} not "
     "installed here",
     "導入済み  データファイル {n} 個がこの環境のものと同一、{differ} 個が異なる、{absent} "
     "個はこの環境にない"},
    {"bundle.v.differs",
     "  - DIFFERS: {member} ({role} {name}): the bundle's SHA-256 {sha256}, the installed {path} "
     "has another",
     "  - 異なる：{member}（{role} {name}）：バンドルの SHA-256 は {sha256}、導入済みの {path} "
     "は別の値"},
    {"bundle.v.verified",
     "verified: the bundle reproduces from its own data, which matches this installation's",
     "検証済み：バンドルは自身のデータから再現され、そのデータはこの環境のものと一致する"},
    {"bundle.v.not_verified", "NOT verified (above)", "検証されない（上記）"},

    // runsafe grounds (cli/cmd_grounds.cpp).
    {"grounds.list_head", "ground classes in {dir}", "地盤種別（{dir}）"},
    {"grounds.level_motions", "{level} ({n} motions)", "{level}（設計地震動 {n} 波）"},
    {"grounds.level_word", "level {level}", "地震動レベル {level}"},
    {"grounds.not_shipped", "not shipped: {missing} (values unavailable; see {dir}/index.yaml)",
     "同梱していない：{missing}（値が入手できない；{dir}/index.yaml を参照）"},
    {"grounds.show_standard", "standard: {standard}", "基準：    {standard}"},
    {"grounds.show_source", "source:   {source}", "出典：    {source}"},
    {"grounds.show_status", "status:   {status}", "状態：    {status}"},
    {"grounds.show_file", "file:     {file} (sha256 {sha256})",
     "ファイル：{file}（sha256 {sha256}）"},
    {"grounds.level_head", "level {level}: {description}", "地震動レベル {level}：{description}"},
    {"grounds.target", "  target (5 % damping): Sa = {formula}",
     "  目標スペクトル（減衰定数 5 %）：Sa = {formula}"},
    {"grounds.corner_jump", "  largest jump at a corner period: {jump} %",
     "  折れ点周期での最大の段差：{jump} %"},
    {"grounds.discontinuity", "  discontinuity: {reason}", "  不連続：{reason}"},
    {"grounds.level_source", "  source: {source}", "  出典：{source}"},
    {"grounds.motions", "  design motions ({n}):", "  設計地震動（{n} 波）："},
    {"grounds.file_ok", "(file matches)", "（ファイルが一致）"},
    {"grounds.file_mismatch", "(MISMATCH: the file's hash starts {prefix}…)",
     "（不一致：ファイルのハッシュは {prefix}… で始まる）"},
    {"grounds.file_missing", "(file missing or not a regular file)",
     "（ファイルがないか、通常のファイルでない）"},
    {"grounds.generated_by", "  generated by: {how}", "  生成：{how}"},

    // runsafe paths (cli/cmd_paths.cpp; the reasons are runsafe/paths.hpp's ResolvedPath::why).
    {"paths.binary", "binary    {path}", "実行ファイル {path}"},
    {"paths.missing", "  (does not exist)", "（存在しない）"},
    {"paths.rule", "rule: {rule} ({why})", "規則：{rule}（{why}）"},
    {"paths.kind.editions", "editions", "版"},
    {"paths.kind.ground_classes", "ground classes", "地盤種別"},
    {"paths.kind.vehicles", "vehicles", "車両"},
    {"paths.kind.plugins", "plugins", "プラグイン"},
    {"paths.rule.option", "option", "オプション"},
    {"paths.rule.environment", "environment", "環境変数"},
    {"paths.rule.build_tree", "build tree", "ビルドツリー"},
    {"paths.rule.relative_to_binary", "relative to binary", "実行ファイルからの相対位置"},
    {"paths.rule.install_prefix", "install prefix", "インストール先"},
    // runsafe spectrum (cli/cmd_spectrum.cpp).
    {"spectrum.motion", "motion   {source}", "記録     {source}"},
    {"spectrum.samples", "         {n} samples, dt = {dt} s, duration {duration} s",
     "         {n} サンプル、dt = {dt} s、継続時間 {duration} s"},
    {"spectrum.pga", "PGA      {value} gal", "最大加速度 {value} gal"},
    {"spectrum.pgv", "PGV      {value} cm/s  (trapezoid, no baseline correction)",
     "最大速度   {value} cm/s  （台形則、基線補正なし）"},
    {"spectrum.check_si",
     "         the check's SI (as edition {edition} defines it), of this record; the check applies "
     "it to the crest "
     "response",
     "         照査の SI（版 {edition} "
     "の定義による）をこの記録について計算した値；照査はこれを構造物天端の応答に"
     "適用する"},
};

}  // namespace

std::span<const MessageEntry> output_messages() {
  return kOutputMessages;
}

}  // namespace runsafe::detail
