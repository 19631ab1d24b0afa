#pragma once
// Internal helpers shared by the record readers: line cursor over bytes, strict number parsing.
// Not installed; readers report every problem as InputError(file, line, what).
#include <charconv>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "runsafe/error.hpp"
#include "runsafe/motion.hpp"
#include "runsafe/records.hpp"

namespace runsafe::records_detail {

/// Walks the bytes line by line (LF or CRLF), counting 1-based line numbers.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  /// Next line without its terminator; false at the end of the text.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t e = text_.find('\n', pos_);
    const std::size_t end = e == std::string_view::npos ? text_.size() : e;
    line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = e == std::string_view::npos ? text_.size() : e + 1;
    ++line_;
    return true;
  }
  /// Line number of the line last returned by next() (0 before the first).
  std::size_t line() const noexcept { return line_; }
  bool at_end() const noexcept { return pos_ >= text_.size(); }
  /// Bytes after the line last returned (what a declared count can be checked against).
  std::size_t remaining_bytes() const noexcept { return text_.size() - pos_; }
  /// Offset of the first byte after the line last returned (where the next line starts).
  std::size_t offset() const noexcept { return pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_ = 0;
};

inline bool is_blank_char(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank_char(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank_char(s.back())) s.remove_suffix(1);
  return s;
}

inline bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

/// Upper-case ASCII copy (other bytes unchanged).
inline std::string upper(std::string_view s) {
  std::string u(s);
  for (auto& c : u)
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  return u;
}

/// Printable-ASCII copy of `s` for messages and provenance (other bytes as '?'); at most `max` chars.
inline std::string printable(std::string_view s, std::size_t max = 32) {
  std::string o;
  for (char c : s) {
    if (o.size() >= max) {
      o += "...";
      break;
    }
    const auto u = static_cast<unsigned char>(c);
    o += (u >= 0x20 && u < 0x7f) ? c : '?';
  }
  return o;
}

/// Whitespace-separated tokens of a line.
inline std::vector<std::string_view> tokens(std::string_view s) {
  std::vector<std::string_view> t;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_blank_char(s[i])) ++i;
    if (i >= s.size()) break;
    std::size_t j = i;
    while (j < s.size() && !is_blank_char(s[j])) ++j;
    t.push_back(s.substr(i, j - i));
    i = j;
  }
  return t;
}

/// Whether a sign at tok[i] (i > 0) starts a new number of a token holding Fortran-style numbers
/// run together ("-1.2E-03-4.5E-03"): it follows a digit or '.'.
inline bool starts_number(std::string_view tok, std::size_t i) {
  return (tok[i] == '-' || tok[i] == '+') && ((tok[i - 1] >= '0' && tok[i - 1] <= '9') || tok[i - 1] == '.');
}

/// Parses the whole token as a finite double (optional leading '+'); nullopt otherwise.
inline std::optional<double> to_double(std::string_view tok) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  if (tok.empty() || tok.front() == '+') return std::nullopt;
  double v = 0.0;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (r.ec != std::errc() || r.ptr != tok.data() + tok.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// Parses the whole token as an integer that fits in `long long`; nullopt otherwise.
inline std::optional<long long> to_int(std::string_view tok) {
  if (!tok.empty() && tok.front() == '+') tok.remove_prefix(1);
  long long v = 0;
  const auto r = std::from_chars(tok.data(), tok.data() + tok.size(), v);
  if (r.ec != std::errc() || r.ptr != tok.data() + tok.size() || tok.empty()) return std::nullopt;
  return v;
}

/// Like to_double but throws InputError naming the file, line and field.
inline double number_or_throw(std::string_view tok, const std::string& file, std::size_t line,
                              std::string_view field) {
  const auto v = to_double(tok);
  if (!v)
    throw InputError(file, line,
                     fmt::format("{}: expected a finite number, got \"{}\"", field, printable(tok)));
  return *v;
}

/// Reserve hint that never trusts a header count beyond what the bytes could hold.
inline std::size_t safe_reserve(long long declared, std::size_t bytes, std::size_t min_bytes_per_value) {
  if (declared <= 0) return 0;
  const std::size_t cap = bytes / (min_bytes_per_value ? min_bytes_per_value : 1) + 1;
  return std::min(static_cast<std::size_t>(declared), cap);
}

/// Self-describing formats: an explicit --units must agree with the unit the file states.
inline void check_unit(AccelUnit file_unit, const RecordOptions& o, const std::string& file,
                       std::size_t line, std::string_view fmt_name) {
  if (o.unit && *o.unit != file_unit)
    throw InputError(file, line,
                     fmt::format("{}: the file gives values in {}, but the unit {} was requested; "
                                 "omit the unit option for this format",
                                 fmt_name, unit_name(file_unit), unit_name(*o.unit)));
}

// The individual readers (one file each under kernel/src/records/).
Motion parse_peer_at2(std::string_view bytes, const std::string& name, const RecordOptions& o);
Motion parse_knet(std::string_view bytes, const std::string& name, const RecordOptions& o);
Motion parse_jma_csv(std::string_view bytes, const std::string& name, const RecordOptions& o);
Motion parse_cosmos_v2(std::string_view bytes, const std::string& name, const RecordOptions& o);
Motion parse_eqsig_txt(std::string_view bytes, const std::string& name, const RecordOptions& o);

// Content sniffers used by detect_record_format (cheap; look at the first lines only).
bool looks_like_peer_at2(std::string_view bytes);
bool looks_like_knet(std::string_view bytes);
bool looks_like_jma_csv(std::string_view bytes);
bool looks_like_cosmos_v2(std::string_view bytes);
bool looks_like_eqsig_txt(std::string_view bytes);

}  // namespace runsafe::records_detail
