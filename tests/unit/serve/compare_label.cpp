// Over HTTP, a verdict of an edition of the calibrated Japanese-type car carries the car's label
// where it is shown, as `runsafe check` and `compare` do: /api/compare's traces name the edition's
// title, and the summary view (the page's verdict and comparison column) gives it in the page's
// language, in the words of the check's summary (cli::verdict_edition_title()).
#include <catch2/catch.hpp>
#include <fmt/format.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include "serve/serve_test_support.hpp"

using nlohmann::json;
using runsafe::test::ServeFixture;

TEST_CASE("/api/compare and the summary view carry the calibrated car's label", "[serve][compare]") {
  ServeFixture fx;
  auto api = fx.client();
  const std::string en = "calibrated to published behaviour, not a manufacturer's data";
  const std::string ja = "公表された挙動に合わせて較正した値で、メーカーのデータではない";
  const auto cr = api.Post("/api/compare", R"({"ground_class": "G3", "teq_s": 0.8})", "application/json");
  REQUIRE(cr);
  INFO(cr->body.substr(0, 2000));
  REQUIRE(cr->status == 200);
  std::size_t labelled = 0;
  for (const auto& t : json::parse(cr->body)) {
    if (t["edition"].value("vehicle", "").find("shinkansen-200-type") == std::string::npos) continue;
    ++labelled;
    CHECK_THAT(t["edition"]["title"].get<std::string>(), Catch::Contains(en));
  }
  CHECK(labelled >= 5);  // the five Japanese-type editions

  for (const auto& [lang, label] : {std::pair{std::string("en"), en}, std::pair{std::string("ja"), ja}}) {
    INFO(lang);
    const json req = {{"ground_class", "G3"}, {"teq_s", 0.8}, {"edition", "rtri-2006-si-design-japanese-type"},
                      {"lang", lang}};
    const auto r = api.Post("/api/check?view=summary", req.dump(), "application/json");
    REQUIRE(r);
    const json s = json::parse(r->body);
    REQUIRE(s.contains("edition_title"));
    CHECK_THAT(s["edition_title"].get<std::string>(), Catch::Contains(label));
    // The same words as the summary's edition line.
    CHECK_THAT(s["summary"].get<std::string>(), Catch::Contains(" — " + s["edition_title"].get<std::string>() + "\n"));
  }
}
