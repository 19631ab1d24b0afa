// The message catalogue's rows for data files, paths and plugins (see runsafe/messages.hpp and
// message_catalogue.hpp). The English templates are the texts exactly as the strict YAML loader
// (yaml_reader.hpp, plugins/common/strict_yaml.hpp, strict_yaml.cpp), the edition, ground-class
// and limit-table readers, the path confinement (confine.cpp) and the plugin binding (engine.cpp)
// write them; test_report "data-file messages" makes them with the real loaders and recognises them.
// A location ("file:line: ") or a field ("si_definition.damping: ") before a text is kept by
// translate_message, so most rows are the part after the field. Field names, values and paths stay
// as written in the file; an English text from outside runsafe (libyaml's, the system's) is marked
// "(英語)". Terms as in messages.cpp (妥当な範囲, ディレクトリ, 基準の版, 地震動レベル).
#include "message_catalogue.hpp"

namespace runsafe::detail {

namespace {

// Order matters where two templates could match one text: the more specific one first.
constexpr MessageEntry kDataMessages[] = {
    // The document and its keys (yaml_reader.hpp, the ground-class reader, limit_block.hpp).
    {"schema.file_empty", "the file is empty (expected a YAML map of keys)",
     "ファイルが空（キーと値の YAML マップが必要）"},
    {"schema.document_not_map", "the document must be a YAML map of keys",
     "文書はキーと値の YAML マップでなければならない"},
    {"schema.unknown_key", "unknown key (expected one of: {list})", "不明なキー（使えるキー：{list}）"},
    {"schema.unknown_key_named", "unknown key '{key}' (allowed: {list})", "不明なキー '{key}'（使えるキー：{list}）"},
    {"schema.missing_required", "missing required field '{key}'", "必須の項目 '{key}' がない"},
    {"schema.duplicate_key", "{key}: duplicate key (first at line {line}); each key may appear once",
     "{key}：キーの重複（最初は {line} 行目）。各キーは 1 回だけ書ける"},
    {"schema.duplicate_key_json", "duplicate key; each key may appear once", "キーの重複。各キーは 1 回だけ書ける"},
    {"schema.map", "must be a map", "マップでなければならない"},
    {"schema.map_plugin", "must be a map (the plugin's parameters)", "マップ（プラグインのパラメータ）でなければならない"},
    {"schema.mapping", "expected a mapping (key: value lines)", "マップ（key: value の行）が必要"},
    {"schema.list", "must be a list", "リストでなければならない"},
    {"schema.list_may_be_empty", "must be a list (may be empty: [])", "リストでなければならない（空でもよい：[]）"},
    {"schema.list_numbers", "must be a list of numbers", "数値のリストでなければならない"},
    {"schema.list_strings", "must be a non-empty list of strings", "空でない文字列のリストでなければならない"},
    {"schema.string", "must be a non-empty string", "空でない文字列でなければならない"},
    {"schema.number", "must be a number", "数値でなければならない"},
    {"schema.finite", "must be finite", "有限でなければならない"},
    {"schema.finite_decimal", "must be a finite number (decimal), got '{text}'",
     "有限の数値（10 進表記）でなければならない（与えられた値 '{text}'）"},
    {"schema.positive", "must be > 0", "0 より大きくなければならない"},
    {"schema.increasing", "must be strictly increasing", "狭義単調増加でなければならない"},
    {"schema.boolean", "must be true or false", "true または false でなければならない"},
    {"schema.one_of", "must be one of {list}, got '{text}'", "{list} のいずれかでなければならない（与えられた値 '{text}'）"},
    // before the "must be {a} or {b}" rows, which would also match it (edition.cpp)
    {"edition.vehicle_file_path",
     "must be a path relative to the data root, e.g. vehicles/NAME.yaml (no absolute path, no '.', '..' or empty "
     "part, no backslash), got '{text}'",
     "データルートからの相対パス（例 vehicles/NAME.yaml）でなければならない（絶対パス、'.'、'..' や空の要素、"
     "バックスラッシュは使えない。与えられた値 '{text}'）"},
    {"schema.two_words_quoted", "must be '{a}' or '{b}', got '{text}'",
     "'{a}' または '{b}' でなければならない（与えられた値 '{text}'）"},
    {"schema.exact_got", "must be '{value}', got '{text}'", "'{value}' でなければならない（与えられた値 '{text}'）"},
    {"schema.two_words", "must be {a} or {b}, got '{text}'", "{a} または {b} でなければならない（与えられた値 '{text}'）"},
    {"schema.exact", "must be '{value}'", "'{value}' でなければならない"},
    {"schema.range",
     "= {value} is outside the plausible range [{lo}, {hi}] {unit} ({why})",
     "= {value} は妥当な範囲 [{lo}, {hi}] {unit} の外（{why}）"},
    // The reasons given with a plausible range (edition.cpp).
    {"schema.why.si_damping", "SI oscillators are damped 5 % or 20 %; 5 for 0.05 is a percent slip",
     "SI の振動子の減衰は 5 % か 20 %。0.05 のところに 5 と書くのは百分率の書き誤り"},
    {"schema.why.structure_damping", "structures are damped 2-10 %; 5 for 0.05 is a percent slip",
     "構造物の減衰は 2〜10 %。0.05 のところに 5 と書くのは百分率の書き誤り"},
    {"schema.why.band_start", "the SI band starts at 0.1 s", "SI の周期帯は 0.1 s から"},
    {"schema.why.band_end", "the SI band ends at 2.5 s", "SI の周期帯は 2.5 s まで"},
    {"schema.why.grid_step", "the SI grid step is 0.01 s", "SI の周期の刻みは 0.01 s"},
    {"schema.why.highpass", "a baseline high-pass sits at 0.01-1 Hz; above 10 Hz it removes the shaking itself",
     "基線補正のハイパスは 0.01〜1 Hz。10 Hz を超えると揺れそのものを除いてしまう"},
    {"schema.why.teq", "structure periods of viaducts are 0.1-3 s", "高架橋の構造物の周期は 0.1〜3 s"},
    // Edition files (edition.cpp).
    {"edition.four_digit_year", "must be a four-digit year", "4 桁の年でなければならない"},
    {"edition.id_chars", "only a-z, 0-9, '-', '.', '_' are allowed", "使える文字は a-z、0-9、'-'、'.'、'_' だけ"},
    {"edition.levels", "must be a non-empty list of seismic levels, e.g. [L1]",
     "地震動レベルの空でないリストでなければならない（例 [L1]）"},
    {"edition.l2_ambiguous", "'L2' is ambiguous: write L2-I or L2-II", "'L2' はあいまい：L2-I または L2-II と書くこと"},
    {"edition.duplicate_level", "duplicate level", "地震動レベルの重複"},
    {"edition.scope_source", "must say where the scope comes from", "適用範囲の根拠を書かなければならない"},
    {"edition.teq_list", "must be a list [min, max] in seconds", "秒単位のリスト [min, max] でなければならない"},
    {"edition.teq_order", "needs 0 < min < max", "0 < min < max でなければならない"},
    {"edition.duplicate_assumption", "duplicate assumption id", "仮定の id の重複"},
    {"edition.two_points", "needs at least 2 points", "2 点以上が必要"},
    {"edition.whole_order", "must be a whole number in [1, 16]", "[1, 16] の整数でなければならない"},
    {"edition.pv_only", "applies to PV only; this edition's index is SI", "PV にのみ適用する。この版の指標は SI"},
    {"schema.hex64", "must be 64 lower-case hex digits", "小文字の 16 進数 64 桁でなければならない"},
    {"edition.directory_missing", "edition directory '{dir}' does not exist", "基準の版のディレクトリ '{dir}' がない"},
    // Ground-class files (ground.cpp).
    {"ground.unit", "'unit' must be gal, m/s2 or g, got \"{text}\"",
     "'unit' は gal、m/s2 または g でなければならない（与えられた値 \"{text}\"）"},
    {"ground.one_of", "'{key}' must be one of {list}, got \"{text}\"",
     "'{key}' は {list} のいずれかでなければならない（与えられた値 \"{text}\"）"},
    {"ground.must_be", "'{key}' must be {what}, got \"{text}\"", "'{key}' は {what} でなければならない（与えられた値 \"{text}\"）"},
    {"ground.what.tb", "a positive period in s (corner rising -> plateau)", "正の周期（秒；rising から plateau への角）"},
    {"ground.what.tc", "a positive period in s (corner plateau -> falling)", "正の周期（秒；plateau から falling への角）"},
    {"ground.what.power", "a positive number in {unit}·s^-exponent", "{unit}·s^-exponent 単位の正の数"},
    {"ground.what.positive", "a positive number in {unit}", "{unit} 単位の正の数"},
    {"ground.what.number", "a number", "数値"},
    {"ground.text", "'{key}' must be a text value", "'{key}' は文字列でなければならない"},
    {"ground.not_empty", "'{key}' must not be empty", "'{key}' は空であってはならない"},
    {"ground.tc_tb", "'tc' ({tc} s) must be greater than 'tb' ({tb} s)",
     "'tc'（{tc} s）は 'tb'（{tb} s）より大きくなければならない"},
    {"ground.mapping", "expected a ground-class mapping (see docs/ground-classes.md)",
     "地盤種別のマップが必要（docs/ground-classes.md を参照）"},
    {"ground.sha256",
     "{file}: SHA-256 mismatch for design motion {label} (the ground-class file expects {expected}, the file's hash "
     "starts {got}); the file was changed or the YAML is out of date",
     "{file}：設計地震動 {label} の SHA-256 が一致しない（地盤種別ファイルの期待値 {expected}、ファイルのハッシュの先頭 "
     "{got}）：ファイルが変更されたか、YAML が古い"},
    {"ground.none_available",
     "no ground classes available: ground-class directory '{dir}' not found (write a ground-class YAML file in the "
     "schema of docs/ground-classes.md into a directory of your own and use it as the ground-class directory (or "
     "set the environment variable RUNSAFE_GROUND_DIR))",
     "地盤種別がない：地盤種別のディレクトリ '{dir}' がない（docs/ground-classes.md の形式で地盤種別の YAML "
     "ファイルを自分のディレクトリに書き、それを地盤種別のディレクトリとして使うこと（または環境変数 "
     "RUNSAFE_GROUND_DIR を設定する））"},
    // The strict YAML loader (plugins/common/strict_yaml.hpp, strict_yaml.cpp, read_file.cpp).
    {"yaml.one_document", "only one YAML document per file is allowed (found a second '---')",
     "1 ファイルに書ける YAML 文書は 1 つだけ（2 つ目の '---' がある）"},
    {"yaml.alias", "aliases (*name) are not allowed in runsafe data files; write the value out",
     "エイリアス（*name）は runsafe のデータファイルでは使えない：値をそのまま書くこと"},
    {"yaml.anchor", "anchors (&{name}) are not allowed in runsafe data files; write the value out",
     "アンカー（&{name}）は runsafe のデータファイルでは使えない：値をそのまま書くこと"},
    {"yaml.nodes", "more than {n} YAML nodes; the file is too large to be a data file",
     "YAML のノードが {n} 個を超える：データファイルとしては大きすぎる"},
    {"yaml.complex_key", "complex keys (a list or map used as a key, '? ...') are not allowed; keys are plain text",
     "複合キー（キーとして使ったリストやマップ、'? ...'）は使えない：キーは単純な文字列"},
    {"yaml.depth", "nested deeper than {n} levels", "入れ子が {n} 段より深い"},
    {"yaml.invalid", "not valid YAML: {what}", "YAML として正しくない：(英語) {what}"},
    {"yaml.utf8", "not valid UTF-8 (byte 0x{byte} at column {col}); save the file as UTF-8",
     "UTF-8 として正しくない（{col} 桁目のバイト 0x{byte}）：ファイルを UTF-8 で保存すること"},
    {"yaml.too_large", "the file has {n} bytes, more than the {max} allowed for a YAML data file",
     "ファイルは {n} バイトで、YAML データファイルに許される {max} バイトを超える"},
    {"file.not_regular", "not a regular file", "通常のファイルではない"},
    {"file.cannot_read", "cannot read the file", "ファイルを読めない"},
    {"file.cannot_open", "cannot open the file", "ファイルを開けない"},
    {"file.read_error", "read error", "読み取りエラー"},
    {"file.larger", "the file is larger than allowed", "ファイルが許される大きさを超える"},
    {"file.replaced",
     "the file is no longer the one checked (a symbolic link or another file was put in its place)",
     "ファイルが確認したときのものではない（シンボリックリンクか別のファイルに置き換えられた）"},
    {"file.what_not_regular", "the {what} file is not a regular file (a directory, device or FIFO)",
     "{what}ファイルは通常のファイルではない（ディレクトリ、デバイスまたは FIFO）"},
    {"file.what_too_large", "the {what} file has {n} bytes, more than the {max} MiB allowed",
     "{what}ファイルは {n} バイトで、許される {max} MiB を超える"},
    // Path refusals (confine.cpp); a motion file of a ground class is named "motion file '…'".
    {"path.empty", "empty file name", "ファイル名が空"},
    {"path.motion_absolute",
     "motion file '{path}': an absolute path is not allowed here; give a path relative to {where}",
     "地震動ファイル '{path}'：ここでは絶対パスは使えない。{where} からの相対パスを与えること"},
    {"path.absolute", "'{path}': an absolute path is not allowed here; give a path relative to {where}",
     "'{path}'：ここでは絶対パスは使えない。{where} からの相対パスを与えること"},
    {"path.motion_leaves_data",
     "motion file '{path}' leaves the directory {dir} (through '..' or a symbolic link); data files may only name "
     "files below their own directory",
     "地震動ファイル '{path}' はディレクトリ {dir} の外にある（'..' またはシンボリックリンクによる）：データファイルが"
     "指せるのは自分のディレクトリの下のファイルだけ"},
    {"path.leaves_data",
     "'{path}' leaves the directory {dir} (through '..' or a symbolic link); data files may only name files below "
     "their own directory",
     "'{path}' はディレクトリ {dir} の外にある（'..' またはシンボリックリンクによる）：データファイルが指せるのは"
     "自分のディレクトリの下のファイルだけ"},
    {"path.leaves_one",
     "'{path}' leaves {where} (through '..' or a symbolic link); only files below that directory may be named here",
     "'{path}' は {where} の外にある（'..' またはシンボリックリンクによる）：ここで指せるのはそのディレクトリの下の"
     "ファイルだけ"},
    {"path.leaves_many",
     "'{path}' leaves {where} (through '..' or a symbolic link); only files below these directories may be named "
     "here",
     "'{path}' は {where} の外にある（'..' またはシンボリックリンクによる）：ここで指せるのはそれらのディレクトリの下の"
     "ファイルだけ"},
    {"path.motion_no_such_file", "motion file '{path}': no such file", "地震動ファイル '{path}'：ファイルがない"},
    {"path.motion_not_regular", "motion file '{path}' is not a regular file (a directory, device or FIFO)",
     "地震動ファイル '{path}' は通常のファイルではない（ディレクトリ、デバイスまたは FIFO）"},
    {"path.not_regular", "'{path}' is not a regular file (a directory, device or FIFO)",
     "'{path}' は通常のファイルではない（ディレクトリ、デバイスまたは FIFO）"},
    {"path.unresolved", "'{path}' cannot be resolved: {reason}", "'{path}' のパスを解決できない：(英語) {reason}"},
    {"path.changed_link", "'{path}' changed while it was checked (a symbolic link was put in its place)",
     "'{path}' が確認中に変わった（シンボリックリンクに置き換えられた）"},
    {"path.changed_dir",
     "'{path}' changed while it was checked (a directory of its path was replaced by a symbolic link leading out of "
     "its directory)",
     "'{path}' が確認中に変わった（パスの途中のディレクトリが、ディレクトリの外へ出るシンボリックリンクに置き換え"
     "られた）"},
    {"path.cannot_open", "'{path}' cannot be opened", "'{path}' を開けない"},
    {"path.opened_elsewhere",
     "'{path}' leaves its directory (the file opened lies elsewhere: a symbolic link was put in the path while it was "
     "checked)",
     "'{path}' はそのディレクトリの外にある（開いたファイルは別の場所にある：確認中にパスにシンボリックリンクが置かれた）"},
    // Plugins (engine.cpp, plugin.cpp, fail_closed.hpp, derive_job.cpp).
    {"plugin.not_loaded",
     "edition '{edition}' needs the provision plugin '{plugin}', which is not loaded (see `runsafe plugins`)",
     "基準の版 '{edition}' には照査プラグイン '{plugin}' が必要だが、読み込まれていない（`runsafe plugins` を参照）"},
    {"plugin.too_old", "edition '{edition}' needs plugin '{plugin}' >= {min}, loaded version is {version}",
     "基準の版 '{edition}' にはプラグイン '{plugin}' のバージョン {min} 以上が必要（読み込まれたのは {version}）"},
    {"plugin.index_mismatch", "index: {index} does not match plugin '{plugin}' which compares {other}",
     "index：{index} はプラグイン '{plugin}' が照査する指標 {other} と一致しない"},
    {"plugin.not_provision", "plugin '{plugin}' is not a provision plugin", "プラグイン '{plugin}' は照査プラグインではない"},
    {"plugin.not_vehicle", "plugin '{plugin}' is not a vehicle plugin", "プラグイン '{plugin}' は車両プラグインではない"},
    {"plugin.limit_unit", "plugin '{plugin}' returned a limit in '{unit}', expected '{expected}'",
     "プラグイン '{plugin}' の返した限界値の単位が '{unit}'（'{expected}' が必要）"},
    {"plugin.no_vehicle", "--vehicle: no vehicle plugin named '{name}' (available: {list})",
     "--vehicle：車両プラグイン '{name}' はない（あるもの：{list}）"},
    {"plugin.unknown_exception", "{what}: unknown exception from plugin code",
     "{what}：プラグインのコードから不明な例外"},
    // The nomogram's notes (nomogram.cpp: what it could not draw).
    {"note.compares", "edition {id} compares {index}, not {other}: not drawn",
     "版 {id} の指標は {index} で {other} ではない：描かない"},
    {"note.unit", "edition {id} gives {index} in {unit}, the axis is in {axis}: not drawn",
     "版 {id} の {index} の単位は {unit}、軸は {axis}：描かない"},
    {"note.skipped", "{id}: the provision gives no limit at {n} grid point(s) inside [{lo}, {hi}] s (not extrapolated)",
     "{id}：照査プラグインが [{lo}, {hi}] s 内の格子点 {n} 点で限界値を与えない（外挿しない）"},
    {"note.no_limit", "{id}: no limit on the grid {lo}–{hi} s", "{id}：格子 {lo}–{hi} s に限界値がない"},
    {"note.no_grounds", "no ground classes: {why}", "地盤種別がない：{why}"},
    {"note.no_motions", "{id} {level}: no design motions in {file} (generate them with: {command})",
     "{id} {level}：{file} に設計地震動がない（生成するコマンド：{command}）"},
    // Why a trace does not reproduce (verify.cpp's root cause; several are joined by "; ").
    {"replay.schema", "the trace schema differs: {recorded} recorded, {now} now",
     "トレースのスキーマが異なる：記録は {recorded}、現在は {now}"},
    {"replay.engine", "runsafe changed: the trace was made with {recorded}, this is {now}",
     "runsafe が変わった：トレースは {recorded} で作成、現在は {now}"},
    {"replay.plugin", "provision plugin changed: recorded {recorded}, now {now}",
     "照査プラグインが変わった：記録は {recorded}、現在は {now}"},
    {"replay.edition", "edition file {file} changed: {what}", "基準の版のファイル {file} が変わった：{what}"},
    {"replay.sha256", "its SHA-256 differs", "SHA-256 が異なる"},
    {"replay.limit_value", "{quantity} at T_eq {teq} s is {now}, the trace recorded {recorded}",
     "T_eq {teq} s での {quantity} は {now}（トレースの記録は {recorded}）"},
    {"replay.file_changed", "{role} file {file} changed (its SHA-256 differs)",
     "{role} のファイル {file} が変わった（SHA-256 が異なる）"},
    {"replay.file_unused", "{role} file {file} is no longer used", "{role} のファイル {file} はもう使われていない"},
    {"replay.error", "the replay gives an error: {message}", "再計算がエラーになる：{message}"},
    {"replay.result", "same data files and plugin, but the result differs: {difference}",
     "データファイルとプラグインは同じだが、結果が異なる：(英語) {difference}"},
    {"replay.trace", "the trace differs from its replay: {difference}",
     "トレースが再計算と異なる：(英語) {difference}"},
    {"replay.none", "the report was made without a replay", "報告書は再計算なしで作成した"},
    // The report's notes on its figure (cli/command_core.hpp).
    {"figure.no_point_replay", "No check point: the recorded verdict was not reproduced by a replay ({why}).",
     "照査点なし：記録された照査結果が再計算で再現されなかった（{why}）。"},
    {"figure.replay_differs", "the replay differs", "再計算の結果が異なる"},
    {"figure.no_point", "No check point: the verdict is {status} ({message}).",
     "照査点なし：照査結果が {status}（{message}）。"},
    {"figure.no_site_curves",
     "No site-record curve: give every record of the set with --motion to draw their response over T_eq.",
     "観測記録の曲線なし：T_eq に対する応答を描くには、組のすべての記録を --motion で与えること。"},
    {"figure.no_site_curve", "No site-record curve: give the record with --motion to draw its response over T_eq.",
     "観測記録の曲線なし：T_eq に対する応答を描くには、記録を --motion で与えること。"},
    {"figure.none", "No figure: {why}", "図なし：{why}"},
    // The commands' own usage errors (cli/, nomogram.cpp).
    {"usage.check_input", "check: give --ground CLASS (e.g. G3) or --motion FILE",
     "check：--ground CLASS（例 G3）または --motion FILE を与えること"},
    {"usage.report_output", "report: give --html FILE and/or --md FILE",
     "report：--html FILE と --md FILE の一方または両方を与えること"},
    {"usage.report_same_file", "report: {a} and {b} name the same file '{file}'; nothing was written",
     "report：{a} と {b} が同じファイル '{file}' を指す。何も書いていない"},
    {"usage.nomogram_output", "nomogram: give --svg FILE and/or --csv FILE",
     "nomogram：--svg FILE と --csv FILE の一方または両方を与えること"},
    {"usage.nomogram_no_edition", "nomogram: no {index} edition to draw (editions: {list})",
     "nomogram：描ける指標 {index} の版がない（版：{list}）"},
    {"usage.nomogram_nothing",
     "nomogram: nothing to draw (no limit on the grid and no ground class with design motions at level {level})",
     "nomogram：描くものがない（格子上に限界値がなく、地震動レベル {level} の設計地震動を持つ地盤種別もない）"},
    {"usage.teq_positive", "T_eq must be > 0, got {teq}", "T_eq は 0 より大きくなければならない（与えられた値 {teq}）"},
    {"usage.builtin_exclusive", "--builtin-plugins and --no-builtin-plugins exclude each other",
     "--builtin-plugins と --no-builtin-plugins は同時に使えない"},
    {"usage.plugin_timeout", "--plugin-timeout: expected a number of seconds >= 0, got \"{text}\"",
     "--plugin-timeout：0 以上の秒数を与えること（与えられた値 \"{text}\"）"},
    {"usage.combine_design",
     "--combine {rule}: only a set of --motion records is combined by a chosen rule; the design motions of a ground "
     "class are combined by the edition's rule",
     "--combine {rule}：指定した規則で組み合わせるのは --motion の記録の組だけ。地盤種別の設計地震動は版の規則で組み合わせる"},
    {"usage.per_motion",
     "{option} is given {count} times for {motions}: give it once (for every motion) or once per --motion, in the "
     "same order",
     "{option} が {count} 回与えられたが、対象は {motions}：1 回（すべての記録に）か、--motion ごとに同じ順で 1 回ずつ"
     "与えること"},
    {"usage.motion_only", "{option} is only given with --motion FILE", "{option} は --motion FILE とともにだけ与える"},
};

}  // namespace

std::span<const MessageEntry> data_file_messages() { return kDataMessages; }

}  // namespace runsafe::detail
