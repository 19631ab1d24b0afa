#pragma once
// A light, read-only YAML tree for the data files of a cold check (editions, defaults, ground
// classes and their index), built from the strict loader's events (strict_yaml.hpp): the same
// checks, nodes, scalars, tags and marks as the YAML::Node tree, in two vectors instead of
// yaml-cpp's seven allocations a node (issue 24 item 4).
//
// StrictNode answers the part of YAML::Node's const interface the readers use, with yaml-cpp
// 0.7's behaviour, exceptions included, so a reader reads the same values and gives the same
// messages on either tree (tests/unit/safety/strict_tree.cpp compares them on the shipped files
// and on mutated texts):
// - a missing key gives a "zombie": false as a condition, and Type(), Mark(), Scalar(), Tag(),
//   size(), as<>() and operator[] on it throw YAML::InvalidNode naming the first missing key;
// - operator[] on a scalar throws YAML::BadSubscript; on a null or a sequence (with a key that is
//   not an index) it gives a zombie; a null key never matches a text key;
// - as<std::string>() of a null is "null", of a map or sequence YAML::TypedBadConversion.
// There is no non-const access: a reader cannot add nodes by looking them up.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "strict_yaml.hpp"

namespace runsafe::plugin_common {

namespace tree_detail {
struct Node {
  YAML::NodeType::value type = YAML::NodeType::Null;
  YAML::Mark mark;
  std::uint32_t tag = 0;    // into Data::tags (0: "", 1: "?", 2: "!")
  std::uint32_t first = 0;  // children in Data::kids (a map's: key, value, key, value, ...)
  std::uint32_t count = 0;
  std::string scalar;
};
struct Data {
  std::vector<Node> nodes;
  std::vector<std::uint32_t> kids;
  std::vector<std::string> tags{"", "?", "!"};
};
}  // namespace tree_detail

class StrictEntry;
class StrictIterator;

/// A node of the light tree, or a missing one (see above). Cheap to copy: it shares the tree.
class StrictNode {
 public:
  /// A null node of no tree (as YAML::Node(): defined, type Null, no mark).
  StrictNode() = default;

  YAML::NodeType::value Type() const {
    valid();
    return n_ ? n_->type : YAML::NodeType::Null;
  }
  bool IsDefined() const { return valid_; }
  bool IsNull() const { return Type() == YAML::NodeType::Null; }
  bool IsScalar() const { return Type() == YAML::NodeType::Scalar; }
  bool IsSequence() const { return Type() == YAML::NodeType::Sequence; }
  bool IsMap() const { return Type() == YAML::NodeType::Map; }
  explicit operator bool() const { return IsDefined(); }
  bool operator!() const { return !IsDefined(); }

  const std::string& Scalar() const {
    valid();
    static const std::string none;
    return n_ ? n_->scalar : none;
  }
  const std::string& Tag() const {
    valid();
    return n_ ? data_->tags[n_->tag] : data_none().tags[0];
  }
  YAML::Mark Mark() const {
    valid();
    return n_ ? n_->mark : YAML::Mark::null_mark();
  }
  std::size_t size() const {
    valid();
    if (!n_) return 0;
    if (n_->type == YAML::NodeType::Map) return n_->count / 2;
    return n_->type == YAML::NodeType::Sequence ? n_->count : 0;
  }
  /// Only text: what the readers convert (numbers they parse themselves).
  template <typename T>
  T as() const {
    static_assert(std::is_same_v<T, std::string>, "StrictNode converts to std::string only");
    valid();
    const YAML::NodeType::value t = Type();
    if (t == YAML::NodeType::Null) return "null";
    if (t != YAML::NodeType::Scalar) throw YAML::TypedBadConversion<std::string>(Mark());
    return Scalar();
  }

  template <typename Key>
  StrictNode operator[](const Key& key) const {
    valid();
    if (!n_) return zombie(key);
    switch (n_->type) {
      case YAML::NodeType::Scalar: throw YAML::BadSubscript(n_->mark, key);
      case YAML::NodeType::Sequence:
        if constexpr (std::is_integral_v<Key> && !std::is_same_v<Key, bool>) {
          bool in = true;
          if constexpr (std::is_signed_v<Key>) in = key >= 0;
          if (in && static_cast<std::uint64_t>(key) < n_->count)
            return child(n_->first + static_cast<std::uint32_t>(key));
        }
        return zombie(key);
      case YAML::NodeType::Map: break;
      default: return zombie(key);
    }
    for (std::uint32_t i = 0; i < n_->count; i += 2) {
      const tree_detail::Node& k = data_->nodes[data_->kids[n_->first + i]];
      if (key_equals(k, key)) return child(n_->first + i + 1);
    }
    return zombie(key);
  }

  StrictIterator begin() const;
  StrictIterator end() const;

 private:
  friend class StrictTreeEvents;
  friend class StrictEntry;
  friend class StrictIterator;
  static const tree_detail::Data& data_none() {
    static const tree_detail::Data d;
    return d;
  }
  StrictNode(std::shared_ptr<const tree_detail::Data> d, std::uint32_t i)
      : data_(std::move(d)), n_(&data_->nodes[i]) {}
  void valid() const {
    if (!valid_) throw YAML::InvalidNode(key_ ? *key_ : std::string());
  }
  StrictNode child(std::uint32_t kid) const { return StrictNode(data_, data_->kids[kid]); }
  template <typename Key>
  static StrictNode zombie(const Key& key) {
    StrictNode z;
    z.valid_ = false;
    z.key_ = std::make_shared<const std::string>(YAML::key_to_string(key));
    return z;
  }
  static StrictNode zombie_empty() {
    StrictNode z;
    z.valid_ = false;
    return z;
  }
  // yaml-cpp's node::equals: the key converted to the lookup's type (a null key is no text).
  template <typename Key>
  static bool key_equals(const tree_detail::Node& k, const Key& key) {
    if (k.type != YAML::NodeType::Scalar) return false;
    if constexpr (std::is_convertible_v<const Key&, std::string_view>) {
      return std::string_view(k.scalar) == std::string_view(key);
    } else {
      Key v{};
      return YAML::convert<Key>::decode(YAML::Node(k.scalar), v) && v == key;
    }
  }

  std::shared_ptr<const tree_detail::Data> data_;
  const tree_detail::Node* n_ = nullptr;
  bool valid_ = true;
  // A zombie's first missing key (none for a node, so copying a node copies no text).
  std::shared_ptr<const std::string> key_;
};

/// What iterating gives, as yaml-cpp's iterator_value: a sequence's element (first and second
/// missing), or a map's entry as first and second (the node itself missing).
class StrictEntry : public StrictNode {
 public:
  StrictEntry(StrictNode self, StrictNode k, StrictNode v)
      : StrictNode(std::move(self)), first(std::move(k)), second(std::move(v)) {}
  StrictNode first, second;
};

/// Iterates a map's entries or a sequence's elements (nothing for other nodes).
class StrictIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = StrictEntry;
  using difference_type = std::ptrdiff_t;
  using pointer = const StrictEntry*;
  using reference = const StrictEntry&;
  StrictIterator() = default;
  reference operator*() const;
  pointer operator->() const { return &**this; }
  StrictIterator& operator++() {
    pos_ += map_ ? 2 : 1;
    return *this;
  }
  bool operator==(const StrictIterator& o) const { return pos_ == o.pos_; }
  bool operator!=(const StrictIterator& o) const { return pos_ != o.pos_; }

 private:
  friend class StrictNode;
  std::shared_ptr<const tree_detail::Data> data_;
  const tree_detail::Node* n_ = nullptr;
  std::uint32_t pos_ = 0;
  bool map_ = false;
  mutable std::optional<StrictEntry> cur_;  // what * gives (one entry at a time, as yaml-cpp's proxy)
};

inline StrictIterator::reference StrictIterator::operator*() const {
  const std::uint32_t at = n_->first + pos_;
  const auto node = [&](std::uint32_t kid) { return StrictNode(data_, data_->kids[kid]); };
  if (map_)
    cur_.emplace(StrictNode::zombie_empty(), node(at), node(at + 1));
  else
    cur_.emplace(node(at), StrictNode::zombie_empty(), StrictNode::zombie_empty());
  return *cur_;
}

inline StrictIterator StrictNode::begin() const {
  StrictIterator it;
  if (valid_ && n_) {
    it.data_ = data_;
    it.n_ = n_;
    it.map_ = n_->type == YAML::NodeType::Map;
  }
  return it;
}

inline StrictIterator StrictNode::end() const {
  StrictIterator it = begin();
  if (valid_ && n_ && (n_->type == YAML::NodeType::Map || n_->type == YAML::NodeType::Sequence))
    it.pos_ = n_->count;
  return it;
}

/// Builds the light tree from the strict loader's events (the checker sees them first).
class StrictTreeEvents : public YAML::EventHandler {
 public:
  explicit StrictTreeEvents(const std::string& name) : checker_(name), data_(std::make_shared<tree_detail::Data>()) {}

  StrictNode root() const {
    if (data_->nodes.empty()) return StrictNode();
    return StrictNode(data_, 0);
  }

  void OnDocumentStart(const YAML::Mark& mark) override { checker_.OnDocumentStart(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    checker_.OnNull(mark, anchor);
    add(mark, YAML::NodeType::Null, 0);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override { checker_.OnAlias(mark, anchor); }
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    checker_.OnScalar(mark, tag, anchor, value);
    add(mark, YAML::NodeType::Scalar, tag_index(tag)).scalar = value;
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value style) override {
    checker_.OnSequenceStart(mark, tag, anchor, style);
    open(mark, YAML::NodeType::Sequence, tag);
  }
  void OnSequenceEnd() override {
    checker_.OnSequenceEnd();
    close();
  }
  void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value style) override {
    checker_.OnMapStart(mark, tag, anchor, style);
    open(mark, YAML::NodeType::Map, tag);
  }
  void OnMapEnd() override {
    checker_.OnMapEnd();
    close();
  }
  void OnAnchor(const YAML::Mark& mark, const std::string& anchor_name) override {
    checker_.OnAnchor(mark, anchor_name);
  }

 private:
  std::uint32_t tag_index(const std::string& tag) {
    if (tag == "?") return 1;
    if (tag == "!") return 2;
    if (tag.empty()) return 0;
    data_->tags.push_back(tag);
    return static_cast<std::uint32_t>(data_->tags.size() - 1);
  }
  // A node, appended to its open parent's children (kept on one shared stack until the parent
  // closes, then moved to `kids` in one piece).
  tree_detail::Node& add(const YAML::Mark& mark, YAML::NodeType::value type, std::uint32_t tag) {
    const auto i = static_cast<std::uint32_t>(data_->nodes.size());
    if (!open_.empty()) pending_.push_back(i);
    tree_detail::Node& n = data_->nodes.emplace_back();
    n.type = type;
    n.mark = mark;
    n.tag = tag;
    return n;
  }
  void open(const YAML::Mark& mark, YAML::NodeType::value type, const std::string& tag) {
    const std::uint32_t t = tag_index(tag);
    const auto i = static_cast<std::uint32_t>(data_->nodes.size());
    add(mark, type, t);
    open_.push_back({i, pending_.size()});
  }
  void close() {
    const auto [i, from] = open_.back();
    open_.pop_back();
    tree_detail::Node& n = data_->nodes[i];
    n.first = static_cast<std::uint32_t>(data_->kids.size());
    n.count = static_cast<std::uint32_t>(pending_.size() - from);
    data_->kids.insert(data_->kids.end(), pending_.begin() + static_cast<std::ptrdiff_t>(from), pending_.end());
    pending_.resize(from);
  }

  StrictChecker checker_;
  std::shared_ptr<tree_detail::Data> data_;
  std::vector<std::pair<std::uint32_t, std::size_t>> open_;  // an open container, its first pending child
  std::vector<std::uint32_t> pending_;
};

/// Parses YAML text strictly into the light tree; the rules and messages of parse_strict_yaml.
inline StrictNode parse_strict_tree(std::string_view text, const std::string& name) {
  text = checked_yaml_text(text, name);
  StrictTreeEvents builder(name);
  LibyamlEvents(text, name).run(builder);
  return builder.root();
}

}  // namespace runsafe::plugin_common
