#pragma once
/// \file text.hpp  Text checks shared by every reader: UTF-8 validation, a leading byte-order
/// mark, and short printable excerpts of file content for error messages (a message must never
/// copy a file's bytes verbatim: the file may be /etc/passwd, or hold terminal escapes).
#include <cstddef>
#include <string>
#include <string_view>

namespace runsafe {

/// Offset of the first byte that is not part of a valid UTF-8 sequence (overlong forms,
/// surrogates and code points above U+10FFFF are invalid), or std::string_view::npos.
std::size_t first_invalid_utf8(std::string_view text) noexcept;

/// `text` without a leading UTF-8 byte-order mark (EF BB BF).
std::string_view strip_utf8_bom(std::string_view text) noexcept;

/// At most `max_chars` characters of `text`, with every byte outside printable ASCII written
/// as \xHH (and "…" when cut). For error messages.
std::string printable_excerpt(std::string_view text, std::size_t max_chars = 32);

/// `text` if it is valid UTF-8, else the same with every invalid byte written as \xHH (file names
/// that are not UTF-8 are carried this way into traces and outputs).
std::string utf8_or_escaped(std::string_view text);

/// Throws InputError(`file`, line, "not valid UTF-8 (byte 0xHH at column C); save the file as
/// UTF-8") when `text` is not valid UTF-8; `first_line` is the line number of text[0].
void require_utf8(std::string_view text, const std::string& file, std::size_t first_line = 1);

}  // namespace runsafe
