// The language of the server's answers: a request's "lang" decides; without one, the server's
// `--lang` (ServerOptions::lang) does, and the page takes it when its address has no ?lang=.
// /api/compare takes "lang" as /api/check does: its summary view gives the words of
// `runsafe compare --lang` (verdict word, headline, title, reasons); its traces never change.
#include <fmt/format.h>
#include <httplib.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "runsafe/summary.hpp"
#include "serve/serve_cli.hpp"
#include "serve/serve_test_support.hpp"

using nlohmann::json;
using runsafe::test::ServeFixture;

namespace {

json post(httplib::Client& api, const std::string& path, const json& body, int status = 200) {
  const auto r = api.Post(path.c_str(), body.dump(), "application/json");
  REQUIRE(r);
  INFO(path << " " << body.dump() << "\n" << r->body.substr(0, 2000));
  REQUIRE(r->status == status);
  return json::parse(r->body);
}

}  // namespace

TEST_CASE("/api/compare?view=summary: the rows' words in the request's lang, the traces the same",
          "[serve][compare]") {
  ServeFixture fx;
  auto api = fx.client();
  const json base = {{"ground_class", "G3"}, {"teq_s", 0.8}};
  const json traces = post(api, "/api/compare", base);
  json ja_req = base;
  ja_req["lang"] = "ja";
  // Without the summary view "lang" is accepted and the answer is the list of traces, unchanged.
  CHECK(post(api, "/api/compare", ja_req) == traces);
  const json en = post(api, "/api/compare?view=summary", base);
  const json ja = post(api, "/api/compare?view=summary", ja_req);
  CHECK(en["traces"] == traces);
  CHECK(ja["traces"] == traces);
  REQUIRE(ja["rows"].size() == traces.size());
  std::size_t fails = 0;
  for (std::size_t i = 0; i < traces.size(); ++i) {
    const json& e = en["rows"][i];
    const json& j = ja["rows"][i];
    INFO(e.dump());
    CHECK(e["edition"] == traces[i]["request"]["edition"]);
    CHECK(j["edition"] == e["edition"]);
    CHECK(j["status"] == e["status"]);
    const std::string status = e["status"];
    CHECK(e["verdict"] == runsafe::verdict_word(status, runsafe::Language::en));
    CHECK(j["verdict"] == runsafe::verdict_word(status, runsafe::Language::ja));
    if (status == "fail") {
      ++fails;
      CHECK(e["verdict"] == "FAIL");
      CHECK(j["verdict"] == "不合格");
    }
    CHECK_THAT(j["headline"].get<std::string>(),
               Catch::StartsWith(j["verdict"].get<std::string>()));
    CHECK(j["edition_title"] != e["edition_title"]);
    CHECK(e["edition_title"] == traces[i]["edition"]["title"]);
    REQUIRE(j["indicative_reasons"].size() == e["indicative_reasons"].size());
    for (std::size_t k = 0; k < j["indicative_reasons"].size(); ++k)
      CHECK(j["indicative_reasons"][k] != e["indicative_reasons"][k]);
  }
  CHECK(fails > 0);
  // A language that is not en or ja is a usage error naming the field, as for /api/check.
  json bad = base;
  bad["lang"] = "fr";
  const json err = post(api, "/api/compare?view=summary", bad, 400);
  CHECK(err["error"]["class"] == "usage");
  CHECK_THAT(err["error"]["message"].get<std::string>(), Catch::Contains("fr"));
  const auto view = api.Post("/api/compare?view=rows", base.dump(), "application/json");
  REQUIRE(view);
  CHECK(view->status == 400);
}

TEST_CASE("serve --lang ja: the default of answers and page, a request's lang still decides",
          "[serve][compare]") {
  auto o = ServeFixture::default_options();
  o.lang = runsafe::Language::ja;
  ServeFixture ja_server(o);
  ServeFixture en_server;
  auto ja_api = ja_server.client();
  auto en_api = en_server.client();
  const json check = {{"ground_class", "G3"}, {"teq_s", 0.8}, {"edition", "rtri-2006-si-envelope"}};
  // No lang in the request: the server's.
  const json s_ja = post(ja_api, "/api/check?view=summary", check);
  const json s_en = post(en_api, "/api/check?view=summary", check);
  CHECK_THAT(s_ja["headline"].get<std::string>(), Catch::StartsWith("不合格"));
  CHECK_THAT(s_en["headline"].get<std::string>(), Catch::StartsWith("FAIL"));
  CHECK(s_ja["trace"] == s_en["trace"]);
  // The request's lang decides over the server's.
  json asked_en = check;
  asked_en["lang"] = "en";
  CHECK(post(ja_api, "/api/check?view=summary", asked_en)["headline"] == s_en["headline"]);
  json asked_ja = check;
  asked_ja["lang"] = "ja";
  CHECK(post(en_api, "/api/check?view=summary", asked_ja)["headline"] == s_ja["headline"]);
  // /api/compare's summary view and the nomogram's figure follow the same rule.
  const json c_ja =
      post(ja_api, "/api/compare?view=summary", {{"ground_class", "G3"}, {"teq_s", 0.8}});
  CHECK(c_ja["rows"][0]["verdict"] ==
        runsafe::verdict_word(c_ja["rows"][0]["status"], runsafe::Language::ja));
  const json nomo = {{"editions", {"rtri-2006-si-envelope"}},
                     {"ground_classes", {"G3"}},
                     {"format", "svg"},
                     {"mark", "0.8,100"}};
  const auto svg_ja = ja_api.Post("/api/nomogram", nomo.dump(), "application/json");
  const auto svg_en = en_api.Post("/api/nomogram", nomo.dump(), "application/json");
  REQUIRE(svg_ja);
  REQUIRE(svg_en);
  CHECK_THAT(svg_ja->body, Catch::Contains("照査点"));
  CHECK_THAT(svg_en->body, !Catch::Contains("照査点") && Catch::Contains("check point"));
  // The page: <html lang> is the server's language (its script takes it when there is no ?lang=).
  const auto page_ja = ja_api.Get("/");
  const auto page_en = en_api.Get("/");
  REQUIRE(page_ja);
  REQUIRE(page_en);
  CHECK_THAT(page_ja->body, Catch::Contains("<html lang=\"ja\">"));
  CHECK_THAT(page_en->body, Catch::Contains("<html lang=\"en\">"));
  CHECK_THAT(page_en->body, Catch::Contains("q.get(\"lang\") || document.documentElement.lang"));
}

TEST_CASE("runsafe serve --lang ja: its log in Japanese, the page in Japanese by default",
          "[serve][cli]") {
  CliServer server("--lang ja");
  std::string text = server.wait_for("Ctrl-C", 600);
  INFO(text);
  // The URL line as in English (tools read the port from it), the rest in Japanese.
  const int port = CliServer::port_of(text);
  CHECK_THAT(
      text,
      Catch::Contains("\n  127.0.0.1 で待ち受け（ループバック）：このマシンからだけ接続できる") &&
          Catch::Contains("\n  ワーカー 1、待ちは最大 64；") && !Catch::Contains("bound to"));
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(60, 0);
  const auto page = c.Get("/");
  REQUIRE(page);
  CHECK_THAT(page->body, Catch::Contains("<html lang=\"ja\">"));
  const auto r =
      c.Post("/api/check?view=summary",
             R"({"ground_class": "G3", "teq_s": 0.8, "edition": "rtri-2006-si-envelope"})",
             "application/json");
  REQUIRE(r);
  CHECK_THAT(json::parse(r->body)["headline"].get<std::string>(), Catch::StartsWith("不合格"));
  server.stop();
  text = server.wait_for("停止；", 300);
  CHECK_THAT(text, Catch::EndsWith(
                       "runsafe serve：停止；処理中の要求はすべて停止猶予 5 s 以内に終わった\n"));
}
