#pragma once
// Strict YAML field reading shared by the edition and motion-set loaders: unknown keys are
// errors, and every error names the file, the line and the field (runsafe::InputError). Each
// method takes a YAML::Node or the light tree's StrictNode (strict_tree.hpp), which answer alike.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>

#include "runsafe/error.hpp"

namespace runsafe::detail {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  /// 1-based line of a node (0 when yaml-cpp has no mark).
  template <class Node>
  static std::size_t line(const Node& n) {
    const auto m = n.Mark();
    return m.line >= 0 ? static_cast<std::size_t>(m.line) + 1 : 0;
  }
  template <class Node>
  [[noreturn]] void fail(const Node& at, const std::string& field, const std::string& what) const {
    std::string msg;  // appended piecewise (GCC 12 -Wrestrict false positive on chained +)
    msg.append(field).append(": ").append(what);
    throw InputError(file_, line(at), msg);
  }
  /// Checks that `map` is a map whose keys are all in `allowed` and that `required` are present.
  template <class Node>
  void keys(const Node& map, const std::string& where, const std::set<std::string>& allowed,
            const std::set<std::string>& required) const {
    if (!map.IsMap()) {
      if (where.empty())  // the document itself: no field to name
        throw InputError(file_, line(map),
                         !map.IsDefined() || map.IsNull() ? "the file is empty (expected a YAML map of keys)"
                                                          : "the document must be a YAML map of keys");
      fail(map, where, "must be a map");
    }
    for (auto it = map.begin(); it != map.end(); ++it) {
      const auto k = it->first.template as<std::string>();
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list.append(list.empty() ? "" : ", ").append(a);
        fail(it->first, qualified(where, k),
             std::string("unknown key (expected one of: ").append(list).append(")"));
      }
    }
    for (const auto& r : required)
      if (!map[r]) fail(map, qualified(where, r), "missing");
  }
  template <class Node>
  std::string str(const Node& n, const std::string& field) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, field, "must be a non-empty string");
    return n.Scalar();
  }
  /// A finite number; a quoted scalar ("1.0") is refused so strings never pass as numbers.
  template <class Node>
  double num(const Node& n, const std::string& field) const {
    if (!n.IsScalar() || n.Tag() == "!") fail(n, field, "must be a number");
    const std::string& s = n.Scalar();
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    // strtod also reads hexadecimal (0x7D6 = 2006); data files hold decimal numbers only
    if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v) || s.find_first_of("xX") != std::string::npos)
      fail(n, field, std::string("must be a finite number (decimal), got '").append(s).append("'"));
    return v;
  }
  /// A finite number inside its documented plausible range [lo, hi] (docs/security.md,
  /// "Plausibility bounds"): outside it is an error naming the field, the range and why.
  template <class Node>
  double num_in(const Node& n, const std::string& field, double lo, double hi, const char* unit,
                const char* why) const {
    const double v = num(n, field);
    if (!(v >= lo && v <= hi))
      fail(n, field,
           std::string("= ").append(fmt_g(v)).append(" is outside the plausible range [").append(fmt_g(lo))
               .append(", ").append(fmt_g(hi)).append("] ").append(unit).append(" (").append(why).append(")"));
    return v;
  }
  static std::string fmt_g(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
  }
  template <class Node>
  bool boolean(const Node& n, const std::string& field) const {
    if (n.IsScalar() && (n.Scalar() == "true" || n.Scalar() == "false")) return n.Scalar() == "true";
    fail(n, field, "must be true or false");
  }
  const std::string& file() const { return file_; }

 private:
  static std::string qualified(const std::string& where, const std::string& key) {
    return where.empty() ? key : std::string(where).append(".").append(key);
  }
  std::string file_;
};

}  // namespace runsafe::detail
