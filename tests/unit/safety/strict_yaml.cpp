// Hostile and careless input (issue 10): every case here failed (passed where it should not, or
// destroyed something) on the code the reliability review examined (a8acccc). Each TEST_CASE
// names the review's defect (D1–D15, docs: /work/notes/hostile.md maps them to these tests).
// This file: D3, D4, D6, D7 (strict YAML everywhere).
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "runsafe/demo.hpp"
#include "runsafe/derive.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/error.hpp"
#include "runsafe/output_file.hpp"
#include "runsafe/batch.hpp"
#include "runsafe/hash.hpp"
#include "runsafe/plain_text.hpp"
#include "runsafe/plausibility.hpp"
#include "runsafe/text.hpp"
#include "runsafe/trace.hpp"
#include "runsafe/records.hpp"
#include "../../../plugins/common/limit_block.hpp"
#include "../../../plugins/common/strict_yaml.hpp"
#include "cli_run.hpp"
#include "test_files.hpp"
#include "test_support.hpp"
#include "safety_helpers.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// D3, D4, D6, D7: strict YAML everywhere
// ---------------------------------------------------------------------------------------------


TEST_CASE("D3: a duplicate key is an error naming both lines (a second values: list cannot win)") {
  const fs::path p = provisions_with("dup_values", [](std::string& y) {
    const auto at = y.find("  unit: cm/s\n");
    REQUIRE(at != std::string::npos);
    std::string values = "  values: [";
    for (int i = 0; i < 49; ++i) values += i ? ", 1000" : "1000";
    y.insert(at, values + "]\n");
  });
  const std::string e = load_error(p);
  INFO(e);
  // the line numbers of the shipped edition: `values:` is on line 33
  CHECK_THAT(e, Catch::Contains("rtri-2006-si-envelope.yaml:34: values: duplicate key (first at line 33)"));

  const std::string top = load_error(provisions_with("dup_top", [](std::string& y) { y += "combination: max\n"; }));
  CHECK_THAT(top, Catch::Contains("combination: duplicate key (first at line"));
}

TEST_CASE("D3: duplicate keys in a ground class and a motion set are refused too") {
  const fs::path d = scratch("dup_ground");
  std::string g = slurp(test::source_path("ground_classes/G3.yaml"));
  g.insert(g.find("status:"), "name: 'second name'\n");
  write(d / "G3.yaml", g);
  CHECK_THROWS_WITH(GroundCatalog::load_file(d / "G3.yaml"),
                    Catch::Contains("G3.yaml:") && Catch::Contains("name: duplicate key (first at line 6)"));
  std::string m = slurp(test::source_path("motion_sets/paper11.yaml"));
  m += "title: again\n";
  write(d / "set.yaml", m);
  CHECK_THROWS_WITH(load_motion_set(d / "set.yaml"), Catch::Contains("title: duplicate key"));
}

namespace {
// The same tree, node for node: type, scalar, tag, style, mark; map entries in file order.
void require_same_tree(const YAML::Node& a, const YAML::Node& b, const std::string& where) {
  INFO(where << " at line " << a.Mark().line + 1 << " column " << a.Mark().column + 1);
  REQUIRE(a.Type() == b.Type());
  REQUIRE(a.Tag() == b.Tag());
  REQUIRE(a.Style() == b.Style());
  REQUIRE(a.Mark().pos == b.Mark().pos);
  REQUIRE(a.Mark().line == b.Mark().line);
  REQUIRE(a.Mark().column == b.Mark().column);
  if (a.IsScalar()) REQUIRE(a.Scalar() == b.Scalar());
  if (!a.IsMap() && !a.IsSequence()) return;
  REQUIRE(a.size() == b.size());
  auto ib = b.begin();
  for (auto ia = a.begin(); ia != a.end(); ++ia, ++ib) {
    if (a.IsMap()) {
      require_same_tree(ia->first, ib->first, where);
      require_same_tree(ia->second, ib->second, where);
    } else {
      require_same_tree(*ia, *ib, where);
    }
  }
}
}  // namespace

TEST_CASE("D3: the strict loader scans a file once and builds the tree YAML::Load builds") {
  std::vector<fs::path> files;
  for (const char* dir : {"provisions", "ground_classes", "motion_sets", "vehicles"})
    for (const auto& e : fs::directory_iterator(test::source_path(dir)))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
  REQUIRE(files.size() >= 15);
  for (const auto& f : files) {
    const std::string text = slurp(f);
    require_same_tree(runsafe::plugin_common::parse_strict_yaml(text, f.string()), YAML::Load(text), f.string());
  }
  // flow styles, an explicit null key, tags, an empty document and a lone scalar
  for (const std::string text : {"a: {b: [1, 2, {c: d}], ~: x}\nq: \"1.0\"\nt: !foo bar\nn:\n", "", "---\n", "7\n",
                                 "- [a, b]\n- {k: v}\n- - nested\n  - list\n",
                                 // marks after multi-byte characters, on long and short lines, at
                                 // every offset of an 8-byte step, and after CRLF line ends
                                 "title: \"\u5730\u9707\u6642 running safety of a long line\"\nkey: [\u00e9, '\u00fc x', "
                                 "{k: \u5b57}]\n# \u30b3\u30e1\u30f3\u30c8 a comment that is long\nlast: words and more words\n"
                                 "z: \u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9\u00e9 x\n",
                                 "a: 1\r\nbb: [x, yyyyyyyyyyyy, z]\r\nccc: {k: v, kk: vv}\r\n",
                                 "k1: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]\nk22: [1,2,3,4,5,6,7,8,9,10,11,12,13]\n"
                                 "k333:\n  - aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa\n  - b\n  -  c\n"}) {
    require_same_tree(runsafe::plugin_common::parse_strict_yaml(text, "inline"), YAML::Load(text), text);
  }
  // a second document is still refused, after the first one was built
  CHECK_THROWS_WITH(runsafe::plugin_common::parse_strict_yaml("a: 1\n---\nb: 2\n", "two"),
                    Catch::Contains("two:2: only one YAML document"));
}

TEST_CASE("D3: a duplicate key is found in a map of any size, with the line of its first occurrence") {
  // Keys k0..k{n-1} one a line (line i+3 holds k{i}), nested one level down, then a copy of key
  // `dup` at the end: small maps are scanned, large ones indexed; both must see it.
  const auto text = [](int n, int dup) {
    std::string t = "outer: 1\nm:\n";
    for (int i = 0; i < n; ++i) t += fmt::format("  k{}: {}\n", i, i);
    if (dup >= 0) t += fmt::format("  k{}: again\n", dup);
    return t + "after: {k0: 1, k1: 2}\n";
  };
  for (int n : {1, 5, 23, 24, 25, 26, 40, 300}) {
    INFO("n = " << n);
    CHECK(runsafe::plugin_common::parse_strict_yaml(text(n, -1), "big")["m"].size() == static_cast<std::size_t>(n));
    for (int dup : {0, n / 2, n - 1}) {
      INFO("dup = " << dup);
      CHECK_THROWS_WITH(runsafe::plugin_common::parse_strict_yaml(text(n, dup), "big"),
                        Catch::Contains(fmt::format("big:{}: k{}: duplicate key (first at line {})", n + 3, dup,
                                                    dup + 3)));
    }
  }
  // keys of a closed map do not count in its parent or its sibling, at any size
  std::string siblings = "a:\n";
  for (int i = 0; i < 60; ++i) siblings += fmt::format("  k{}: 1\n", i);
  siblings += "b:\n";
  for (int i = 0; i < 60; ++i) siblings += fmt::format("  k{}: 1\n", i);
  siblings += "k0: top\n";
  CHECK(runsafe::plugin_common::parse_strict_yaml(siblings, "siblings")["b"].size() == 60);
  CHECK_THROWS_WITH(runsafe::plugin_common::parse_strict_yaml(siblings + "a: again\n", "siblings"),
                    Catch::Contains("siblings:124: a: duplicate key (first at line 1)"));
}

TEST_CASE("D4: an alias bomb is refused at its first anchor, in bounded memory") {
  const fs::path p = provisions_with("bomb", [](std::string& y) {
    const auto at = y.find("\nprovenance:");
    if (at != std::string::npos) y.replace(at, 12, "\nprovenance_orig:");
    y += "provenance:\n  a: &a [\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\",\"lol\"]\n";
    std::string prev = "a";
    for (char k = 'b'; k <= 'i'; ++k) {
      y += fmt::format("  {}: &{} [", k, k);
      for (int i = 0; i < 9; ++i) y += (i ? ",*" : "*") + prev;
      y += "]\n";
      prev = std::string(1, k);
    }
  });
  const std::string e = load_error(p);
  INFO(e);
  CHECK_THAT(e, Catch::Contains("anchors (&a) are not allowed"));
  // 9^9 expanded strings would take tens of GB; a refusal before expansion stays small.
  CHECK_THAT(e, Catch::Contains("rtri-2006-si-envelope.yaml:"));
}

TEST_CASE("D7: a complex key and an out-of-range version are located input errors") {
  const std::string ck = load_error(provisions_with("complex_key", [](std::string& y) { y += "? [a, b]\n: 1\n"; }));
  CHECK_THAT(ck, Catch::Contains("rtri-2006-si-envelope.yaml:") && Catch::Contains("complex keys"));
  const std::string mv = load_error(provisions_with("long_version", [](std::string& y) {
    const auto at = y.find("min_version: \"");
    REQUIRE(at != std::string::npos);
    y.replace(at, std::string("min_version: \"1.0.0").size(), "min_version: \"99999999999999999999.0.0");
  }));
  CHECK_THAT(mv, Catch::Contains("rtri-2006-si-envelope.yaml:19: plugin.min_version: malformed version"));
}

TEST_CASE("D6: text that is not UTF-8 in an edition is a located input error") {
  const std::string e = load_error(provisions_with("latin1", [](std::string& y) {
    const auto at = y.find("\ntitle: \"");
    REQUIRE(at != std::string::npos);
    y.insert(at + 9, "caf\xE9 ");  // Latin-1 é
  }));
  CHECK_THAT(e, Catch::Contains("rtri-2006-si-envelope.yaml:") && Catch::Contains("not valid UTF-8") &&
                    Catch::Contains("0xE9"));
}

TEST_CASE("D3: the plugins' limit-block reader refuses a duplicate key in JSON passed directly") {
  CHECK_THROWS_WITH(plugin_common::parse_block(R"({"values": [1, 2], "unit": "cm/s", "values": [9, 9]})"),
                    Catch::Contains("limit.values: duplicate key"));
  CHECK_THROWS_WITH(plugin_common::parse_block(R"({"a": {"x": 1, "x": 2}})"), Catch::Contains("limit.x: duplicate"));
  CHECK_NOTHROW(plugin_common::parse_block(R"({"a": {"x": 1}, "b": {"x": 2}})"));
}

