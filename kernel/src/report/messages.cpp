// The message catalogue (see runsafe/messages.hpp). The English templates are the engine's texts
// exactly as motion.cpp, plausibility.cpp, data_status.cpp and the engine's validity step write
// them (test_report "message catalogue" makes each one with the real function and recognises it).
#include "runsafe/messages.hpp"

#include <fmt/format.h>

#include <cstring>
#include <map>
#include <mutex>

#include "../strict_yaml.hpp"
#include "message_catalogue.hpp"
#include "../yaml_reader.hpp"
#include "runsafe/confine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/paths.hpp"

namespace runsafe {

namespace {

using Entry = detail::MessageEntry;

// {name} is an argument. The Japanese texts use the standard's terms (限界SI, 地盤種別, 設計
// スペクトル, 等価固有周期: domain-facts.md §1.1); they are runsafe's own translations.
constexpr Entry kCatalogue[] = {
    {"verdict.pass", "PASS", "合格"},
    {"verdict.fail", "FAIL", "不合格"},
    {"verdict.not_applicable", "NOT APPLICABLE", "適用外"},
    {"verdict.error", "ERROR", "エラー"},
    {"verdict.indicative", "{verdict} — indicative: {reasons}",
     "{verdict} — 参考値（設計標準の原典のデータによる照査ではない）：{reasons}"},
    // `runsafe compare --lang ja`: the words of a row (cli/cmd_compare.cpp).
    {"compare.title", "title: {title}", "表題：{title}"},
    {"compare.indicative_mark", "(indicative [{n}])", "（参考値 [{n}]）"},
    {"compare.indicative_reasons", "[{n}] indicative: {reasons}", "[{n}] 参考値：{reasons}"},
    {"compare.no_ground", "compare: give --ground CLASS (e.g. G3) or --motion FILE",
     "compare：--ground CLASS（例 G3）または --motion FILE を与えること"},
    // The errors of verify, editions, grounds, spectrum and figure under their --lang ja.
    {"verify.bundle_motion", "verify {file}: a bundle carries its own records: leave out --motion",
     "verify {file}：バンドルは自身の記録を含む：--motion を外すこと"},
    {"verify.bundle_json", "verify {file}: --json is for a trace file (a bundle holds its trace.json)",
     "verify {file}：--json はトレースファイル用（バンドルは自身の trace.json を含む）"},
    {"verify.trusted_keys", "--trusted-keys applies to a bundle (.rsb), not to a trace file",
     "--trusted-keys はバンドル（.rsb）に使うもので、トレースファイルには使えない"},
    {"editions.import_cannot_open", "cannot open the digitised curve", "デジタイズした曲線のファイルを開けない"},
    {"ground.dir_not_found",
     "ground-class directory '{dir}' not found (write a ground-class YAML file in the schema of "
     "docs/ground-classes.md into a directory of your own and use it as the ground-class directory (or set the "
     "environment variable RUNSAFE_GROUND_DIR))",
     "地盤種別のディレクトリ '{dir}' がない（docs/ground-classes.md の形式で地盤種別の YAML "
     "ファイルを自分のディレクトリに書き、それを地盤種別のディレクトリとして使うこと（または環境変数 "
     "RUNSAFE_GROUND_DIR を設定する））"},
    {"spectrum.si_norm", "--si-norm must be 'none' or 'range', got '{value}'",
     "--si-norm は 'none' か 'range' でなければならない（与えられた値 '{value}'）"},
    {"figure.schema", "figure spec: \"schema\" must be \"runsafe-figure/1\"",
     "図の仕様：\"schema\" は \"runsafe-figure/1\" でなければならない"},
    {"figure.panels", "figure spec: \"panels\" must be a non-empty array",
     "図の仕様：\"panels\" は空でない配列でなければならない"},
    {"figure.object", "figure spec: {where} must be an object", "図の仕様：{where} はオブジェクトでなければならない"},
    {"figure.unknown_key", "figure spec: {where}: unknown key '{key}' (accepted: {keys})",
     "図の仕様：{where}：不明なキー '{key}'（使えるキー：{keys}）"},
    {"figure.wrong_type", "figure spec: {where}: wrong type ({type})", "図の仕様：{where}：型が違う（{type}）"},
    {"figure.xy_length", "figure spec: {where}: x and y differ in length", "図の仕様：{where}：x と y の長さが違う"},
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
     "限界{index}は第三者による転記で、設計標準の原典と照合していない"},
    {"reason.limit.reconstructed", "limit reconstructed by runsafe from the method, not the printed curve",
     "限界{index}は runsafe が手法から再構成した値で、設計標準の原典の曲線ではない"},
    {"reason.limit.derived", "limit derived by runsafe, not the printed standard",
     "限界{index}は runsafe が導出した値で、設計標準の原典値ではない"},
    {"reason.limit.fixture", "limit is test data, not design data", "限界{index}は試験用データで、設計用データではない"},
    {"reason.spectrum.transcribed-unverified",
     "{ground_class} {level} design spectrum transcribed by a third party, not verified against the printed "
     "standard",
     "地盤種別 {ground_class} の {level} 設計スペクトルは第三者による転記で、設計標準の原典と照合していない"},
    {"reason.spectrum.reconstructed", "{ground_class} {level} design spectrum reconstructed, not the printed standard",
     "地盤種別 {ground_class} の {level} 設計スペクトルは再構成した値で、設計標準の原典値ではない"},
    {"reason.spectrum.derived", "{ground_class} {level} design spectrum derived by runsafe, not the printed standard",
     "地盤種別 {ground_class} の {level} 設計スペクトルは runsafe が導出した値で、設計標準の原典値ではない"},
    {"reason.spectrum.fixture", "{ground_class} {level} design spectrum is test data, not design data",
     "地盤種別 {ground_class} の {level} 設計スペクトルは試験用データで、設計用データではない"},
    // Plugin texts (the provision plugins' warnings and not-applicable reasons).
    {"plugin.vehicle_assumption", "vehicle parameter is an assumption, not from the standard: {source}",
     "車両パラメータは基準によらない仮定：(英語) {source}"},
    {"plugin.teq_positive", "T_eq must be a positive period", "T_eq は正の周期でなければならない"},
    // strict: a decided verdict that rests on plausibility warnings (engine.cpp).
    {"strict.one", "strict: the {verdict} ({message}) rests on 1 plausibility warning, so it is an error: {warning}",
     "strict：{verdict}（{message}）は妥当性の注意 1 件を伴うためエラーとする：{warning}"},
    {"strict.many",
     "strict: the {verdict} ({message}) rests on {n} plausibility warnings, so it is an error: {warning}",
     "strict：{verdict}（{message}）は妥当性の注意 {n} 件を伴うためエラーとする：{warning}"},
    // The input errors a user meets most (the kernel's and the CLI's texts; a location
    // "file:line: " or an option "--teq: " before them is kept as it is).
    {"error.unknown_ground_class",
     "unknown ground class '{id}' in {dir} (available: {known}); to add a class, write a ground-class YAML file in "
     "the schema of docs/ground-classes.md into a directory of your own and use it as the ground-class directory "
     "(or set the environment variable RUNSAFE_GROUND_DIR)",
     "地盤種別 '{id}' は {dir} にない（あるもの：{known}）。地盤種別を加えるには、docs/ground-classes.md の形式で"
     "地盤種別の YAML ファイルを自分のディレクトリに書き、それを地盤種別のディレクトリとして使うこと（または環境変数 "
     "RUNSAFE_GROUND_DIR を設定する）"},
    {"error.ground_class_not_shipped",
     "ground class {id} ({name}) is not in the shipped data ({dir}): {reason}. To use it, write a ground-class YAML "
     "file in the schema of docs/ground-classes.md into a directory of your own and use it as the ground-class "
     "directory (or set the environment variable RUNSAFE_GROUND_DIR). Classes available: {known}",
     "地盤種別 {id}（(英語) {name}）は同梱のデータ（{dir}）にない：(英語) {reason}。使うには、docs/ground-classes.md の形式で"
     "地盤種別の YAML ファイルを自分のディレクトリに書き、それを地盤種別のディレクトリとして使うこと（または環境変数 "
     "RUNSAFE_GROUND_DIR を設定する）。使える地盤種別：{known}"},
    {"error.unknown_level",
     "unknown level '{level}' of ground class {id} (available: {known}; 'L2' is an alias of L2-II)",
     "地盤種別 {id} に地震動レベル '{level}' はない（あるもの：{known}；'L2' は L2-II の別名）"},
    {"error.unknown_edition_near", "unknown edition '{id}' (did you mean {near}? known: {known}; directory {dir})",
     "基準の版 '{id}' はない（{|near} の誤りではないか。あるもの：{known}；ディレクトリ {dir}）"},
    {"error.unknown_edition", "unknown edition '{id}' (known: {known}; directory {dir})",
     "基準の版 '{id}' はない（あるもの：{known}；ディレクトリ {dir}）"},
    // An id with a control character (engine/assessment_steps.cpp), escaped as \xNN in {id}.
    {"error.edition_control", "edition '{id}' contains a control character (a NUL, line break or tab is no part of an id)",
     "基準の版 '{id}' に制御文字がある（NUL、改行、タブは識別子に使えない）"},
    {"error.ground_control",
     "ground class '{id}' contains a control character (a NUL, line break or tab is no part of an id)",
     "地盤種別 '{id}' に制御文字がある（NUL、改行、タブは識別子に使えない）"},
    {"error.level_control", "level '{id}' contains a control character (a NUL, line break or tab is no part of an id)",
     "地震動レベル '{id}' に制御文字がある（NUL、改行、タブは識別子に使えない）"},
    {"error.period_malformed", "{option}: expected a period in s > 0, got \"{text}\"",
     "{option}：0 より大きい周期（秒）を与えること（与えられた値 \"{text}\"）"},
    {"error.no_unit_column",
     "the file states no unit of its values (no header comment such as \"# t [s], acc [gal]\", and no unit in the "
     "column name \"{column}\"); give the unit: gal, m/s2 or g",
     "ファイルに値の単位の記載がない（\"# t [s], acc [gal]\" のような見出しコメントも、列名 \"{column}\" の単位も"
     "ない）：単位（gal、m/s2 または g）を与えること"},
    {"error.no_unit",
     "the file states no unit of its values (no header comment such as \"# t [s], acc [gal]\"); give the unit: gal, "
     "m/s2 or g",
     "ファイルに値の単位の記載がない（\"# t [s], acc [gal]\" のような見出しコメントがない）：単位（gal、m/s2 または "
     "g）を与えること"},
    // A PEER AT2 file cut inside its last value (records/peer_at2.cpp).
    {"error.peer_cut_no_exponent",
     "PEER AT2: the last value \"{value}\" has no exponent, while every other value is in E-notation (e.g. "
     "\"{example}\"): the file looks cut inside its last value (truncated file?)",
     "PEER AT2：最後の値 \"{value}\" に指数部がない。ほかの値はすべて指数表記（例 \"{example}\"）：ファイルが最後の"
     "値の途中で切れている可能性がある（途中で切れたファイル？）"},
    {"error.peer_cut_exponent",
     "PEER AT2: the last value \"{value}\" has {n} exponent digit(s), while every other value has at least {m} (e.g. "
     "\"{example}\"): the file looks cut inside its last value (truncated file?)",
     "PEER AT2：最後の値 \"{value}\" の指数部は {n} 桁で、ほかの値はすべて {m} 桁以上（例 \"{example}\"）：ファイルが"
     "最後の値の途中で切れている可能性がある（途中で切れたファイル？）"},
    {"error.peer_cut_fraction",
     "PEER AT2: the last value \"{value}\" has {n} digit(s) after the point, while every other value has {m} (e.g. "
     "\"{example}\"): the file looks cut inside its last value (truncated file?)",
     "PEER AT2：最後の値 \"{value}\" の小数点以下は {n} 桁で、ほかの値はすべて {m} 桁（例 \"{example}\"）：ファイルが"
     "最後の値の途中で切れている可能性がある（途中で切れたファイル？）"},
    // A record cut inside its last value, the other line-based formats (records/last_value.cpp); the
    // format's name before it ("K-NET: ") is kept as a prefix.
    {"error.cut_no_exponent",
     "the last value \"{value}\" has no exponent, while every other value is in E-notation (e.g. "
     "\"{example}\"): the file looks cut inside its last value (truncated file?)",
     "最後の値 \"{value}\" に指数部がない。ほかの値はすべて指数表記（例 \"{example}\"）：ファイルが最後の"
     "値の途中で切れている可能性がある（途中で切れたファイル？）"},
    {"error.cut_exponent",
     "the last value \"{value}\" has {n} exponent digit(s), while every other value has at least {m} (e.g. "
     "\"{example}\"): the file looks cut inside its last value (truncated file?)",
     "最後の値 \"{value}\" の指数部は {n} 桁で、ほかの値はすべて {m} 桁以上（例 \"{example}\"）：ファイルが"
     "最後の値の途中で切れている可能性がある（途中で切れたファイル？）"},
    {"error.cut_fraction",
     "the last value \"{value}\" has {n} digit(s) after the point, while every other value has {m} (e.g. "
     "\"{example}\"): the file looks cut inside its last value (truncated file?)",
     "最後の値 \"{value}\" の小数点以下は {n} 桁で、ほかの値はすべて {m} 桁（例 \"{example}\"）：ファイルが"
     "最後の値の途中で切れている可能性がある（途中で切れたファイル？）"},
    {"error.cut_column",
     "the last value \"{value}\" ends at column {n}, while every other value in its place on a line ends at "
     "column {m} (fixed-width columns, e.g. \"{example}\"): the file looks cut inside its last value (truncated file?)",
     "最後の値 \"{value}\" は {n} 桁目で終わる。行の同じ位置のほかの値はすべて {m} 桁目で終わる（固定幅の"
     "列、例 \"{example}\"）：ファイルが最後の値の途中で切れている可能性がある（途中で切れたファイル？）"},
    {"error.cut_column_declared",
     "the last value \"{value}\" ends at column {n}, while its field of the format {declared} (line {line}) "
     "ends at column {m}, as every other value in its place on a line does (e.g. \"{example}\"): the file looks cut "
     "inside its last value (truncated file?)",
     "最後の値 \"{value}\" は {n} 桁目で終わるが、{line} 行目の書式 {declared} ではその欄は {m} 桁目で終わり、"
     "行の同じ位置のほかの値もすべてそこで終わる（例 \"{example}\"）：ファイルが最後の値の途中で切れている可能性が"
     "ある（途中で切れたファイル？）"},
    {"error.cannot_open_record", "cannot open the record file", "記録ファイルを開けない"},
    {"error.cannot_open_file", "cannot open the {what} file", "{what} ファイルを開けない"},
    {"error.no_such_file", "'{file}': no such file", "'{file}'：ファイルがない"},
    {"error.cannot_read_missing", "cannot read the file (it does not exist?)",
     "ファイルを読めない（存在しない可能性がある）"},
    {"error.dt_required", "one-column record: the time step must be given",
     "1 列の記録：時間刻みを与えなければならない"},
    {"error.not_a_number_comma",
     "column {col}: expected a finite number, got \"{text}\" (with the decimal comma declared, fields are "
     "separated by ';', tabs or blanks)",
     "{col} 列目：有限の数値が必要（与えられた値 \"{text}\"；小数点にカンマを宣言した場合、区切りは ';'、タブまたは"
     "空白）"},
    {"error.not_a_number", "column {col}: expected a finite number, got \"{text}\"",
     "{col} 列目：有限の数値が必要（与えられた値 \"{text}\"）"},
    {"error.columns_found",
     "{n} columns found (\"{line}\"): expected 1 (acceleration, with a given time step) or 2 (time, acceleration); "
     "choose the acceleration column by its number (1 to {max})",
     "{n} 列ある（\"{line}\"）：1 列（加速度、時間刻みを与える）または 2 列（時刻、加速度）が必要；加速度の列を番号"
     "（1〜{max}）で選ぶこと"},
    {"error.header_two_no_time",
     "header row \"{header}\" found ({n} columns, the first not named as a time): choose the acceleration column by "
     "its name, e.g. {name}, and give the time step or choose the time column",
     "見出し行 \"{header}\" がある（{n} 列、先頭の列名が時刻ではない）：加速度の列を名前で選ぶこと（例 {name}）。"
     "あわせて時間刻みを与えるか時刻の列を選ぶこと"},
    {"error.header_with_time",
     "header row \"{header}\" found ({n} columns): choose the acceleration column by its name, e.g. {name} (the "
     "time is read from the first column unless another is chosen)",
     "見出し行 \"{header}\" がある（{n} 列）：加速度の列を名前で選ぶこと（例 {name}；時刻は別の列を選ばない限り"
     "先頭の列から読む）"},
    {"error.header_found", "header row \"{header}\" found ({n} columns): choose the acceleration column by its name, "
                           "e.g. {name}",
     "見出し行 \"{header}\" がある（{n} 列）：加速度の列を名前で選ぶこと（例 {name}）"},
    {"error.decimal_commas",
     "decimal commas found (\"{line}\": ',' between digits, fields separated by '{sep}'): read the file with the "
     "decimal comma declared",
     "小数点のカンマがある（\"{line}\"：数字の間の ','、区切り '{sep}'）：小数点にカンマを宣言して読むこと"},
    {"error.header_count",
     "header row \"{header}\" names {n} columns, but line {line} has {m} fields",
     "見出し行 \"{header}\" は {n} 列を名付けるが、{line} 行目は {m} 個の値を持つ"},
    {"error.fields", "expected {n} fields as on line {first}, got {m}", "{first} 行目と同じ {n} 個の値が必要（{m} 個）"},
    {"error.samples", "expected at least 2 samples, found {n}", "2 点以上の値が必要（{n} 点）"},
    {"error.dt_not_uniform", "time step is not uniform: sample {i} has t = {t} s, expected {e} s (dt = {dt} s)",
     "時間刻みが一定でない：{i} 点目の時刻 t = {t} s（期待値 {e} s、dt = {dt} s）"},
    {"error.time_increase", "time column must increase", "時刻の列は増加しなければならない"},
    {"error.column_out_of_range", "{what} column {n} requested, the file has {m} columns",
     "{what}の列 {n} が指定されたが、ファイルは {m} 列"},
    {"error.column_out_of_range_one", "{what} column {n} requested, the file has 1 column",
     "{what}の列 {n} が指定されたが、ファイルは 1 列"},
    {"error.column_not_in_header", "{what} column \"{name}\" is not in the header row (its columns: {columns})",
     "{what}の列 \"{name}\" は見出し行にない（列：{columns}）"},
    {"error.column_by_name_no_header",
     "{what} column \"{name}\" requested by name, but the file has no header row (its first line is numbers): "
     "choose the column by its number (1 to {n})",
     "{what}の列 \"{name}\" が名前で指定されたが、ファイルに見出し行がない（先頭行が数値）：列を番号（1〜{n}）で"
     "選ぶこと"},
    {"error.unknown_format", "unknown record format '{name}' (supported: {list})",
     "記録の形式 '{name}' は不明（対応する形式：{list}）"},
    {"error.field_missing", "{field}: missing", "{field}：項目がない"},
    // Why a data directory is where it is (runsafe/paths.hpp, ResolvedPath::why; `runsafe paths`).
    {"paths.why.option", "given explicitly", "明示的に指定"},
    {"paths.why.build_tree", "the binary {binary} is in the build tree {tree}",
     "実行ファイル {binary} がビルドツリー {tree} の中にある"},
    {"paths.why.beside_binary", "<prefix>/{folder} of the binary {binary}", "実行ファイル {binary} の <prefix>/{folder}"},
    {"paths.why.install_prefix", "configured install prefix {prefix}", "構成時のインストール先 {prefix}"},
    // The command line's hints (cli/engine_options.hpp).
    {"hint.units", "give the record's unit with --motion-units gal, --motion-units g or --motion-units m/s2",
     "記録の単位を --motion-units gal、--motion-units g または --motion-units m/s2 で与えること"},
    {"hint.column_name", "read it with --column {name}", "--column {name} で読むこと"},
    {"hint.column_number", "give the acceleration column with --column N (N from 1)",
     "加速度の列を --column N で与えること（N は 1 から数える）"},
    {"hint.time_column", "choose the columns with --column and --time-column (or give --motion-dt without a time "
                         "column)",
     "列を --column と --time-column で選ぶこと（または時刻の列なしで --motion-dt を与える）"},
    {"hint.decimal", "give --decimal comma", "--decimal comma を与えること"},
    {"hint.dt", "give the time step with --motion-dt SECONDS", "時間刻み（秒）を --motion-dt SECONDS で与えること"},
    {"hint.ground_dir", "give the directory with --ground-dir DIR", "ディレクトリを --ground-dir DIR で与えること"},
};

// Argument values that are English words of the engine (the origin of a unit, a motion's name).
constexpr std::pair<const char*, const char*> kWordsJa[] = {
    {"stated in the file", "ファイルの記載"}, {"given by the caller", "利用者の指定"},
    {"of the motion", "地震動の値"},          {"the motion", "地震動"},
    {"PASS", "合格"},                          {"FAIL", "不合格"},
    {"pass", "合格"},                          {"fail", "不合格"},
    {"acceleration", "加速度"},                {"time", "時刻"},
    {"record", "記録"},                        {"(ratio)", "（比）"},
    {"device", "デバイス"}};

// Every row: the engine's texts first, then the data files' (a text both could match is the engine's).
// The commands' output words (`output` rows: bare words such as "index" or "editions") are only
// looked up by id, never recognised in a text: a field named "editions" in an error stays a name.
template <class F>
const Entry* find_if_entry(F&& f, bool output = true) {
  for (const auto& e : kCatalogue)
    if (f(e)) return &e;
  for (const auto& e : detail::data_file_messages())
    if (f(e)) return &e;
  for (const auto& e : detail::system_messages())
    if (f(e)) return &e;
  if (output)
    for (const auto& e : detail::output_messages())
      if (f(e)) return &e;
  return nullptr;
}

const Entry* find_entry(std::string_view id) {
  return find_if_entry([&](const Entry& e) { return id == e.id; });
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

std::optional<std::string> translate_known(std::string_view english, const MessageArgs& context);

// "a, b or c" -> "a、b または c" (the separators of or_list, runsafe/suggest.hpp).
std::string japanese_list(std::string_view english) {
  std::string out;
  for (std::size_t i = 0; i < english.size();) {
    if (english.compare(i, 4, " or ") == 0) {
      out += " または ";
      i += 4;
    } else if (english.compare(i, 2, ", ") == 0) {
      out += "、";
      i += 2;
    } else {
      out += english[i++];
    }
  }
  return out;
}

// Arguments that carry user data by construction (names, labels, ids, file names, paths, keys): shown
// as written under ja, never looked up among the catalogue's words or messages, so a motion labelled
// "record" or an edition or file named like a catalogue text is not translated. `who` is a motion's
// label or file, or runsafe's own "the motion" (pga_plausibility_warning), the one value translated.
bool data_argument(std::string_view name, std::string_view value) {
  static constexpr std::string_view kData[] = {
      "name",  "names", "label",  "id",     "ids",     "file",     "files",  "path", "dir",    "folder",
      "key",   "keys",  "edition", "source", "title",  "plugin",   "vehicle", "member", "members", "manifest",
      "tag",   "csv",   "column", "columns", "header", "address",  "lock"};
  if (name == "who") return value != "the motion";
  for (const auto d : kData)
    if (name == d) return true;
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
    // {~name} (Japanese templates only): a text from outside runsafe (libyaml's, the system's),
    // translated when the catalogue knows it, else kept in English marked "(英語)".
    // {|name} (Japanese templates only): an English list "a, b or c" (or_list), joined the
    // Japanese way ("a、b または c"); the items are ids and stay as they are.
    const bool outside = p.text.rfind('~', 0) == 0;
    const bool joined = p.text.rfind('|', 0) == 0;
    const std::string name = outside || joined ? p.text.substr(1) : p.text;
    const std::string* v = nullptr;
    for (const auto* list : {&args, &context})
      for (const auto& [k, x] : *list)
        if (!v && k == name) v = &x;
    if (!v) throw Error(fmt::format("message '{}': argument '{}' not given", id, name));
    std::string value = *v;
    if (ja && !data_argument(name, value)) {
      bool known = false;
      for (const auto& [en, j] : kWordsJa)
        if (value == en) value = j, known = true;
      // An argument that is itself a message of the catalogue (the warning a strict error quotes).
      if (const auto inner = translate_known(value, context)) value = *inner, known = true;
      if (outside && !known) value = "(英語) " + value;
      if (joined && !known) value = japanese_list(value);
    }
    out += value;
  }
  return out;
}

}  // namespace

std::vector<std::string> message_ids() {
  std::vector<std::string> v;
  find_if_entry([&](const Entry& e) {
    v.emplace_back(e.id);
    return false;
  });
  return v;
}

std::string message_text(std::string_view id, const MessageArgs& args, Language lang, const MessageArgs& context) {
  const Entry* e = find_entry(id);
  if (!e) throw Error(fmt::format("unknown message id '{}'", id));
  return fill(id, lang == Language::ja ? e->ja : e->en, args, context, lang == Language::ja);
}

namespace {

// The English templates a text is recognised against, parsed once per process, in the catalogue's
// order (find_if_entry without the output rows). Parsing them on every recognition was a third of
// every command's start-up: the process guards fill their Japanese texts at start, and each
// argument of a Japanese text is tried against the whole catalogue.
const std::vector<std::pair<const Entry*, std::vector<Part>>>& recognisable_templates() {
  static const auto templates = [] {
    std::vector<std::pair<const Entry*, std::vector<Part>>> v;
    find_if_entry([&](const Entry& e) {
      v.emplace_back(&e, parse_template(e.en));
      return false;
    }, false);
    return v;
  }();
  return templates;
}

}  // namespace

std::optional<RecognisedMessage> recognise_message(std::string_view english) {
  MessageArgs args;
  for (const auto& [e, parts] : recognisable_templates()) {
    args.clear();
    if (match_from(english, 0, parts, 0, args)) return RecognisedMessage{e->id, std::move(args)};
  }
  return std::nullopt;
}

namespace {

// The Japanese text of `english` when the catalogue knows it (a leading "label: " or "file:line: "
// kept as "label："), else none.
std::optional<std::string> translate_known(std::string_view english, const MessageArgs& context) {
  const auto render = [&](std::string_view text) -> std::optional<std::string> {
    const auto m = recognise_message(text);
    if (!m) return std::nullopt;
    try {
      return message_text(m->id, m->args, Language::ja, context);
    } catch (const Error&) {
      return std::nullopt;  // a context argument the caller did not give: the English text stays
    }
  };
  if (auto t = render(english)) return t;
  // A motion's warning within a set ("G3-L1-2: the record lasts ..."), an error's location
  // ("kobe.csv:1: column 2: ...") or option ("--teq: ..."): the prefix is kept.
  for (auto colon = english.find(": "); colon != std::string_view::npos && colon > 0;
       colon = english.find(": ", colon + 2))
    if (auto t = render(english.substr(colon + 2))) return std::string(english.substr(0, colon)) + "：" + *t;
  return std::nullopt;
}

}  // namespace

namespace {

// Several messages joined by "; " (the causes of a replay difference, verify.cpp): each part the
// catalogue's, joined by "；". A part may itself hold "; " (the split is tried at every one).
std::optional<std::string> translate_joined(std::string_view english, const MessageArgs& context) {
  for (auto sep = english.find("; "); sep != std::string_view::npos; sep = english.find("; ", sep + 2)) {
    const auto head = translate_known(english.substr(0, sep), context);
    if (!head) continue;
    const std::string_view tail = english.substr(sep + 2);
    if (auto rest = translate_known(tail, context)) return *head + "；" + *rest;
    if (auto rest = translate_joined(tail, context)) return *head + "；" + *rest;
  }
  return std::nullopt;
}

}  // namespace

std::string translate_message(std::string_view english, Language lang, const MessageArgs& context) {
  if (lang == Language::en) return std::string(english);
  // Joined messages first: a match of the whole text would take the rest into its last argument.
  if (english.find("; ") != std::string_view::npos)
    if (auto t = translate_joined(english, context)) return *t;
  if (auto t = translate_known(english, context)) return *t;
  return "(英語) " + std::string(english);
}

std::string response_definition_text(std::string_view english, Language lang) {
  std::string s(english);
  if (lang == Language::en) return s;
  // The words of response.cpp and si.cpp, longest first (one would otherwise cut another).
  static const std::pair<const char*, const char*> words[] = {
      {"PV = peak relative velocity of the structure (crest SDOF u̇, relative to the ground)",
       "PV = 構造物の最大相対速度（天端の1自由度系の u̇、地盤に対する）"},
      {"PV = peak absolute crest velocity (", "PV = 構造物天端の最大絶対速度（"},
      {"no baseline correction)", "基線補正なし）"},
      {" baseline correction)", " による基線補正）"},
      {"; crest acceleration high-pass ", "；天端加速度にハイパス "},
      {" Hz (zero-phase Butterworth, order ", " Hz（ゼロ位相 Butterworth、次数 "},
      {"; crest SDOF h = ", "；構造物天端の1自由度系 h = "},
      {", trapezoid, ", "、台形則、"}};
  for (const auto& [en, ja] : words)
    for (auto at = s.find(en); at != std::string::npos; at = s.find(en, at + std::strlen(ja)))
      s.replace(at, std::strlen(en), ja);
  // The filter's order closes its parenthesis: "次数 4)" → "次数 4）".
  for (auto at = s.find("次数 "); at != std::string::npos; at = s.find("次数 ", at + 1)) {
    const auto close = s.find(')', at);
    if (close != std::string::npos) s.replace(close, 1, "）");
  }
  return s;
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
  // Read confined to the editions directory (a link out of it is refused, as for any data file);
  // only a missing file means "no translations" (every title then marked "（和訳なし）").
  std::optional<std::filesystem::path> found;
  try {
    found = resolve_confined(dir, "translations/ja.yaml");
  } catch (const MissingFileError&) {
  }
  if (found) {
    const std::filesystem::path f = *found;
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
