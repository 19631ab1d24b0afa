// runsafe serve (serve/, docs/http-api.md): a server started by the test on a free loopback port.
// This file: the page in headless Chromium (T_eq and ground class changed, the verdict read, the
// drawn check point moves).
#include <catch2/catch.hpp>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <future>
#include <iostream>
#include <mutex>
#include <thread>

#include "report_fixture.hpp"
#include "runsafe/summary.hpp"
#include "runsafe/serve/server.hpp"
#include "serve/chromium_driver.hpp"
#include "serve/serve_test_support.hpp"
#include "serve_cli.hpp"

using nlohmann::json;
using runsafe::serve::ServerOptions;
using runsafe::test::ServeFixture;

namespace {

// The drawn check point of the page's figure: the SVG circle of radius 7 (figure.cpp), its
// centre in CSS pixels of the viewport.
const char* kMarkCentre = R"(( () => {
  const c = document.querySelector('#figure svg circle[r="7"]');
  if (!c) return null;
  const b = c.getBoundingClientRect();
  return [b.left + b.width / 2, b.top + b.height / 2];
})())";

bool red_near(const runsafe::test::Image& img, double x, double y) {
  // the mark's fill #D55E00 (Okabe-Ito vermillion)
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const auto p = img.at(static_cast<int>(x) + dx, static_cast<int>(y) + dy);
      if (std::abs(p[0] - 213) < 30 && std::abs(p[1] - 94) < 30 && std::abs(p[2] - 0) < 30) return true;
    }
  return false;
}

}  // namespace

TEST_CASE("the page in headless Chromium: change T_eq and ground class, read the verdict, the drawn point moves",
          "[serve][chromium]") {
  const char* chromium = "/usr/bin/chromium";
  RUNSAFE_SKIP_UNLESS(std::filesystem::exists(chromium),
                      "/usr/bin/chromium is absent (scripts/test.sh installs it): the page is not checked");
  ServeFixture fx;
  auto api = fx.client();
  const auto dir = runsafe::test::temp_dir("serve-page");
  const runsafe::test::RemoveWhenDone cleanup{dir};
  runsafe::test::Chromium browser(chromium, dir / "profile", 1280, 1500);
  const std::string s = browser.open(fmt::format("http://127.0.0.1:{}/?teq=0.5&ground=G3", fx.port));
  const char* ready = "!!document.body && document.body.dataset.state === 'ready'";
  // Ready, and showing the result of this request (not the previous one).
  auto shown = [&](const std::string& ground, const std::string& teq) {
    return fmt::format("!!document.body && document.body.dataset.state === 'ready' && "
                       "document.getElementById('status').textContent"
                       ".startsWith('T_eq {} s, {} ')", teq, ground);
  };
  REQUIRE(browser.wait_for(s, ready, 180));

  // What the page says is what the API says for the same request (the CLI's words).
  auto expect = [&](const std::string& ground, double teq) {
    const json req = {{"ground_class", ground}, {"teq_s", teq}};
    const auto r = api.Post("/api/check?view=summary", req.dump(), "application/json");
    REQUIRE(r);
    const json j = json::parse(r->body);
    INFO(ground << " " << teq);
    // The CLI's verdict line is the headline's title; its text is the word (and "indicative"),
    // the reasons stand once, in the box below.
    CHECK(browser.eval(s, "document.getElementById('headline').title") == j["headline"].get<std::string>());
    const std::string word = runsafe::verdict_word(j["trace"]["verdict"]["status"].get<std::string>());
    CHECK(browser.eval(s, "document.getElementById('headline').textContent") ==
          "verdict: " + word + (j["trace"]["verdict"]["indicative"].get<bool>() ? " (indicative)" : ""));
    CHECK(browser.eval(s, "document.getElementById('verdict-word').textContent") == word);
    CHECK(browser.eval(s, "document.getElementById('teq').value").get<std::string>() == fmt::format("{}", teq));
    if (j["trace"]["verdict"]["indicative"].get<bool>())
      for (const auto& reason : j["indicative_reasons"]) {
        const std::string box = browser.eval(s, "document.getElementById('indicative').textContent");
        CHECK(box.find("Indicative") == 0);
        CHECK(box.find(reason.get<std::string>()) != std::string::npos);
      }
    CHECK(browser.eval(s, "document.getElementById('governing').textContent").get<std::string>().find(
              j["governing_motion"]["label"].get<std::string>()) != std::string::npos);
  };
  expect("G3", 0.5);
  const json p1 = browser.eval(s, kMarkCentre);
  REQUIRE(p1.is_array());
  const auto shot1 = runsafe::test::decode_png(browser.screenshot(s));
  CHECK(red_near(shot1, p1[0], p1[1]));  // the point is drawn where the DOM says

  // Type a new T_eq (the input's change event, as after typing and Enter).
  browser.eval(s, "(() => { const e = document.getElementById('teq'); e.value = '1.6'; "
                  "e.dispatchEvent(new Event('change')); return true; })()");
  REQUIRE(browser.wait_for(s, shown("G3", "1.6"), 180));
  expect("G3", 1.6);
  const json p2 = browser.eval(s, kMarkCentre);
  REQUIRE(p2.is_array());
  CHECK(p2[0].get<double>() > p1[0].get<double>() + 100);  // 0.5 s → 1.6 s: to the right
  const auto shot2 = runsafe::test::decode_png(browser.screenshot(s));
  CHECK(red_near(shot2, p2[0], p2[1]));
  CHECK(!red_near(shot2, p1[0], p1[1]));  // and no longer where it was

  // Another ground class: a new curve, the point at another height.
  browser.eval(s, "(() => { const e = document.getElementById('ground'); e.value = 'G1'; "
                  "e.dispatchEvent(new Event('change')); return true; })()");
  REQUIRE(browser.wait_for(s, shown("G1", "1.6"), 180));
  expect("G1", 1.6);
  const json p3 = browser.eval(s, kMarkCentre);
  REQUIRE(p3.is_array());
  CHECK(p3[1].get<double>() != p2[1].get<double>());
  const auto shot3 = runsafe::test::decode_png(browser.screenshot(s));
  CHECK(red_near(shot3, p3[0], p3[1]));

  // Drag: the slider's input events (one request after the pause).
  browser.eval(s, "(() => { const e = document.getElementById('teq-range'); for (const v of ['1.0', '0.9', '0.8']) "
                  "{ e.value = v; e.dispatchEvent(new Event('input')); } return true; })()");
  REQUIRE(browser.wait_for(s, shown("G1", "0.8"), 180));
  expect("G1", 0.8);
  // The downloads: what the buttons hand to the browser is the CLI's trace and the CLI's report.
  auto download = [&](const std::string& button) {
    return browser.eval(s, fmt::format(R"((async () => {{
      window.__dl = null;
      let blob = null;
      const click = HTMLAnchorElement.prototype.click, url = URL.createObjectURL;
      URL.createObjectURL = (b) => {{ blob = b; return url(b); }};
      HTMLAnchorElement.prototype.click = function () {{ window.__dl = {{name: this.download}}; }};
      document.getElementById('{}').click();
      for (let i = 0; i < 3000 && !window.__dl; ++i) await new Promise((r) => setTimeout(r, 50));
      HTMLAnchorElement.prototype.click = click;
      URL.createObjectURL = url;
      if (!window.__dl || !blob) return null;
      return {{name: window.__dl.name, text: await blob.text()}};
    }})())", button), 240);
  };
  const auto trace_file = dir / "t.json";
  REQUIRE(cli(fmt::format("check --ground G1 --teq 0.8 --json '{}' -q", trace_file.string())).code <= 2);
  const json t = download("dl-trace");
  REQUIRE(t.is_object());
  CHECK(t["name"] == "runsafe-trace.json");
  CHECK(t["text"] == runsafe::test::read_file(trace_file));
  const json h = download("dl-report");
  REQUIRE(h.is_object());
  CHECK(h["name"] == "runsafe-report.html");
  CHECK(h["text"] == cli(fmt::format("report '{}' --ground G1 --html - -q", trace_file.string())).out);
}

