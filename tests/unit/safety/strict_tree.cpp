// The light tree of the cold check's files (plugins/common/strict_tree.hpp) against the
// YAML::Node tree of the same strict loader: every answer a reader can get — types, tags,
// scalars, marks, sizes, entries in order, lookups of present and missing keys and the
// exceptions yaml-cpp throws for them — is the same, on the shipped files, on small texts and
// on a few thousand mutated shipped files (the errors of the parse too).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <filesystem>
#include <string>
#include <vector>

#include "../../../plugins/common/strict_tree.hpp"
#include "../../../plugins/common/strict_yaml.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using runsafe::plugin_common::StrictNode;

using runsafe::test::read_file;

namespace {

// What a call answers, or the exception it throws (kind, text, line).
template <typename F>
std::string answer(F&& f) {
  try {
    return "= " + f();
  } catch (const YAML::InvalidNode& e) {
    return "InvalidNode " + std::string(e.what());
  } catch (const YAML::BadSubscript& e) {
    return "BadSubscript " + std::string(e.what()) + " @" + std::to_string(e.mark.line);
  } catch (const YAML::BadConversion& e) {
    return "BadConversion " + std::string(e.what()) + " @" + std::to_string(e.mark.line);
  } catch (const YAML::Exception& e) {
    return "Exception " + std::string(e.what());
  }
}

std::string mark_of(const YAML::Mark& m) {
  return std::to_string(m.pos) + ":" + std::to_string(m.line) + ":" + std::to_string(m.column);
}

int probe_depth = 1000;  // missing keys, entries' own answers and conversions that throw are probed down to this depth
int depth_now = 0;

// One node's answers, without its children (below probe_depth, no conversion that would throw:
// exceptions would dominate the walk's time; the shipped files' walk asks them at every node).
template <typename N>
std::vector<std::string> answers(const N& n) {
  const bool all = depth_now <= probe_depth || !n.IsDefined() || n.IsScalar() || n.IsNull();
  return {answer([&] { return std::to_string(static_cast<int>(n.Type())); }),
          answer([&] { return std::string(n.IsDefined() ? "defined" : "undefined") + (n ? " true" : " false") +
                              (!n ? " !true" : " !false"); }),
          answer([&] { return std::string(n.IsNull() ? "null" : "") + (n.IsScalar() ? "scalar" : "") +
                              (n.IsMap() ? "map" : "") + (n.IsSequence() ? "seq" : ""); }),
          answer([&] { return n.Tag(); }),
          answer([&] { return n.Scalar(); }),
          answer([&] { return mark_of(n.Mark()); }),
          answer([&] { return std::to_string(n.size()); }),
          all ? answer([&] { return n.template as<std::string>(); }) : "-",
          answer([&] { return std::string(n.begin() == n.end() ? "empty" : "items"); })};
}

std::size_t compared = 0;

// A REQUIRE only on a difference (Catch's bookkeeping per node would dominate the walk).
#define SAME(x, y, where)          \
  do {                            \
    const auto ra_ = (x);         \
    const auto rb_ = (y);         \
    if (ra_ != rb_) {             \
      INFO(where);                \
      REQUIRE(ra_ == rb_);        \
    }                             \
  } while (false)

template <typename N>
void missing_lookups(const YAML::Node& a, const N& b, const std::string& where, int depth);

// The same answers node for node (lookups of its keys and of missing ones included).
void same(const YAML::Node& a, const StrictNode& b, const std::string& where, int depth = 0) {
  ++compared;
  depth_now = depth;
  SAME(answers(a), answers(b), where);
  if (depth <= probe_depth) missing_lookups(a, b, where, depth);
  if (!a.IsDefined() || !(a.IsMap() || a.IsSequence())) return;
  auto ib = b.begin();
  std::size_t i = 0;
  for (auto ia = a.begin(); ia != a.end(); ++ia, ++ib, ++i) {
    REQUIRE(ib != b.end());
    const std::string w = where + "/" + std::to_string(i);
    const bool probe = depth < probe_depth;
    if (a.IsMap()) {
      if (probe) SAME(answers(static_cast<const YAML::Node&>(*ia)), answers(static_cast<const StrictNode&>(*ib)), w);
      same(ia->first, ib->first, w + ".key", depth + 1);
      same(ia->second, ib->second, w + ".value", depth + 1);
      if (ia->first.IsScalar()) {  // looked up by its text, as the readers do
        const std::string k = ia->first.Scalar();
        SAME(answers(a[k]), answers(b[k]), w);  // the node itself (its children: above)
        if (probe) SAME(answers(a[k.c_str()]), answers(b[k.c_str()]), w);
      }
    } else {
      if (probe) SAME(answers(ia->first), answers(ib->first), w);
      same(*ia, *ib, w, depth + 1);
      SAME(answers(a[i]), answers(b[i]), w);
      if (probe) SAME(answers(a[static_cast<int>(i)]), answers(b[static_cast<int>(i)]), w);
    }
  }
  REQUIRE(ib == b.end());
}

template <typename N>
void missing_lookups(const YAML::Node& a, const N& b, const std::string& where, int depth) {
  if (depth > 40) return;
  const auto probe = [&](const auto& key, const char* what) {
    const std::string w = where + " [" + what + "]";
    const std::string ra = answer([&] { return answers(a[key]).front(); });
    SAME(ra, answer([&] { return answers(b[key]).front(); }), w);
    if (ra.rfind("= ", 0) == 0) SAME(answers(a[key]), answers(b[key]), w);
    // a lookup behind a missing key names the first missing one
    SAME(answer([&] { return answers(a[key]["deeper"]).front(); }),
         answer([&] { return answers(b[key]["deeper"]).front(); }), w);
  };
  probe("no-such-key", "text");
  probe(std::string("null"), "null");
  probe(std::string(), "empty");
  probe("~", "tilde");
  probe(std::size_t{0}, "0u");
  probe(7, "7");
  probe(-1, "-1");
  probe(std::size_t{100000}, "100000u");
}

std::vector<fs::path> shipped_yaml() {
  std::vector<fs::path> files;
  for (const char* dir : {"provisions", "provisions/translations", "ground_classes", "motion_sets", "vehicles"})
    for (const auto& e : fs::directory_iterator(runsafe::test::source_path(dir)))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Both parses of one text: the same error, or trees that answer alike.
void same_parse(const std::string& text, const std::string& name) {
  std::string ea, eb;
  YAML::Node a;
  StrictNode b;
  try {
    a = runsafe::plugin_common::parse_strict_yaml(text, name);
  } catch (const std::exception& e) {
    ea = e.what();
  }
  try {
    b = runsafe::plugin_common::parse_strict_tree(text, name);
  } catch (const std::exception& e) {
    eb = e.what();
  }
  SAME(ea, eb, name + "\n" + text.substr(0, 400));
  if (ea.empty()) same(a, b, name);
}

}  // namespace

TEST_CASE("strict tree: the shipped data files answer as their YAML::Node trees") {
  const auto files = shipped_yaml();
  REQUIRE(files.size() >= 16);
  compared = 0;
  for (const auto& f : files) same_parse(read_file(f), f.string());
  CHECK(compared > 5000);  // the walk reached the nodes (not only the roots)
}

TEST_CASE("strict tree: small texts (nulls, tags, quoting, flow, empty documents) answer alike") {
  for (const std::string text :
       {"", "---\n", "7\n", "~\n", "'quoted'\n", "a: {b: [1, 2, {c: d}], ~: x}\nq: \"1.0\"\nt: !foo bar\nn:\n",
        "- [a, b]\n- {k: v}\n- - nested\n  - list\n", "null: 1\nNull: 2\n'null': 3\n0: zero\n1: one\n",
        "a: !!str 1\nb: !!null ''\nc: !t {x: 1}\nd: !s [1]\ne: \ne2: ~\n", "k: |\n  block\n  text\nf: >\n  folded\n",
        "- \n- ~\n- null\n- 'null'\n-\n", "x: [~, null, '', \"\"]\n", "\xEF\xBB\xBFkey: value\n",
        "a: 1\r\nbb: [x, yyyyyyyyyyyy, z]\r\nccc: {k: v, kk: vv}\r\n",
        "title: \"\u5730\u9707\u6642 running safety\"\nkey: [\u00e9, '\u00fc x', {k: \u5b57}]\n"})
    same_parse(text, "inline");
}

TEST_CASE("strict tree: mutated shipped files give the same errors or the same answers") {
  const auto files = shipped_yaml();
  // Missing keys are probed at the root only here (the walk above probes every node); a longer
  // run: RUNSAFE_TREE_ROUNDS=N (N × 40 texts a file).
  probe_depth = 0;
  const char* env = std::getenv("RUNSAFE_TREE_ROUNDS");
  const int rounds = env ? std::atoi(env) : 1;
  std::uint64_t s = 0x9E3779B97F4A7C15ull;  // a fixed sequence: the same texts every run
  const auto next = [&] {
    s ^= s << 13, s ^= s >> 7, s ^= s << 17;
    return s;
  };
  const char* pieces[] = {":", " ", "- ", "~", "[", "]", "{", "}", "'", "\"", "\t", "\n", "#", "&a ", "*a",
                          "!x ", "? ", "null", "0", "-1", ",", "  ", "\xC3", "\xE5\x9C\xB0"};
  std::size_t valid = 0, total = 0;
  for (int round = 0; round < rounds; ++round) {
    for (const auto& f : files) {
      const std::string base = read_file(f);
      if (base.size() > 40000) continue;  // keep the test fast: the large manifests are covered above
      for (int k = 0; k < 40; ++k) {
        std::string t = base;
        const int edits = 1 + static_cast<int>(next() % 3);
        for (int e = 0; e < edits && !t.empty(); ++e) {
          const std::size_t at = next() % t.size();
          switch (next() % 4) {
            case 0: t.insert(at, pieces[next() % std::size(pieces)]); break;
            case 1: t.erase(at, 1 + next() % 8); break;
            case 2: {  // a line repeated (a duplicate key, often)
              const std::size_t b = t.rfind('\n', at), en = t.find('\n', at);
              const std::size_t from = b == std::string::npos ? 0 : b + 1;
              if (en != std::string::npos) t.insert(en + 1, t.substr(from, en + 1 - from));
              break;
            }
            default: {  // a line dropped
              const std::size_t b = t.rfind('\n', at), en = t.find('\n', at);
              const std::size_t from = b == std::string::npos ? 0 : b + 1;
              t.erase(from, (en == std::string::npos ? t.size() : en + 1) - from);
            }
          }
        }
        ++total;
        try {
          (void)runsafe::plugin_common::parse_strict_yaml(t, "m");
          ++valid;
        } catch (const std::exception&) {
        }
        same_parse(t, f.filename().string());
      }
    }
  }
  INFO(valid << " of " << total << " mutated texts parse");
  CHECK(valid > total / 10);  // both kinds are covered: trees and errors
  CHECK(valid < total);
  probe_depth = 1000;
}
