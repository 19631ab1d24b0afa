// The message catalogue's rows for texts runsafe quotes from outside itself (see runsafe/messages.hpp
// and message_catalogue.hpp): libyaml's syntax errors (the strict YAML loader quotes its `problem`
// and `context`), yaml-cpp's node errors (a loader's catch of YAML::Exception quotes its `msg`), the
// C library's strerror texts of the errno values a user meets on files and the output writer's
// refusals (output_file.cpp).
//
// The English templates are the outside texts byte for byte: libyaml 0.2.5's (test_report checks
// each occurs in the libyaml library itself), yaml-cpp 0.7's exceptions.h ErrorMsg strings, glibc's
// strerror (test_report compares each row with std::strerror). A template argument written {~name}
// in a Japanese text is itself translated; an outside text the catalogue does not know is kept in
// English, marked "(英語)".
#include "message_catalogue.hpp"

namespace runsafe::detail {

namespace {

constexpr MessageEntry kSystemMessages[] = {
    // libyaml's problem without its context (with it: yaml.invalid_context, messages_data.cpp).
    {"yaml.parse_error", "parse error", "構文エラー"},
    // libyaml 0.2.5: the scanner's, parser's and reader's problems (scanner.c, parser.c, reader.c).
    {"yaml.p.token_start", "found character that cannot start any token", "どのトークンも始められない文字がある"},
    {"yaml.p.mapping_values", "mapping values are not allowed in this context",
     "この位置ではマップの値（': ' の後）は書けない"},
    {"yaml.p.mapping_keys", "mapping keys are not allowed in this context", "この位置ではマップのキーは書けない"},
    {"yaml.p.block_entries", "block sequence entries are not allowed in this context",
     "この位置ではブロック形式のリストの項目（'- '）は書けない"},
    {"yaml.p.expected_key", "did not find expected key", "あるべきキーがない"},
    {"yaml.p.expected_node", "did not find expected node content", "あるべきノードの内容がない"},
    {"yaml.p.expected_seq_end", "did not find expected ',' or ']'", "あるべき ',' または ']' がない"},
    {"yaml.p.expected_map_end", "did not find expected ',' or '}'", "あるべき ',' または '}' がない"},
    {"yaml.p.expected_colon", "could not find expected ':'", "あるべき ':' がない"},
    {"yaml.p.expected_dash", "did not find expected '-' indicator", "あるべき '-' がない"},
    {"yaml.p.expected_document", "did not find expected <document start>", "あるべき文書の始まり（'---'）がない"},
    {"yaml.p.expected_stream", "did not find expected <stream-start>", "あるべきストリームの始まりがない"},
    {"yaml.p.end_of_stream", "found unexpected end of stream", "予期しないところでファイルが終わる"},
    {"yaml.p.unexpected_colon", "found unexpected ':'", "予期しない ':' がある"},
    {"yaml.p.document_indicator", "found unexpected document indicator",
     "予期しない文書の区切り（'---' または '...'）がある"},
    {"yaml.p.tab_indentation", "found a tab character that violates indentation", "字下げに反するタブ文字がある"},
    {"yaml.p.tab_space", "found a tab character where an indentation space is expected",
     "字下げの空白があるべき位置にタブ文字がある"},
    {"yaml.p.comment_break", "did not find expected comment or line break", "あるべきコメントまたは改行がない"},
    {"yaml.p.whitespace_break", "did not find expected whitespace or line break", "あるべき空白または改行がない"},
    {"yaml.p.whitespace", "did not find expected whitespace", "あるべき空白がない"},
    {"yaml.p.alphanumeric", "did not find expected alphabetic or numeric character", "あるべき英数字がない"},
    {"yaml.p.non_alphabetical", "found unexpected non-alphabetical character", "予期しない英字以外の文字がある"},
    {"yaml.p.escape", "found unknown escape character", "不明なエスケープ文字がある"},
    {"yaml.p.unicode_escape", "found invalid Unicode character escape code",
     "Unicode 文字のエスケープコードが正しくない"},
    {"yaml.p.hex", "did not find expected hexdecimal number", "あるべき 16 進数がない"},
    {"yaml.p.indentation_zero", "found an indentation indicator equal to 0", "字下げの指示子が 0"},
    {"yaml.p.leading_octet", "found an incorrect leading UTF-8 octet", "UTF-8 の先頭のオクテットが正しくない"},
    {"yaml.p.trailing_octet", "found an incorrect trailing UTF-8 octet", "UTF-8 の後続のオクテットが正しくない"},
    {"yaml.p.uri_octet", "did not find URI escaped octet", "URI のエスケープしたオクテットがない"},
    {"yaml.p.tag_uri", "did not find expected tag URI", "あるべきタグの URI がない"},
    {"yaml.p.bang", "did not find expected '!'", "あるべき '!' がない"},
    {"yaml.p.gt", "did not find the expected '>'", "あるべき '>' がない"},
    {"yaml.p.undefined_tag", "found undefined tag handle", "定義されていないタグハンドルがある"},
    {"yaml.p.directive_name", "could not find expected directive name", "あるべきディレクティブ名がない"},
    {"yaml.p.unknown_directive", "found unknown directive name", "不明なディレクティブ名がある"},
    {"yaml.p.version_digit", "did not find expected digit or '.' character", "あるべき数字または '.' がない"},
    {"yaml.p.version_long", "found extremely long version number", "バージョン番号が長すぎる"},
    {"yaml.p.version_number", "did not find expected version number", "あるべきバージョン番号がない"},
    {"yaml.p.duplicate_yaml", "found duplicate %YAML directive", "%YAML ディレクティブが重複している"},
    {"yaml.p.incompatible", "found incompatible YAML document", "互換性のない YAML 文書"},
    {"yaml.p.duplicate_tag", "found duplicate %TAG directive", "%TAG ディレクティブが重複している"},
    {"yaml.p.duplicate_tag_parser", "duplicate %TAG directive", "%TAG ディレクティブが重複している"},
    {"yaml.p.control", "control characters are not allowed", "制御文字は使えない"},
    {"yaml.p.invalid_leading", "invalid leading UTF-8 octet", "UTF-8 の先頭のオクテットが正しくない"},
    {"yaml.p.invalid_trailing", "invalid trailing UTF-8 octet", "UTF-8 の後続のオクテットが正しくない"},
    {"yaml.p.incomplete_utf8", "incomplete UTF-8 octet sequence", "UTF-8 のオクテット列が途中で終わる"},
    {"yaml.p.utf8_length", "invalid length of a UTF-8 sequence", "UTF-8 の列の長さが正しくない"},
    {"yaml.p.invalid_unicode", "invalid Unicode character", "正しくない Unicode 文字"},
    {"yaml.p.too_long", "input is too long", "入力が長すぎる"},
    {"yaml.p.input_error", "input error", "入力エラー"},
    // libyaml's contexts: what it was reading when the problem was found.
    {"yaml.c.block_mapping", "while parsing a block mapping", "ブロック形式のマップの解析中"},
    {"yaml.c.block_collection", "while parsing a block collection", "ブロック形式のコレクションの解析中"},
    {"yaml.c.block_node", "while parsing a block node", "ブロック形式のノードの解析中"},
    {"yaml.c.flow_mapping", "while parsing a flow mapping", "フロー形式のマップ（｛…｝）の解析中"},
    {"yaml.c.flow_sequence", "while parsing a flow sequence", "フロー形式のリスト（［…］）の解析中"},
    {"yaml.c.flow_node", "while parsing a flow node", "フロー形式のノードの解析中"},
    {"yaml.c.node", "while parsing a node", "ノードの解析中"},
    {"yaml.c.tag_parsing", "while parsing a tag", "タグの解析中"},
    {"yaml.c.tag_directive_parsing", "while parsing a tag directive", "タグディレクティブの解析中"},
    {"yaml.c.simple_key", "while scanning a simple key", "単純なキーの読み取り中"},
    {"yaml.c.plain_scalar", "while scanning a plain scalar", "引用符のない値の読み取り中"},
    {"yaml.c.quoted_scalar", "while scanning a quoted scalar", "引用符で囲んだ値の読み取り中"},
    {"yaml.c.block_scalar", "while scanning a block scalar", "ブロック形式の値の読み取り中"},
    {"yaml.c.anchor", "while scanning an anchor", "アンカーの読み取り中"},
    {"yaml.c.alias", "while scanning an alias", "エイリアスの読み取り中"},
    {"yaml.c.tag", "while scanning a tag", "タグの読み取り中"},
    {"yaml.c.directive", "while scanning a directive", "ディレクティブの読み取り中"},
    {"yaml.c.yaml_directive", "while scanning a %YAML directive", "%YAML ディレクティブの読み取り中"},
    {"yaml.c.tag_directive", "while scanning a %TAG directive", "%TAG ディレクティブの読み取り中"},
    {"yaml.c.next_token", "while scanning for the next token", "次のトークンの読み取り中"},
    // yaml-cpp 0.7's node errors (exceptions.h ErrorMsg), quoted by the loaders' catch of YAML::Exception.
    {"yamlcpp.bad_conversion", "bad conversion", "値を求める型に変換できない"},
    {"yamlcpp.invalid_node",
     "invalid node; this may result from using a map iterator as a sequence iterator, or vice-versa",
     "ノードが正しくない（マップとリストの取り違えによる可能性がある）"},
    {"yamlcpp.invalid_scalar", "invalid scalar", "スカラー値が正しくない"},
    {"yamlcpp.key_not_found_key", "key not found: {key}", "キー {key} がない"},
    {"yamlcpp.key_not_found", "key not found", "キーがない"},
    {"yamlcpp.bad_dereference", "bad dereference", "参照できないノード"},
    {"yamlcpp.bad_subscript_key", "operator[] call on a scalar (key: \"{key}\")",
     "スカラー値のキー \"{key}\" を求めた（マップが必要）"},
    {"yamlcpp.bad_subscript", "operator[] call on a scalar", "スカラー値の項目を求めた（マップが必要）"},
    {"yamlcpp.bad_pushback", "appending to a non-sequence", "リストでないノードに項目を加えた"},
    {"yamlcpp.bad_insert", "inserting in a non-convertible-to-map", "マップにできないノードに項目を加えた"},
    {"yamlcpp.bad_file_named", "bad file: {file}", "ファイル {file} を読めない"},
    {"yamlcpp.bad_file", "bad file", "ファイルを読めない"},
    // glibc's strerror of the errno values met on files (the id names the errno).
    {"errno.ENOENT", "No such file or directory", "ファイルまたはディレクトリがない"},
    {"errno.EACCES", "Permission denied", "アクセスが許可されていない"},
    {"errno.EPERM", "Operation not permitted", "操作が許可されていない"},
    {"errno.EISDIR", "Is a directory", "ディレクトリである"},
    {"errno.ENOTDIR", "Not a directory", "ディレクトリではない"},
    {"errno.ELOOP", "Too many levels of symbolic links", "シンボリックリンクの段数が多すぎる"},
    {"errno.ENAMETOOLONG", "File name too long", "ファイル名が長すぎる"},
    {"errno.ENOSPC", "No space left on device", "デバイスに空き容量がない"},
    {"errno.EDQUOT", "Disk quota exceeded", "ディスクの割り当て量を超えた"},
    {"errno.EROFS", "Read-only file system", "読み取り専用のファイルシステム"},
    {"errno.EMFILE", "Too many open files", "開いているファイルが多すぎる"},
    {"errno.ENFILE", "Too many open files in system", "システムで開いているファイルが多すぎる"},
    {"errno.EEXIST", "File exists", "ファイルがすでにある"},
    {"errno.EXDEV", "Invalid cross-device link", "デバイスをまたぐリンクはできない"},
    {"errno.EBUSY", "Device or resource busy", "デバイスまたはリソースが使用中"},
    {"errno.ETXTBSY", "Text file busy", "実行中のファイル"},
    {"errno.EIO", "Input/output error", "入出力エラー"},
    {"errno.EFBIG", "File too large", "ファイルが大きすぎる"},
    {"errno.ENOMEM", "Cannot allocate memory", "メモリを確保できない"},
    {"errno.EINVAL", "Invalid argument", "引数が正しくない"},
    {"errno.EAGAIN", "Resource temporarily unavailable", "リソースが一時的に使えない"},
    {"errno.ENXIO", "No such device or address", "デバイスまたはアドレスがない"},
    // The output writer's refusals (output_file.cpp): "cannot write 'FILE': <why>".
    {"output.cannot_write", "cannot write '{file}': {why}", "'{file}' に書き込めない：{~why}"},
    {"output.empty_name", "empty file name", "ファイル名が空"},
    {"output.symlink",
     "it is a symbolic link; refusing to replace it (write to the file it points to, or set "
     "RUNSAFE_ALLOW_SPECIAL_OUTPUT=1 to follow it)",
     "シンボリックリンクなので置き換えない（リンク先のファイルに書くか、RUNSAFE_ALLOW_SPECIAL_OUTPUT=1 を設定してリンクを"
     "たどる）"},
    {"output.resolve_link", "cannot resolve the symbolic link: {why}", "シンボリックリンクを解決できない：{~why}"},
    {"output.directory", "it is a directory", "ディレクトリである"},
    {"output.special",
     "it is a {kind}; refusing to replace it (use '-' for standard output, or set RUNSAFE_ALLOW_SPECIAL_OUTPUT=1 to "
     "write into it)",
     "{kind}なので置き換えない（標準出力には '-' を使うか、そこへ書くなら RUNSAFE_ALLOW_SPECIAL_OUTPUT=1 を設定する）"},
    {"output.not_regular", "it is not a regular file", "通常のファイルではない"},
    {"output.read_only", "the file is read-only; refusing to replace it", "読み取り専用のファイルなので置き換えない"},
    {"output.input", "it is also an input of this run; refusing to overwrite an input",
     "この実行の入力でもある：入力は上書きしない"},
    {"output.other_output", "it is already another output of this run", "この実行の別の出力でもある"},
    {"output.data_file",
     "it would be a data file of the directory of {what} this run reads ('{dir}'): later runs would read the output "
     "as data; refusing to write it there",
     "この実行が読む{what}のディレクトリ（'{dir}'）のデータファイルになる：後の実行が出力をデータとして読むので、"
     "そこには書かない"},
    {"output.lock_create", "cannot create its lock file '{lock}': {why}", "ロックファイル '{lock}' を作れない：{~why}"},
    {"output.locked",
     "another runsafe process is writing it now (lock '{lock}'); run one at a time or choose another output",
     "別の runsafe のプロセスが書いている（ロック '{lock}'）：1 つずつ実行するか、別の出力を選ぶこと"},
    {"output.lock", "cannot lock '{lock}': {why}", "'{lock}' をロックできない：{~why}"},
    {"output.lock_changing", "its lock file keeps changing; another process is writing it",
     "ロックファイルが変わり続ける：別のプロセスが書いている"},
    {"output.temporary", "cannot create a temporary file in '{dir}': {why}",
     "'{dir}' に一時ファイルを作れない：{~why}"},
    {"output.no_longer_regular", "it is no longer a regular file; refusing to replace it",
     "もう通常のファイルではないので置き換えない"},
};

}  // namespace

std::span<const MessageEntry> system_messages() { return kSystemMessages; }

}  // namespace runsafe::detail
