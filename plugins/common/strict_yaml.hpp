#pragma once
// The strict YAML rules of every runsafe data file, header-only so that the kernel (editions,
// ground classes, motion sets) and plugins that read their own data files (vehicles/*.yaml)
// apply the same ones: before a node tree is built, the parser's event stream is checked, so
// - a duplicate key is an error naming both lines (yaml-cpp 0.7 keeps both silently),
// - anchors and aliases are refused (an alias bomb fails on its first anchor, in bounded memory),
// - a complex (non-scalar) key is refused, and only one document is allowed,
// - nesting depth, node count and size are capped (docs/security.md),
// - the text is valid UTF-8 (a leading byte-order mark is skipped).
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>
#include <yaml.h>  // libyaml: the scanner and parser (see LibyamlEvents)

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace runsafe::plugin_common {

/// Largest YAML data file read [bytes].
inline constexpr std::size_t kMaxYamlBytes = 16u << 20;
/// Deepest nesting of maps and sequences.
inline constexpr std::size_t kMaxYamlDepth = 64;
/// Most nodes (scalars, maps, sequences) in one file.
inline constexpr std::size_t kMaxYamlNodes = 1'000'000;

/// A violation: what() is "name:line: what"; the parts are kept for callers that format their own.
class YamlStrictError : public std::invalid_argument {
 public:
  YamlStrictError(std::string name, std::size_t line, std::string what)
      : std::invalid_argument(format(name, line, what)), name_(std::move(name)), line_(line), what_(std::move(what)) {}
  const std::string& name() const noexcept { return name_; }
  std::size_t line() const noexcept { return line_; }
  const std::string& message() const noexcept { return what_; }

 private:
  static std::string format(const std::string& n, std::size_t l, const std::string& w) {
    std::string s = n;
    if (l > 0) s.append(":").append(std::to_string(l));
    return s.append(": ").append(w);
  }
  std::string name_;
  std::size_t line_;
  std::string what_;
};

inline std::size_t yaml_line(const YAML::Mark& m) { return m.line >= 0 ? static_cast<std::size_t>(m.line) + 1 : 0; }

/// Concatenates (a tiny stand-in for fmt, which plugins need not link): "{}" is replaced in order.
template <typename... A>
std::string yaml_cat(std::string_view pattern, const A&... args) {
  std::ostringstream os;
  const std::string parts[] = {[](const auto& a) {
    std::ostringstream s;
    s << a;
    return s.str();
  }(args)...};
  std::size_t k = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] == '{' && i + 1 < pattern.size() && pattern[i + 1] == '}' && k < sizeof...(A)) {
      os << parts[k++];
      ++i;
    } else {
      os << pattern[i];
    }
  }
  return os.str();
}

/// At most 40 characters, bytes outside printable ASCII as \xHH.
inline std::string yaml_excerpt(std::string_view s) {
  static const char* hex = "0123456789ABCDEF";
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i == 40) return o + "...";
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7f) o += static_cast<char>(c);
    else o.append("\\x").append(1, hex[c >> 4]).append(1, hex[c & 15]);
  }
  return o;
}

/// True when the 8 bytes at `p` are all ASCII (below 0x80).
inline bool ascii8(const char* p) noexcept {
  std::uint64_t w;
  std::memcpy(&w, p, 8);
  return (w & 0x8080808080808080ull) == 0;
}

/// Offset of the first byte that is not valid UTF-8 (RFC 3629), or npos.
inline std::size_t first_invalid_utf8(std::string_view s) noexcept {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = b(i);
    if (c < 0x80) {
      ++i;
      while (i + 8 <= s.size() && ascii8(s.data() + i)) i += 8;  // most of a data file: 8 bytes a step
      continue;
    }
    std::size_t n = 0;
    unsigned char lo = 0x80, hi = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) n = 2;
    else if (c == 0xE0) n = 3, lo = 0xA0;
    else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) n = 3;
    else if (c == 0xED) n = 3, hi = 0x9F;  // no UTF-16 surrogates
    else if (c == 0xF0) n = 4, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) n = 4;
    else if (c == 0xF4) n = 4, hi = 0x8F;  // not above U+10FFFF
    else return i;
    if (i + n > s.size() || b(i + 1) < lo || b(i + 1) > hi) return i;
    for (std::size_t k = 2; k < n; ++k)
      if (b(i + k) < 0x80 || b(i + k) > 0xBF) return i;
    i += n;
  }
  return std::string_view::npos;
}

/// Checks a parser event stream; throws YamlStrictError on the first violation.
class StrictChecker : public YAML::EventHandler {
 public:
  explicit StrictChecker(const std::string& name) : name_(name) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) fail(mark, "only one YAML document per file is allowed (found a second '---')");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { node(mark, anchor, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    fail(mark, "aliases (*name) are not allowed in runsafe data files; write the value out");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    node(mark, anchor, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }
  void OnAnchor(const YAML::Mark& mark, const std::string& anchor_name) override {
    fail(mark, yaml_cat("anchors (&{}) are not allowed in runsafe data files; write the value out",
                           yaml_excerpt(anchor_name)));
  }

 private:
  // A map's keys sit in keys_ from `first` on (a stack shared by the open maps, so a map costs no
  // allocation of its own); a linear scan finds a duplicate among a few keys, and a map that
  // grows past kLinearKeys moves its keys into a hash index, so a huge map stays linear in time.
  static constexpr std::size_t kLinearKeys = 24;
  struct Key {
    std::string text;
    std::size_t line;  // of its first occurrence
  };
  struct Frame {
    bool map = false;
    bool expect_key = true;
    std::size_t first = 0;  // its keys in keys_ (unless `index` holds them)
    std::unique_ptr<std::unordered_map<std::string, std::size_t>> index;
  };

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& what) const {
    throw YamlStrictError(name_, yaml_line(mark), what);
  }
  void count(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor)
      fail(mark, "anchors (&name) are not allowed in runsafe data files; write the value out");
    if (++nodes_ > kMaxYamlNodes)
      fail(mark, yaml_cat("more than {} YAML nodes; the file is too large to be a data file", kMaxYamlNodes));
  }
  // A scalar or null (`value` null for a null node).
  void node(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string* value) {
    count(mark, anchor);
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (!f.map) return;
    if (!f.expect_key) {
      f.expect_key = true;
      return;
    }
    const std::string_view key = value ? std::string_view(*value) : std::string_view("~");
    const std::size_t line = yaml_line(mark);
    if (!f.index) {
      for (std::size_t i = f.first; i < keys_.size(); ++i)
        if (keys_[i].text == key) duplicate(mark, key, keys_[i].line);
      if (keys_.size() - f.first < kLinearKeys) {
        keys_.push_back({std::string(key), line});
        f.expect_key = false;
        return;
      }
      f.index = std::make_unique<std::unordered_map<std::string, std::size_t>>();
      for (std::size_t i = f.first; i < keys_.size(); ++i) f.index->emplace(std::move(keys_[i].text), keys_[i].line);
      keys_.resize(f.first);
    }
    const auto [it, fresh] = f.index->emplace(std::string(key), line);
    if (!fresh) duplicate(mark, key, it->second);
    f.expect_key = false;
  }
  [[noreturn]] void duplicate(const YAML::Mark& mark, std::string_view key, std::size_t first_line) const {
    fail(mark, yaml_cat("{}: duplicate key (first at line {}); each key may appear once", yaml_excerpt(key),
                        first_line));
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    count(mark, anchor);
    if (!stack_.empty() && stack_.back().map && stack_.back().expect_key)
      fail(mark, "complex keys (a list or map used as a key, '? ...') are not allowed; keys are plain text");
    if (stack_.size() >= kMaxYamlDepth)
      fail(mark, yaml_cat("nested deeper than {} levels", kMaxYamlDepth));
    Frame f;
    f.map = map;
    f.first = keys_.size();
    stack_.push_back(std::move(f));
  }
  void close() {
    if (!stack_.empty()) {
      keys_.resize(stack_.back().first);  // a map's keys go with it
      stack_.pop_back();
    }
    if (!stack_.empty() && stack_.back().map) stack_.back().expect_key = true;
  }

  const std::string& name_;
  std::vector<Frame> stack_;
  std::vector<Key> keys_;
  std::size_t documents_ = 0, nodes_ = 0;
};


/// Builds the node tree from the same events the checker sees, so a file is scanned once (not
/// once for the checks and again by YAML::Load). The tree is the one YAML::Load builds: the same
/// nodes, scalars, tags, styles and marks (tested against YAML::Load on every shipped file);
/// anchors and aliases never reach it (the checker refuses them first).
class StrictTreeBuilder : public YAML::EventHandler {
 public:
  explicit StrictTreeBuilder(const std::string& name) : checker_(name), memory_(new YAML::detail::memory_holder) {}

  /// The document's root (a null node for an empty text, as YAML::Load gives).
  YAML::Node root() const;

  void OnDocumentStart(const YAML::Mark& mark) override { checker_.OnDocumentStart(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    checker_.OnNull(mark, anchor);
    push(mark).set_null();
    pop();
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override { checker_.OnAlias(mark, anchor); }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    checker_.OnScalar(mark, tag, anchor, value);
    YAML::detail::node& n = push(mark);
    n.set_scalar(value);
    n.set_tag(tag);
    pop();
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value style) override {
    checker_.OnSequenceStart(mark, tag, anchor, style);
    YAML::detail::node& n = push(mark);
    n.set_tag(tag);
    n.set_type(YAML::NodeType::Sequence);
    n.set_style(style);
  }
  void OnSequenceEnd() override {
    checker_.OnSequenceEnd();
    pop();
  }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value style) override {
    checker_.OnMapStart(mark, tag, anchor, style);
    YAML::detail::node& n = push(mark);
    n.set_type(YAML::NodeType::Map);
    n.set_tag(tag);
    n.set_style(style);
    ++map_depth_;
  }
  void OnMapEnd() override {
    checker_.OnMapEnd();
    --map_depth_;
    pop();
  }
  void OnAnchor(const YAML::Mark& mark, const std::string& anchor_name) override {
    checker_.OnAnchor(mark, anchor_name);
  }

 private:
  // yaml-cpp's own NodeBuilder (not installed) does the same: a node is pushed when its event
  // arrives and attached to its parent when it is complete; a map's entry waits for its value.
  YAML::detail::node& push(const YAML::Mark& mark) {
    YAML::detail::node& n = memory_->create_node();
    n.set_mark(mark);
    const bool needs_key = !stack_.empty() && stack_.back()->type() == YAML::NodeType::Map &&
                           keys_.size() < map_depth_;
    stack_.push_back(&n);
    if (needs_key) keys_.emplace_back(&n, false);
    return n;
  }
  void pop() {
    if (stack_.size() == 1) {
      root_ = stack_.front();
      stack_.pop_back();
      return;
    }
    YAML::detail::node& n = *stack_.back();
    stack_.pop_back();
    YAML::detail::node& parent = *stack_.back();
    if (parent.type() == YAML::NodeType::Sequence) {
      parent.push_back(n, memory_);
    } else {
      auto& key = keys_.back();
      if (key.second) {
        parent.insert(*key.first, n, memory_);
        keys_.pop_back();
      } else {
        key.second = true;
      }
    }
  }

  StrictChecker checker_;
  YAML::detail::shared_memory_holder memory_;
  YAML::detail::node* root_ = nullptr;
  std::vector<YAML::detail::node*> stack_;
  std::vector<std::pair<YAML::detail::node*, bool>> keys_;  // a map entry's key; true once its value started
  std::size_t map_depth_ = 0;
};

struct StrictTreeAccess {};

}  // namespace runsafe::plugin_common

// YAML::Node's constructor from a built tree is private; yaml-cpp befriends every as_if<T, S>, so
// this specialisation (for a runsafe-only tag type) is the one place that calls it.
template <>
struct YAML::as_if<runsafe::plugin_common::StrictTreeAccess, void> {
  static YAML::Node wrap(YAML::detail::node& n, YAML::detail::shared_memory_holder memory) {
    return YAML::Node(n, std::move(memory));
  }
};

namespace runsafe::plugin_common {

inline YAML::Node StrictTreeBuilder::root() const {
  if (!root_) return YAML::Node();
  return YAML::as_if<StrictTreeAccess, void>::wrap(*root_, memory_);
}

/// Drives a yaml-cpp event handler from libyaml's parser: the events, tags, null rules and marks
/// (byte offsets, 0-based line and byte column) that yaml-cpp's own parser gives, so the tree
/// is the one YAML::Load builds. libyaml scans about 5x faster than yaml-cpp's scanner; that
/// was a quarter of a cold `runsafe check` (issue 13). Throws YamlStrictError for invalid YAML.
class LibyamlEvents {
 public:
  LibyamlEvents(std::string_view text, const std::string& name) : text_(text), name_(name) {
    if (!yaml_parser_initialize(&parser_)) throw YamlStrictError(name_, 0, "out of memory for the YAML parser");
    yaml_parser_set_input_string(&parser_, reinterpret_cast<const unsigned char*>(text_.data()), text_.size());
    yaml_parser_set_encoding(&parser_, YAML_UTF8_ENCODING);
  }
  LibyamlEvents(const LibyamlEvents&) = delete;
  LibyamlEvents& operator=(const LibyamlEvents&) = delete;
  ~LibyamlEvents() { yaml_parser_delete(&parser_); }

  void run(YAML::EventHandler& h) {
    bool pending_null = false;  // an empty node, placed where yaml-cpp places it (see below)
    for (;;) {
      Event e(parser_);
      if (!e.ok) fail_parse();
      const yaml_event_t& ev = e.ev;
      const YAML::Mark mark = to_mark(ev.start_mark);
      // yaml-cpp marks an empty node (`key:` and nothing) at the token after it; libyaml at the
      // end of the ':'. The next event starts at that token.
      if (pending_null) {
        h.OnNull(mark, YAML::NullAnchor);
        pending_null = false;
      }
      switch (ev.type) {
        case YAML_STREAM_START_EVENT: break;
        case YAML_STREAM_END_EVENT: return;
        case YAML_DOCUMENT_START_EVENT: h.OnDocumentStart(mark); break;
        case YAML_DOCUMENT_END_EVENT: h.OnDocumentEnd(); break;
        case YAML_ALIAS_EVENT: h.OnAlias(mark, YAML::NullAnchor); break;
        case YAML_SCALAR_EVENT: {
          const auto& sc = ev.data.scalar;
          anchor(h, mark, sc.anchor);
          const bool plain = sc.style == YAML_PLAIN_SCALAR_STYLE;
          // yaml-cpp's non-specific tags: "?" for a plain node, "!" for a quoted or block scalar
          // (kept as strings here, not built per scalar).
          static const std::string plain_tag("?"), other_tag("!");
          const std::string own_tag = sc.tag ? reinterpret_cast<const char*>(sc.tag) : std::string();
          const std::string& tag = sc.tag ? own_tag : plain ? plain_tag : other_tag;
          const std::string_view v(reinterpret_cast<const char*>(sc.value), sc.length);
          // yaml-cpp: an untagged plain null (~, null, Null, NULL or nothing) is a null node; an
          // empty node with a tag is an empty scalar.
          if (plain && !sc.tag && !sc.anchor && v.empty())
            pending_null = true;
          else if (plain && tag == "?" && (v.empty() || v == "~" || v == "null" || v == "Null" || v == "NULL"))
            h.OnNull(mark, YAML::NullAnchor);
          else
            h.OnScalar(mark, tag, YAML::NullAnchor, std::string(v));
          break;
        }
        case YAML_SEQUENCE_START_EVENT: {
          const auto& sq = ev.data.sequence_start;
          anchor(h, mark, sq.anchor);
          h.OnSequenceStart(mark, sq.tag ? reinterpret_cast<const char*>(sq.tag) : "?", YAML::NullAnchor,
                            sq.style == YAML_FLOW_SEQUENCE_STYLE ? YAML::EmitterStyle::Flow : YAML::EmitterStyle::Block);
          break;
        }
        case YAML_SEQUENCE_END_EVENT: h.OnSequenceEnd(); break;
        case YAML_MAPPING_START_EVENT: {
          const auto& mp = ev.data.mapping_start;
          anchor(h, mark, mp.anchor);
          h.OnMapStart(mark, mp.tag ? reinterpret_cast<const char*>(mp.tag) : "?", YAML::NullAnchor,
                       mp.style == YAML_FLOW_MAPPING_STYLE ? YAML::EmitterStyle::Flow : YAML::EmitterStyle::Block);
          break;
        }
        case YAML_MAPPING_END_EVENT: h.OnMapEnd(); break;
        case YAML_NO_EVENT: return;
      }
    }
  }

 private:
  struct Event {
    explicit Event(yaml_parser_t& p) : ok(yaml_parser_parse(&p, &ev) != 0) {}
    Event(const Event&) = delete;
    Event& operator=(const Event&) = delete;
    ~Event() {
      if (ok) yaml_event_delete(&ev);
    }
    yaml_event_t ev{};
    bool ok;
  };

  static void anchor(YAML::EventHandler& h, const YAML::Mark& mark, const yaml_char_t* a) {
    if (a) h.OnAnchor(mark, reinterpret_cast<const char*>(a));
  }

  // libyaml counts characters, yaml-cpp bytes: walk the (valid UTF-8) text to the mark's
  // character, keeping the start of its line. Marks arrive in order, so the walk is linear in the
  // text (a mark behind the walk restarts it; libyaml gives none).
  YAML::Mark to_mark(const yaml_mark_t& m) {
    if (m.index < chars_) chars_ = bytes_ = line_start_ = 0;
    while (chars_ < m.index && bytes_ < text_.size()) {
      // Eight ASCII characters at a step (one byte each); a line starts after the last '\n'.
      if (std::endian::native == std::endian::little && m.index - chars_ >= 8 && bytes_ + 8 <= text_.size() &&
          ascii8(text_.data() + bytes_)) {
        std::uint64_t w;
        std::memcpy(&w, text_.data() + bytes_, 8);
        const std::uint64_t v = w ^ 0x0A0A0A0A0A0A0A0Aull;  // a zero byte where a '\n' was
        // The high bit of each byte of `nl` is set exactly where v's byte is zero (no carry
        // crosses a byte: (v & 0x7F) + 0x7F <= 0xFE).
        const std::uint64_t lo7 = 0x7F7F7F7F7F7F7F7Full;
        const std::uint64_t nl = ~(((v & lo7) + lo7) | v | lo7);
        if (nl) line_start_ = bytes_ + static_cast<std::size_t>((63 - std::countl_zero(nl)) / 8) + 1;
        bytes_ += 8;
        chars_ += 8;
        continue;
      }
      const auto c = static_cast<unsigned char>(text_[bytes_]);
      bytes_ += c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
      ++chars_;
      if (c == '\n') line_start_ = bytes_;
    }
    YAML::Mark out;
    out.pos = static_cast<int>(bytes_);
    out.line = static_cast<int>(m.line);
    out.column = static_cast<int>(bytes_ - line_start_);
    return out;
  }

  [[noreturn]] void fail_parse() {
    const yaml_mark_t& m = parser_.problem ? parser_.problem_mark : parser_.mark;
    std::string what = parser_.problem ? parser_.problem : "parse error";
    // libyaml's context names the construct and where it began, e.g. "(while parsing a flow
    // mapping that starts at line 16)": the place to look when a bracket was not closed.
    if (parser_.context)
      what += yaml_cat(" ({} that starts at line {})", parser_.context, parser_.context_mark.line + 1);
    throw YamlStrictError(name_, m.line + 1, "not valid YAML: " + what);
  }

  std::string_view text_;
  const std::string& name_;
  yaml_parser_t parser_{};
  std::size_t chars_ = 0, bytes_ = 0, line_start_ = 0;
};

/// The text a strict parse reads: at most kMaxYamlBytes, valid UTF-8, without a leading
/// byte-order mark. Throws YamlStrictError.
inline std::string_view checked_yaml_text(std::string_view text, const std::string& name) {
  if (text.size() > kMaxYamlBytes)
    throw YamlStrictError(name, 0, yaml_cat("the file has {} bytes, more than the {} allowed for a YAML data file",
                                            text.size(), kMaxYamlBytes));
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const std::size_t bad = first_invalid_utf8(text);
  if (bad != std::string_view::npos) {
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i < bad; ++i) {
      if (text[i] == '\n') ++line, col = 1;
      else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++col;
    }
    throw YamlStrictError(name, line, yaml_cat("not valid UTF-8 (byte 0x{} at column {}); save the file as UTF-8",
                                               yaml_excerpt(text.substr(bad, 1)).substr(2), col));
  }
  return text;
}

/// Parses YAML text strictly; `name` stands for the file in messages. Throws YamlStrictError.
/// The text is scanned once: the checks run on the events the tree is built from.
inline YAML::Node parse_strict_yaml(std::string_view text, const std::string& name) {
  text = checked_yaml_text(text, name);
  StrictTreeBuilder builder(name);
  LibyamlEvents(text, name).run(builder);
  return builder.root();
}

}  // namespace runsafe::plugin_common
