// The shipped sinusoid-curve figures (docs/derived/*curve.svg) are the ones their CSVs' runs drew:
// each marks the damped modes its CSV lists. A figure left from an earlier run fails (the coach's
// marked the undamped 0.58 / 1.07 / 1.58 Hz of the model without creep, issue 21 item 1).
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "test_files.hpp"
#include "test_support.hpp"

using namespace runsafe;

TEST_CASE("every shipped sinusoid-curve figure marks the damped modes its CSV lists") {
  static const std::regex modes_line(R"(# damped lateral/roll modes below 5 Hz[^:]*: ([0-9. ]+))");
  static const std::regex label(R"(>([0-9]+\.[0-9]+) Hz</text>)");
  std::size_t curves = 0;
  for (const auto& f : std::filesystem::directory_iterator(test::source_path("docs/derived"))) {
    const std::string name = f.path().filename().string();
    if (name.size() < 9 || name.substr(name.size() - 9) != "curve.csv") continue;
    auto svg = f.path();
    svg.replace_extension(".svg");
    INFO(f.path().string());
    REQUIRE(std::filesystem::exists(svg));
    const std::string csv = test::read_file(f.path()), fig = test::read_file(svg);
    std::smatch m;
    REQUIRE(std::regex_search(csv, m, modes_line));
    std::vector<std::string> listed, marked;
    std::istringstream in(m[1].str());
    for (double hz; in >> hz;) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.2f", hz);  // the figure labels a mode to 0.01 Hz
      listed.push_back(buf);
    }
    for (auto it = std::sregex_iterator(fig.begin(), fig.end(), label); it != std::sregex_iterator(); ++it)
      marked.push_back((*it)[1]);
    std::string a, b;
    for (const auto& x : listed) a += " " + x;
    for (const auto& x : marked) b += " " + x;
    INFO("CSV modes:" << a << "; figure labels:" << b);
    CHECK_FALSE(listed.empty());
    CHECK(marked == listed);
    ++curves;
  }
  CHECK(curves >= 4);
}

// The docs point readers at derived files by name; a name left after a file was superseded (the
// docs said scripts/stability-compare.py draws stability-rigid-vs-multibody.svg, which is no longer
// shipped) fails. An output prefix (`--out docs/derived/NAME`) counts when NAME.csv exists; a
// pattern with '*' is not checked.
TEST_CASE("every docs/derived file the docs name is shipped") {
  static const std::regex named(R"(docs/derived/[A-Za-z0-9_./*-]*[A-Za-z0-9_*])");
  std::vector<std::filesystem::path> docs{test::source_path("README.md")};
  for (const auto& f : std::filesystem::directory_iterator(test::source_path("docs")))
    if (f.path().extension() == ".md") docs.push_back(f.path());
  std::size_t names = 0;
  for (const auto& d : docs) {
    const std::string text = test::read_file(d);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), named); it != std::sregex_iterator(); ++it) {
      const std::string rel = (*it)[0];
      if (rel.find('*') != std::string::npos) continue;  // a pattern (docs/derived/rtri-2006-*), not a name
      const auto p = test::source_path(rel);
      INFO(d.filename().string() << " names " << rel);
      CHECK((std::filesystem::exists(p) || std::filesystem::exists(p.string() + ".csv")));
      ++names;
    }
  }
  CHECK(names >= 20);
}

// The SI envelope and the absolute-PV alternative of one car come from one derivation, which draws
// both panels: their report figures are the same file, and docs/figures.md says so (the review of
// 2026-12-24 found the identical pair and no word about it). A pair that stops being identical, or
// the sentence dropped, fails.
TEST_CASE("the SI and absolute-PV derivations of one car ship one figure, as docs/figures.md says") {
  const std::string doc = test::read_file(test::source_path("docs/figures.md"));
  for (const char* car : {"", "-multibody", "-japanese-type"}) {
    const std::string si = std::string("rtri-2006-si-envelope") + car + "-report.svg";
    const std::string pv = std::string("rtri-2006-pv-alternative") + car + "-report.svg";
    INFO(si << " / " << pv);
    CHECK(test::read_file(test::source_path("docs/derived/" + si)) ==
          test::read_file(test::source_path("docs/derived/" + pv)));
    CHECK(doc.find("`" + si + "` = `" + pv + "`") != std::string::npos);
  }
}
