// The page (serve/web/index.html) in headless Chromium at a phone's, a tablet's and a desktop's
// width, driven as a user would (T_eq, class, edition, comparison, language, a site-record
// upload), with assertions on the DOM; and the Japanese report rendered in Chromium with every
// glyph checked against the renderer's missing-glyph box. Debian's /usr/bin/chromium only.
#include <catch2/catch.hpp>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include "report_fixture.hpp"
#include "runsafe/summary.hpp"
#include "serve/chromium_driver.hpp"
#include "serve/serve_test_support.hpp"

using nlohmann::json;
using runsafe::test::ServeFixture;

namespace {

const char* kChromium = "/usr/bin/chromium";

// Whether each distinct non-ASCII character of the page's text (HTML and inline SVG) renders as
// something else than the renderer's box for a character no font has (U+10FFFD). The check of
// the checker: two unassigned characters must give the same box ("same"), and a Runic letter (no
// font of the test machine has one) must be found as a box.
const char* kGlyphCheck = R"((() => {
  const img = (ch, font) => {
    const c = document.createElement('canvas'); c.width = 56; c.height = 56;
    const x = c.getContext('2d'); x.font = '40px ' + font; x.textBaseline = 'top'; x.fillStyle = '#000';
    x.fillText(ch, 4, 4); return c.toDataURL();
  };
  const font = getComputedStyle(document.body).fontFamily;
  const box = img('\u{10FFFD}', font);
  const text = document.body.innerText + Array.from(document.querySelectorAll('svg text')).map((t) => t.textContent).join('');
  const boxes = [];
  let checked = 0;
  for (const ch of new Set(Array.from(text))) {
    if (ch.codePointAt(0) < 0x80 || /\s/.test(ch)) continue;
    ++checked;
    if (img(ch, font) === box) boxes.push(ch);
  }
  return {same: img('\u{10FFFC}', font) === box, control: img('\u16A0', font) === box, checked, boxes};
})())";

// Every word (a run without spaces, Latin script) of the step table fits its cell: the browser
// then never breaks one in the middle ("reque st").
const char* kWordsFit = R"((() => {
  const c = document.createElement('canvas').getContext('2d');
  const bad = [];
  for (const td of document.querySelectorAll('table.steps td')) {
    const cs = getComputedStyle(td);
    c.font = cs.fontWeight + ' ' + cs.fontSize + ' ' + cs.fontFamily;
    const room = td.clientWidth - parseFloat(cs.paddingLeft) - parseFloat(cs.paddingRight);
    for (const w of td.innerText.split(/\s+/))
      if (w && /^[\x21-\x7E]+$/.test(w) && c.measureText(w).width > room + 0.5) bad.push(w);
  }
  return bad;
})())";

// The focusable controls a user tabs through (document order: no tabindex on the page), those
// shown: each is below the one before, or in a column to its right (the two-column layout):
// the tab order follows the order on the screen. Returns the pairs that break it.
const char* kTabOrder = R"((() => {
  const shown = Array.from(document.querySelectorAll('a[href], button, input, select, summary, textarea'))
    .filter((e) => e.getClientRects().length && e.getBoundingClientRect().width > 0 && !e.closest('details:not([open]) > :not(summary)'));
  const bad = [];
  for (let i = 1; i < shown.length; ++i) {
    const a = shown[i - 1].getBoundingClientRect(), b = shown[i].getBoundingClientRect();
    if (!(b.top >= a.top - 1 || b.left >= a.right)) bad.push(shown[i - 1].id + ' > ' + shown[i].id);
  }
  return {count: shown.length, bad};
})())";

}  // namespace

TEST_CASE("the page at 390 768 and 1366 px: no horizontal scroll with the verdict and the nomogram readable "
          "the headline stays the chosen edition's in Japanese too and with a site record upload",
          "[serve][chromium]") {
  RUNSAFE_SKIP_UNLESS(std::filesystem::exists(kChromium),
                      "/usr/bin/chromium is absent (scripts/test.sh installs it): the page is not checked");
  ServeFixture fx;
  auto api = fx.client();
  const auto dir = runsafe::test::temp_dir("serve-page2");
  const runsafe::test::RemoveWhenDone cleanup{dir};
  const char* ready = "!!document.body && document.body.dataset.state === 'ready'";
  auto headline_of = [&](const json& req) {
    const auto r = api.Post("/api/check?view=summary", req.dump(), "application/json");
    REQUIRE(r);
    return json::parse(r->body);
  };
  // The comparison list's length: every edition but the headline's.
  const auto eds = api.Get("/api/editions");
  REQUIRE(eds);
  const std::size_t n_compare = json::parse(eds->body)["editions"].size() - 1;
  // One browser; each width is the viewport's (device metrics), the page loaded afresh at it. The
  // height is a phone's first screen: 844 CSS px, the viewport of the iPhone 12 to 14 (390 x 844),
  // the usual phone of the audit that found the verdict 1,330 px down.
  const int screen = 844;
  runsafe::test::Chromium browser(kChromium, dir / "profile", 1366, screen);
  const std::string s = browser.open("about:blank");
  for (const auto& [width, page_lang] : std::vector<std::pair<int, std::string>>{
           {360, "en"}, {390, "en"}, {390, "ja"}, {1366, "en"}, {768, "en"}}) {
    INFO("window width " << width << ", " << page_lang);
    const std::string tag = fmt::format("{}-{}", width, page_lang);
    browser.call("Emulation.setDeviceMetricsOverride",
                 {{"width", width}, {"height", screen}, {"deviceScaleFactor", 1}, {"mobile", false}}, s);
    browser.call("Page.navigate", {{"url", fmt::format("http://127.0.0.1:{}/?teq=0.8&ground=G3&lang={}&w={}", fx.port,
                                                       page_lang, tag)}}, s);
    REQUIRE(browser.wait_for(s, fmt::format("location.search.endsWith('w={}') && {}", tag, ready), 180));
    const json m = browser.eval(s, R"((() => {
      const v = document.getElementById('verdict').getBoundingClientRect();
      const svg = document.querySelector('#figure svg');
      const f = svg.getBoundingClientRect();
      return {scroll: document.documentElement.scrollWidth, inner: window.innerWidth, verdict: v.width,
              verdict_top: v.top + window.scrollY, figure: f.width, scale: f.width / svg.viewBox.baseVal.width,
              word: getComputedStyle(document.getElementById('verdict-word')).fontSize,
              folded: !(document.getElementById('compare-box') || {open: true}).open,
              count: (document.getElementById('compare-count') || {}).textContent || ''};
    })())");
    INFO(m.dump());
    CHECK(m["scroll"].get<double>() <= m["inner"].get<double>());  // no horizontal scroll
    CHECK(m["verdict"].get<double>() >= std::min(0.8 * width, 500.0));
    CHECK(m["figure"].get<double>() >= std::min(0.8 * width, 600.0));
    // The figure's 12-13 px text is drawn at 75 % or more: at least 9 px on the screen.
    CHECK(m["scale"].get<double>() >= 0.75);
    // One column (below 900 px): the verdict is on the first screen, the comparison list folded
    // under a count of its editions; two columns: the list open beside the result, as before.
    if (width < 900) CHECK(m["verdict_top"].get<double>() <= screen);
    CHECK(m["folded"] == (width < 900));
    CHECK(m["count"] == (page_lang == "ja" ? fmt::format("（{} 版，選択なし）", n_compare)
                                           : fmt::format("({} editions, none ticked)", n_compare)));
    const json tab = browser.eval(s, kTabOrder);
    INFO(tab.dump());
    CHECK(tab["count"].get<int>() >= 8);  // the checker saw the controls
    CHECK(tab["bad"] == json::array());
    if (width != 768) continue;

    // Drive it: the headline is the chosen edition's; ticking a comparison adds a row, never
    // changes the headline (at G3 0.8 s the 1999 reconstruction passes where the default fails).
    const json base = headline_of({{"ground_class", "G3"}, {"teq_s", 0.8}});
    auto word_of = [](const json& j, runsafe::Language l) {
      return runsafe::verdict_word(j["status"].get<std::string>(), l) +
             (j["indicative"].get<bool>() ? (l == runsafe::Language::ja ? "（参考値）" : " (indicative)") : "");
    };
    CHECK(browser.eval(s, "document.getElementById('headline').title") == base["headline"]);
    CHECK(browser.eval(s, "document.getElementById('headline').textContent") ==
          "verdict: " + word_of(base, runsafe::Language::en));
    // The car behind the limit in its own labelled field, in the summary's words (issue 21): the
    // default edition's car is the multibody one.
    const std::string car = base["vehicle"].get<std::string>();
    CHECK(car.rfind("multibody", 0) == 0);
    const std::string car_line = "vehicle: " + car + " — the vehicle model behind the limit";
    CHECK(base["summary"].get<std::string>().find("vehicle   " + car + " — the vehicle model behind the limit\n") !=
          std::string::npos);
    CHECK(browser.eval(s, "document.getElementById('vehicle').textContent") == car);
    CHECK(browser.eval(s, "document.getElementById('vehicle-line').textContent") == car_line);
    CHECK(browser.eval(s, "document.getElementById('vehicle-line').getAttribute('aria-label')") ==
          "the vehicle model behind the limit");
    const std::string other = "rtri-1999-si-sinusoid";
    browser.eval(s, fmt::format("(() => {{ const e = document.getElementById('cmp-{}'); e.checked = true; "
                                "e.dispatchEvent(new Event('change')); return true; }})()", other));
    REQUIRE(browser.wait_for(s, fmt::format("{} && !!document.querySelector('#comparison-table tr[data-edition=\"{}\"]')", ready, other),
                             180));
    CHECK(browser.eval(s, "document.getElementById('compare-count').textContent") ==
          fmt::format("({} editions, 1 ticked)", n_compare));
    CHECK(browser.eval(s, "document.getElementById('headline').title") == base["headline"]);
    const json cmp = headline_of({{"ground_class", "G3"}, {"teq_s", 0.8}, {"edition", other}});
    CHECK(browser.eval(s, fmt::format("document.querySelector('#comparison-table tr[data-edition=\"{}\"] td:last-child').title",
                                      other)) == cmp["headline"]);
    CHECK(browser.eval(s, fmt::format("document.querySelector('#comparison-table tr[data-edition=\"{}\"] td:last-child').textContent",
                                      other)) == word_of(cmp, runsafe::Language::en));
    // The compared edition's car in its row (the 1999 reconstruction's rigid body, not the headline's).
    CHECK(cmp["vehicle"] != base["vehicle"]);
    CHECK(browser.eval(s, fmt::format("document.querySelector('#comparison-table tr[data-edition=\"{}\"] td.vehicle').textContent",
                                      other)) == cmp["vehicle"]);
    // Under the row, what its limit rests on, in the summary's words (the edition's title).
    CHECK(browser.eval(s, fmt::format("document.querySelector('#comparison-table tr[data-title-of=\"{}\"]').textContent",
                                      other)) == cmp["edition_title"]);
    // The figure draws both editions: two limit lines in the legend.
    CHECK(browser.eval(s, fmt::format("document.querySelector('#figure svg').textContent.includes('SI_L {}')", other)) == true);

    // Another edition for the verdict: the headline follows it.
    browser.eval(s, fmt::format("(() => {{ const e = document.getElementById('edition'); e.value = '{}'; "
                                "e.dispatchEvent(new Event('change')); return true; }})()", other));
    REQUIRE(browser.wait_for(s, fmt::format("{} && document.getElementById('headline').title === {}", ready,
                                            json(cmp["headline"].get<std::string>()).dump()),
                             180));
    CHECK(browser.eval(s, "document.querySelectorAll('#comparison-table tr[data-edition]').length") == 0);
    CHECK(browser.eval(s, "document.getElementById('vehicle').textContent") == cmp["vehicle"]);

    // The report's title block from the page: the fields filled in are in the downloaded report,
    // the others "not given" (the blob the page hands to the download link, caught on its way).
    browser.eval(s, "(() => { document.getElementById('tb-project').value = 'Sakura line'; "
                    "document.getElementById('tb-engineer').value = 'A. Tanaka'; window.blobs = []; "
                    "const make = URL.createObjectURL.bind(URL); URL.createObjectURL = (b) => { window.blobs.push(b); "
                    "return make(b); }; document.getElementById('dl-report').click(); return true; })()");
    REQUIRE(browser.wait_for(s, "window.blobs.length === 1", 180));
    const std::string report = browser.eval(s, "window.blobs[0].text()").get<std::string>();
    CHECK(report.find("<td>Sakura line</td>") != std::string::npos);
    CHECK(report.find("<td>A. Tanaka</td>") != std::string::npos);
    CHECK(report.find("Checker</td><td>not given</td>") != std::string::npos);

    // A bad T_eq: the error names the field as the page labels it (not the API's teq_s), and
    // the status line says error (it does not keep the last good check's).
    browser.eval(s, "(() => { const t = document.getElementById('teq'); t.value = '-1'; "
                    "t.dispatchEvent(new Event('change')); return true; })()");
    REQUIRE(browser.wait_for(s, "document.body.dataset.state === 'error'", 180));
    CHECK(browser.eval(s, "document.getElementById('error').textContent") ==
          "T_eq [s]: expected a period in s > 0, got \"-1\"");
    CHECK(browser.eval(s, "document.getElementById('status').textContent") == "T_eq -1 s, G3 L1: error");

    // Class and T_eq, then Japanese: the page's words, the verdict and the figure in Japanese.
    browser.eval(s, "(() => { const g = document.getElementById('ground'); g.value = 'G1'; "
                    "g.dispatchEvent(new Event('change')); const t = document.getElementById('teq'); t.value = '1.2'; "
                    "t.dispatchEvent(new Event('change')); const l = document.getElementById('lang'); l.value = 'ja'; "
                    "l.dispatchEvent(new Event('change')); return true; })()");
    REQUIRE(browser.wait_for(s, std::string(ready) + " && document.getElementById('status').textContent.startsWith('T_eq 1.2 s，G1')",
                             180));
    const json ja = headline_of({{"ground_class", "G1"}, {"teq_s", 1.2}, {"edition", other}, {"lang", "ja"}});
    CHECK(browser.eval(s, "document.documentElement.lang") == "ja");
    CHECK(browser.eval(s, "document.getElementById('verdict-word').textContent") ==
          runsafe::verdict_word(ja["status"].get<std::string>(), runsafe::Language::ja));
    CHECK(browser.eval(s, "document.getElementById('headline').title") == ja["headline"]);
    CHECK(browser.eval(s, "document.getElementById('headline').textContent") ==
          "照査結果：" + word_of(ja, runsafe::Language::ja));
    CHECK(browser.eval(s, "document.getElementById('l-ground').textContent") == "地盤種別");
    CHECK(ja["summary"].get<std::string>().find(ja["vehicle"].get<std::string>() + "（限界値の根拠）\n") != std::string::npos);
    CHECK(browser.eval(s, "document.getElementById('vehicle-line').textContent") ==
          "車両モデル：" + ja["vehicle"].get<std::string>() + "（限界値の根拠）");
    CHECK(browser.eval(s, "document.getElementById('vehicle-line').getAttribute('aria-label')") == "限界値の根拠の車両モデル");
    // The edition's Japanese title (the translations file), labelled as runsafe's own translation.
    CHECK(ja["edition_title"].get<std::string>().find("（runsafe による訳）") != std::string::npos);
    CHECK(browser.eval(s, "document.getElementById('edition-line').textContent").get<std::string>() ==
          "版 " + other + " — " + ja["edition_title"].get<std::string>());
    CHECK(browser.eval(s, "document.querySelector('#figure svg').textContent.includes('等価固有周期')") == true);

    // Every control has a name for a screen reader; the verdict is a live region.
    CHECK(browser.eval(s, R"(Array.from(document.querySelectorAll('input, select, button')).filter((e) =>
            !(e.labels && e.labels.length) && !e.getAttribute('aria-label') && !e.textContent.trim()).map((e) => e.id))") ==
          json::array());
    CHECK(browser.eval(s, "document.getElementById('verdict').getAttribute('aria-live')") == "polite");

    // A site record, uploaded as a user picks a file: the check is the record's.
    const std::string text = runsafe::test::read_file(runsafe::test::record("kobe1995_jma_kobe_ns/kob.ns"));
    const json site = headline_of({{"teq_s", 1.2}, {"level", "L1"}, {"edition", other}, {"lang", "ja"}, {"motion", text},
                                   {"motion_name", "kob.ns"}, {"motion_units", "gal"}});
    browser.eval(s, fmt::format(R"((() => {{
      document.getElementById('record-units').value = 'gal';
      const dt = new DataTransfer(); dt.items.add(new File([{}], 'kob.ns'));
      const e = document.getElementById('record'); e.files = dt.files; e.dispatchEvent(new Event('change'));
      return true; }})())", json(text).dump()), 60);
    REQUIRE(browser.wait_for(s, std::string(ready) + " && document.getElementById('status').textContent.includes('kob.ns')", 180));
    CHECK(browser.eval(s, "document.getElementById('headline').title") == site["headline"]);
    CHECK(site["trace"]["request"]["user_motion"] == true);
    // Its figure claims no class's curve: the limit line, the record's own response curve over
    // T_eq and the record's point.
    CHECK(browser.eval(s, "document.querySelector('#figure svg').textContent.includes('G1 L1')") == false);
    CHECK(browser.eval(s, "document.querySelectorAll('#figure svg circle[r=\"7\"]').length") == 1);
    CHECK(browser.eval(s, "document.querySelector('#figure svg').textContent.includes('観測記録 kob.ns')") == true);
    CHECK(browser.eval(s, "document.querySelectorAll('#figure svg [stroke=\"#6A3D9A\"]').length").get<int>() >= 1);
    // The curve is the record's response: at the check's T_eq it is the check's response SI
    // (the API answer the page draws, as JSON).
    const auto nj = api.Post("/api/nomogram",
                             json{{"editions", {other}}, {"level", "L1"}, {"class_curves", false}, {"motion", text},
                                  {"motion_name", "kob.ns"}, {"motion_units", "gal"}, {"format", "json"}}
                                 .dump(),
                             "application/json");
    REQUIRE(nj);
    INFO(nj->body.substr(0, 400));
    REQUIRE(nj->status == 200);
    const json nom = json::parse(nj->body);
    REQUIRE(nom["responses"].size() == 1);
    CHECK(nom["responses"][0]["site_records"] == true);
    CHECK(nom["responses"][0]["motion_labels"] == json::array({"kob.ns"}));
    bool at_teq = false;
    for (std::size_t i = 0; i < nom["responses"][0]["teq"].size(); ++i)
      if (std::abs(nom["responses"][0]["teq"][i].get<double>() - 1.2) < 1e-9) {
        at_teq = true;
        CHECK(nom["responses"][0]["combined"][i].get<double>() ==
              Approx(site["trace"]["verdict"]["response"].get<double>()).epsilon(1e-9));
      }
    CHECK(at_teq);
  }

  // A compared edition of the calibrated Japanese-type car: its row carries the car's calibration
  // label, as the check's summary does (never read as the printed standard's), in both languages,
  // on a phone without horizontal scroll.
  {
    const std::string jp = "rtri-2006-si-envelope-japanese-type";
    browser.call("Emulation.setDeviceMetricsOverride",
                 {{"width", 360}, {"height", screen}, {"deviceScaleFactor", 1}, {"mobile", false}}, s);
    for (const std::string page_lang : {"en", "ja"}) {
      INFO(page_lang);
      const json cmp = headline_of({{"ground_class", "G3"}, {"teq_s", 0.8}, {"edition", jp}, {"lang", page_lang}});
      const std::string label = page_lang == "ja" ? "公表された挙動に合わせて較正した値で、メーカーのデータではない"
                                                  : "calibrated to published behaviour, not a manufacturer's data";
      REQUIRE(cmp["edition_title"].get<std::string>().find(label) != std::string::npos);
      CHECK(cmp["summary"].get<std::string>().find(label) != std::string::npos);
      browser.call("Page.navigate", {{"url", fmt::format("http://127.0.0.1:{}/?teq=0.8&ground=G3&lang={}&edition="
                                                         "rtri-2006-si-design-multibody,{}&w=jp-{}",
                                                         fx.port, page_lang, jp, page_lang)}}, s);
      const std::string row = fmt::format("document.querySelector('#comparison-table tr[data-title-of=\"{}\"]')", jp);
      REQUIRE(browser.wait_for(s, fmt::format("location.search.endsWith('w=jp-{}') && {} && !!{}", page_lang, ready, row),
                               180));
      CHECK(browser.eval(s, row + ".textContent") == cmp["edition_title"]);
      CHECK(browser.eval(s, "document.documentElement.scrollWidth <= window.innerWidth") == true);
    }
  }

  // Editions that name no vehicle (the test fixtures): no vehicle field, as the summary has no
  // vehicle line; a compared one's row says "none".
  auto o = ServeFixture::default_options();
  o.engine.provisions_dir = runsafe::test::source_path("tests/data/editions");
  ServeFixture plain(o);
  auto plain_api = plain.client();
  const auto pr = plain_api.Post("/api/check?view=summary", R"({"ground_class": "G3", "teq_s": 0.8})", "application/json");
  REQUIRE(pr);
  const json p = json::parse(pr->body);
  REQUIRE(p.contains("trace"));
  CHECK(p["vehicle"] == "");
  CHECK(p["summary"].get<std::string>().find("vehicle model") == std::string::npos);
  browser.call("Page.navigate", {{"url", fmt::format("http://127.0.0.1:{}/?teq=0.8&ground=G3&edition=fixture-si-envelope,fixture-pv-table", plain.port)}}, s);
  REQUIRE(browser.wait_for(s, fmt::format("location.port === '{}' && {} && !!document.querySelector('#comparison-table tr[data-edition]')",
                                          plain.port, ready), 180));
  CHECK(browser.eval(s, "document.getElementById('headline').title") == p["headline"]);
  CHECK(browser.eval(s, "document.getElementById('vehicle-line') === null") == true);
  CHECK(browser.eval(s, "document.querySelector('#comparison-table tr[data-edition=\"fixture-pv-table\"] td.vehicle').textContent") ==
        "none");
}

TEST_CASE("the Japanese report in headless Chromium: every heading Japanese, no glyph falls back to a box",
          "[report][chromium]") {
  RUNSAFE_SKIP_UNLESS(std::filesystem::exists(kChromium),
                      "/usr/bin/chromium is absent (scripts/test.sh installs it): the report is not rendered");
  const auto dir = runsafe::test::temp_dir("report-ja");
  const runsafe::test::RemoveWhenDone cleanup{dir};
  const auto trace = dir / "t.json", html = dir / "r.html";
  const std::string data = fmt::format("--builtin-plugins --provisions '{}' --ground-dir '{}'",
                                       runsafe::test::source_path("provisions").string(),
                                       runsafe::test::source_path("ground_classes").string());
  auto r = runsafe::test::run(fmt::format("{} check --ground G3 --teq 0.8 --json '{}' -q {}", runsafe::test::cli(),
                                          trace.string(), data));
  REQUIRE(r.code <= 1);
  r = runsafe::test::run(fmt::format("{} report '{}' --lang ja --html '{}' -q {}", runsafe::test::cli(), trace.string(),
                                     html.string(), data));
  INFO(r.out);
  REQUIRE(r.code == 0);
  runsafe::test::Chromium browser(kChromium, dir / "profile", 1200, 1600);
  const std::string s = browser.open("file://" + html.string());
  // Loaded: the report's own content (not the blank page before the navigation).
  REQUIRE(browser.wait_for(s, "document.readyState === 'complete' && !!document.querySelector('table.steps')", 120));
  const json g = browser.eval(s, kGlyphCheck);
  INFO(g.dump());
  REQUIRE(g["same"] == true);     // the renderer has one box for every missing glyph
  REQUIRE(g["control"] == true);  // and the check finds it
  CHECK(g["checked"].get<int>() > 50);
  CHECK(g["boxes"] == json::array());
  // Headings, table heads, step names and the figure's axis in Japanese.
  CHECK(browser.eval(s, R"(Array.from(document.querySelectorAll('h1, h2, th')).map((e) => e.textContent)
        .filter((t) => /^[\x00-\x7F]*$/.test(t) && !/^(#|SHA-256)$/.test(t.trim())))") == json::array());
  CHECK(browser.eval(s, R"(Array.from(document.querySelectorAll('table.steps td.nw')).map((e) => e.textContent)
        .filter((t) => /^[\x00-\x7F]*$/.test(t)))") == json::array());
  CHECK(browser.eval(s, "document.querySelector('svg').textContent.includes('等価固有周期')") == true);
  // The step table breaks no word: the step names stay on one line.
  CHECK(browser.eval(s, R"(Array.from(document.querySelectorAll('table.steps td.nw')).every((e) => {
        const r = document.createRange(); r.selectNodeContents(e); return r.getClientRects().length === 1; }))") == true);
  CHECK(browser.eval(s, kWordsFit) == json::array());
  // The English report at A4 print width (186 mm = 703 px): no word of the step table is broken.
  const auto en = dir / "en.html";
  r = runsafe::test::run(fmt::format("{} report '{}' --html '{}' -q --no-figure {}", runsafe::test::cli(), trace.string(),
                                     en.string(), data));
  REQUIRE(r.code == 0);
  runsafe::test::Chromium narrow(kChromium, dir / "profile-a4", 703, 1000);
  const std::string e = narrow.open("file://" + en.string());
  REQUIRE(narrow.wait_for(e, "document.readyState === 'complete' && !!document.querySelector('table.steps')", 120));
  CHECK(narrow.eval(e, kWordsFit) == json::array());
  CHECK(narrow.eval(e, "document.documentElement.scrollWidth <= window.innerWidth") == true);
}
