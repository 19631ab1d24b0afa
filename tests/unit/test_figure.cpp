// The figure layer: nice ticks, the text width model, wrapping, and the layout test: every shipped
// figure (docs/derived/*.svg) and every figure the commands draw is read back from its SVG, each
// text element's box recomputed from its own attributes (x, y, font-size, anchor, rotation) by the
// documented width model, and no two boxes may overlap and none may leave the canvas.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "cli_run.hpp"
#include "runsafe/engine.hpp"
#include "runsafe/figure.hpp"
#include "runsafe/nomogram.hpp"
#include "test_files.hpp"
#include "test_support.hpp"

using namespace runsafe;
namespace fs = std::filesystem;

namespace {

// This file's short name for the shared helper (support/test_files.hpp).
const auto& slurp = test::read_file;

std::string attr(const std::string& attrs, const std::string& name) {
  const std::regex re("(^|\\s)" + name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(attrs, m, re) ? m[2].str() : std::string();
}

std::string unescape(std::string s) {
  const std::pair<const char*, const char*> ents[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}};
  for (const auto& [e, c] : ents)
    for (std::size_t p = s.find(e); p != std::string::npos; p = s.find(e, p + 1)) s.replace(p, std::strlen(e), c);
  return s;
}

struct Layout {
  double width = 0, height = 0;
  std::vector<figure::TextBox> boxes;
  std::vector<std::string> problems;  // texts that do not say where and how big they are
};

// The text boxes of an SVG as written: every <text> must carry x, y, font-size and text-anchor
// (the figure layer's contract); a rotation is rotate(-90 x y).
Layout read_layout(const std::string& svg) {
  Layout L;
  std::smatch m;
  const std::regex root("<svg[^>]*\\swidth=\"([0-9.]+)\"[^>]*\\sheight=\"([0-9.]+)\"");
  if (std::regex_search(svg, m, root)) L.width = std::stod(m[1]), L.height = std::stod(m[2]);
  const std::regex text("<text\\s([^>]*)>([^<]*)</text>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it) {
    const std::string a = (*it)[1], body = unescape((*it)[2]);
    const std::string x = attr(a, "x"), y = attr(a, "y"), fs = attr(a, "font-size"), anchor = attr(a, "text-anchor");
    if (x.empty() || y.empty() || fs.empty() || anchor.empty()) {
      L.problems.push_back(fmt::format("text without x/y/font-size/text-anchor: <text {}>{}", a, body));
      continue;
    }
    const std::string tr = attr(a, "transform");
    const bool rotated = tr.rfind("rotate(-90", 0) == 0;
    if (!tr.empty() && !rotated) L.problems.push_back("unsupported transform: " + tr);
    L.boxes.push_back(figure::text_box(body, std::stod(x), std::stod(y), std::stod(fs),
                                       attr(a, "font-weight") == "bold", anchor, rotated));
  }
  if (svg.find("<tspan") != std::string::npos) L.problems.push_back("tspan (not measured by this test)");
  return L;
}

// Every problem of a figure: unmeasurable texts, texts off the canvas, overlapping texts.
std::vector<std::string> layout_problems(const std::string& svg) {
  Layout L = read_layout(svg);
  std::vector<std::string> p = L.problems;
  if (!(L.width > 0 && L.height > 0)) p.push_back("no width/height on the svg element");
  const double eps = 0.5;
  for (const auto& b : L.boxes)
    if (b.x0 < -eps || b.y0 < -eps || b.x1 > L.width + eps || b.y1 > L.height + eps)
      p.push_back(fmt::format("'{}' leaves the {}x{} canvas: [{:.1f},{:.1f}]-[{:.1f},{:.1f}]", b.text, L.width,
                              L.height, b.x0, b.y0, b.x1, b.y1));
  for (std::size_t i = 0; i < L.boxes.size(); ++i)
    for (std::size_t j = i + 1; j < L.boxes.size(); ++j) {
      const auto &a = L.boxes[i], &b = L.boxes[j];
      if (a.x0 + eps < b.x1 && b.x0 + eps < a.x1 && a.y0 + eps < b.y1 && b.y0 + eps < a.y1)
        p.push_back(fmt::format("'{}' overlaps '{}'", a.text, b.text));
    }
  return p;
}

void check_layout(const std::string& name, const std::string& svg) {
  INFO(name);
  REQUIRE(!svg.empty());
  const auto problems = layout_problems(svg);
  for (const auto& p : problems) UNSCOPED_INFO(p);
  CHECK(problems.empty());
}

fs::path temp_dir(const std::string& name) { return test::scratch_dir("figure_tmp", name); }

}  // namespace

TEST_CASE("nice ticks are 1, 2, 2.5 or 5 times a power of ten and enclose the range", "[figure]") {
  auto t = figure::nice_ticks(-8.08, 6.98, 4);
  REQUIRE(t.size() >= 3);
  CHECK(t.front() <= -8.08);
  CHECK(t.back() >= 6.98);
  CHECK(t[1] - t[0] == Approx(2.5));
  t = figure::nice_ticks(0, 0.92, 5);
  CHECK(t[1] - t[0] == Approx(0.2));
  t = figure::nice_ticks(0, 250, 10);
  CHECK(t[1] - t[0] == Approx(25.0));
  CHECK(figure::tick_label(0.30000000000000004, 0.1) == "0.3");
  CHECK(figure::tick_label(-1e-17, 0.1) == "0.0");
  CHECK(figure::tick_label(-5, 2.5) == "\u22125.0");
  CHECK(figure::tick_label(200, 50) == "200");
  CHECK(figure::tick_label(0.25, 0.25) == "0.25");
}

TEST_CASE("the text width model: DejaVu Sans advances, 1 em for wide characters", "[figure]") {
  CHECK(figure::text_width("0", 10) == Approx(6.36));
  CHECK(figure::text_width("ABC", 10, true) > figure::text_width("ABC", 10));
  CHECK(figure::text_width("照査", 10) == Approx(20.0));
  CHECK(figure::text_width("", 10) == 0.0);
  const auto b = figure::text_box("abc", 100, 50, 10, false, "end");
  CHECK(b.x1 == Approx(100.0));
  const auto r = figure::text_box("abc", 20, 200, 10, false, "middle", true);  // rotate(-90 20 200)
  CHECK(r.y1 - r.y0 == Approx(figure::text_width("abc", 10)));
  CHECK((r.y0 + r.y1) / 2 == Approx(200.0));
}

TEST_CASE("wrapping breaks at spaces and between wide characters, never inside a word", "[figure]") {
  const auto w = figure::wrap_text("response SI of the site record and the limit", 120, 12);
  REQUIRE(w.size() > 1);
  for (const auto& l : w) CHECK(figure::text_width(l, 12) <= 120.0);
  std::string joined;
  for (const auto& l : w) joined += (joined.empty() ? "" : " ") + l;
  CHECK(joined == "response SI of the site record and the limit");
  const auto j = figure::wrap_text("構造物天端の地盤種別設計地震動に対する応答", 60, 12);
  REQUIRE(j.size() > 1);
  for (const auto& l : j) CHECK(figure::text_width(l, 12) <= 60.0);
}

TEST_CASE("the layout checker finds an overlap and a text off the canvas", "[figure]") {
  // The checker itself must be able to fail.
  const std::string bad =
      "<svg width=\"100\" height=\"50\"><text x=\"10\" y=\"20\" font-size=\"12\" text-anchor=\"start\">left</text>"
      "<text x=\"20\" y=\"22\" font-size=\"12\" text-anchor=\"start\">over</text>"
      "<text x=\"95\" y=\"40\" font-size=\"12\" text-anchor=\"start\">out</text><text x=\"1\" y=\"1\">bare</text></svg>";
  const auto p = layout_problems(bad);
  CHECK(p.size() == 3);
}

TEST_CASE("every shipped figure in docs/derived passes the layout check", "[figure]") {
  std::size_t n = 0;
  // Recursive: the sensitivity and study reports live in sub-folders.
  for (const auto& e : fs::recursive_directory_iterator(test::source_path("docs/derived")))
    if (e.path().extension() == ".svg") {
      check_layout(e.path().filename().string(), slurp(e.path()));
      ++n;
    }
  CHECK(n >= 38);
}

TEST_CASE("figures the nomogram draws pass the layout check and the default is the paper's Fig. 9",
          "[figure]") {
  Engine engine;
  NomogramOptions o;
  o.teq_step = 0.05;  // the layout, not the resolution, is under test
  o.mark_teq = 0.8;
  o.mark_value = 113;
  o.mark_label = "VD-101 Sakura";
  const Nomogram def = build_nomogram(engine, o);
  REQUIRE(def.limits.size() == 1);
  CHECK(def.limits[0].edition == engine.editions().default_edition());
  const std::string svg = nomogram_svg(def);
  check_layout("default nomogram", svg);
  CHECK(svg.find(">VD-101 Sakura (T_eq 0.8 s, SI 113 cm/s)</text>") != std::string::npos);
  // In greyscale print the colours go: every line of the default view (the limit and six class
  // curves) differs from the others in its dash pattern or its width.
  {
    std::set<std::pair<std::string, std::string>> styles;
    std::size_t lines = 0;
    const std::regex poly("<polyline\\s([^>]*)/?>");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), poly); it != std::sregex_iterator(); ++it, ++lines)
      styles.insert({attr((*it)[1], "stroke-dasharray"), attr((*it)[1], "stroke-width")});
    CHECK(lines == 7);
    CHECK(styles.size() == lines);
  }
  // The label in the plot sits on an opaque box (no line shows through its word gap).
  const auto at = svg.find("VD-101 Sakura");
  const auto rect = svg.rfind("<rect", at);
  CHECK(svg.substr(rect, at - rect).find("fill=\"#ffffff\"") != std::string::npos);

  NomogramOptions all = o;
  all.editions = engine.editions().ids();
  std::vector<std::string> si;
  for (const auto& id : all.editions)
    if (engine.editions().at(id).response.index == IndexKind::SI) si.push_back(id);
  all.editions = si;
  all.ground_classes = {"G3"};
  const Nomogram many = build_nomogram(engine, all);
  check_layout("every SI edition", nomogram_svg(many));
  // A style per edition, the same whatever else is drawn.
  std::vector<std::size_t> ranks;
  for (const auto& L : many.limits) ranks.push_back(L.style_rank);
  std::sort(ranks.begin(), ranks.end());
  CHECK(std::adjacent_find(ranks.begin(), ranks.end()) == ranks.end());

  NomogramOptions ja = o;
  ja.lang = "ja";
  ja.ground_classes = {"G3", "G4"};
  const std::string jsvg = nomogram_svg(build_nomogram(engine, ja));
  check_layout("Japanese nomogram", jsvg);
  CHECK(jsvg.find("等価固有周期") != std::string::npos);
}

TEST_CASE("figures the commands draw pass the layout check", "[figure]") {
  const fs::path d = temp_dir("cli");
  // simulate: a short scaled design motion on the rigid vehicle, and the multibody sketch.
  auto r = test::run_cli_command(
      fmt::format("simulate --ground G3 --teq 0.8 --vehicle rigid-rocking --out '{}'", (d / "rigid").string()),
      d / "err1.txt");
  INFO(r.err);
  REQUIRE(r.rc == 0);
  check_layout("simulate (rigid)", slurp(d / "rigid.svg"));
  r = test::run_cli_command(
      fmt::format("simulate --ground G3 --teq 0.8 --scale 2 --out '{}'", (d / "mb").string()), d / "err2.txt");
  INFO(r.err);
  REQUIRE(r.rc == 0);
  const std::string mb = slurp(d / "mb.svg");
  check_layout("simulate (multibody)", mb);
  CHECK(mb.find("G3-L1-1") != std::string::npos);  // the motion's label, not its index
  check_layout("simulate cross-section", slurp(d / "mb-section.svg"));

  // vehicle-curve (3 frequencies: the layout is under test) and the site-record nomogram.
  r = test::run_cli_command(fmt::format("vehicle-curve --points 3 --out '{}'", (d / "vc").string()), d / "err5.txt");
  INFO(r.err);
  REQUIRE(r.rc == 0);
  check_layout("vehicle-curve", slurp(d / "vc.svg"));
  r = test::run_cli_command(
      fmt::format("nomogram --motion '{}' --motion-units gal --teq-step 0.05 --mark 0.8,300 --svg '{}'",
                  test::source_path("data/records/kobe1995_jma_kobe_ns/kob.ns").string(), (d / "site.svg").string()),
      d / "err6.txt");
  INFO(r.err);
  REQUIRE(r.rc == 0);
  check_layout("site-record nomogram", slurp(d / "site.svg"));

  // runsafe figure: a spec with Japanese labels, a band, a mark and a right axis.
  {
    std::ofstream s(d / "spec.json");
    s << R"({"schema": "runsafe-figure/1", "title": "ばらつき（変動係数）", "lang": "ja",
      "panels": [{"x": {"label": "等価固有周期 T_eq [s]"}, "y": {"label": "変動係数 [–]"},
                  "y2": {"label": "SI_L [cm/s]"},
                  "bands": [{"lo": 0.3, "hi": 0.5, "label": "論文 PV_L 0.3–0.5"}],
                  "marks": [{"x": 1.0, "y": 0.2, "label": "照査点"}],
                  "series": [{"label": "剛体", "x": [0.1, 1, 2.5], "y": [0.5, 0.2, 0.1]},
                             {"label": "多体", "x": [0.1, 1, 2.5], "y": [40, 120, 80], "right_axis": true}]}]})";
  }
  r = test::run_cli_command(fmt::format("figure --spec '{}' --out '{}'", (d / "spec.json").string(),
                                        (d / "spec.svg").string()),
                            d / "err3.txt");
  INFO(r.err);
  REQUIRE(r.rc == 0);
  check_layout("figure spec", slurp(d / "spec.svg"));
  // A wrong key is refused with the accepted ones.
  {
    std::ofstream s(d / "bad.json");
    s << R"({"schema": "runsafe-figure/1", "panels": [{"serie": []}]})";
  }
  r = test::run_cli_command(fmt::format("figure --spec '{}' --out '{}'", (d / "bad.json").string(),
                                        (d / "bad.svg").string()),
                            d / "err4.txt");
  CHECK(r.rc != 0);
  CHECK(r.err.find("unknown key 'serie'") != std::string::npos);
  CHECK(!fs::exists(d / "bad.svg"));
  fs::remove_all(d);
}

TEST_CASE("simulate and vehicle-curve write their figures as PDF or PNG for a report", "[figure]") {
  RUNSAFE_SKIP_UNLESS(std::system("command -v rsvg-convert >/dev/null 2>&1") == 0,
                      "rsvg-convert is not installed (librsvg2-bin; scripts/test.sh installs it): no PDF/PNG");
  const fs::path d = temp_dir("formats");
  auto r = test::run_cli_command(fmt::format("simulate --ground G3 --teq 0.8 --scale 2 --figure-format pdf --out '{}'",
                                             (d / "mb").string()),
                                 d / "err1.txt");
  INFO(r.err);
  REQUIRE(r.rc == 0);
  CHECK_THAT(r.out, Catch::Contains("mb.pdf") && Catch::Contains("mb-section.pdf"));
  CHECK(slurp(d / "mb.pdf").rfind("%PDF-", 0) == 0);
  CHECK(slurp(d / "mb-section.pdf").rfind("%PDF-", 0) == 0);
  CHECK(!fs::exists(d / "mb.svg"));
  r = test::run_cli_command(
      fmt::format("vehicle-curve --points 2 --figure-format png --out '{}'", (d / "vc").string()), d / "err2.txt");
  INFO(r.err);
  REQUIRE(r.rc == 0);
  CHECK(slurp(d / "vc.png").rfind("\x89PNG", 0) == 0);
  r = test::run_cli_command(fmt::format("vehicle-curve --points 2 --figure-format jpg --out '{}'", (d / "x").string()),
                            d / "err3.txt");
  CHECK(r.rc == 64);
  fs::remove_all(d);
}
