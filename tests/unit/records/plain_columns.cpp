// Plain-text records as people have them (issue 22 item 7): a CSV with a header row, semicolon or
// tab separators, a chosen column, a declared decimal comma. Each is read correctly, or refused
// with a message that says what was found and how to read it; never read in the wrong column.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <string>
#include <vector>

#include "runsafe/error.hpp"
#include "runsafe/records.hpp"

using runsafe::AccelUnit;
using runsafe::InputError;
using runsafe::Motion;
using runsafe::RecordOptions;

namespace {
// Four samples 0, 1, -2, 0.5 (in the file's unit) at dt 0.01 s in columns laid out by `row`.
std::string table(const std::string& header, const std::string& row_format) {
  std::string s = header.empty() ? "" : header + "\n";
  const double a[] = {0.0, 1.0, -2.0, 0.5};
  for (int i = 0; i < 4; ++i) s += fmt::format(fmt::runtime(row_format), 0.01 * i, a[i], a[i] / 2, a[i] / 4) + "\n";
  return s;
}
std::string error_of(const std::string& text, const RecordOptions& o = {}) {
  try {
    (void)runsafe::parse_record(text, "r.csv", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}
std::vector<double> values(const Motion& m) { return {m.samples().begin(), m.samples().end()}; }
RecordOptions with_unit(AccelUnit u) {
  RecordOptions o;
  o.unit = u;
  return o;
}
}  // namespace

TEST_CASE("plain: a spreadsheet header row is read, with the unit its column name states", "[records]") {
  const Motion m = runsafe::parse_record(table("time_s,acc_m_s2", "{:.2f},{:.4f}"), "r.csv");
  CHECK(m.dt() == Approx(0.01));
  CHECK(m.size() == 4);
  CHECK(m.pga() == Approx(2.0));  // m/s2, from the column name
  CHECK(m.provenance().unit == "m/s2");
  CHECK(m.provenance().unit_origin == "header");
  CHECK_THAT(m.provenance().notes, Catch::Contains("from the column name \"acc_m_s2\" on line 1"));
  // Bracketed units, names with blanks, a tab or a semicolon as the separator.
  CHECK(runsafe::parse_record(table("Time (s),Acceleration (g)", "{:.2f},{:.4f}"), "r.csv").pga() == Approx(2 * 9.80665));
  CHECK(runsafe::parse_record(table("t\tacc [gal]", "{:.2f}\t{:.4f}"), "r.txt").pga() == Approx(0.02));
  CHECK(runsafe::parse_record(table("Zeit;a_cm_s2", "{:.2f};{:.4f}"), "r.csv").pga() == Approx(0.02));
  // "_g" alone is not a unit (ground acceleration?): the unit is asked for, naming the column.
  CHECK_THAT(error_of(table("time,acc_g", "{:.2f},{:.4f}")),
             Catch::Contains("the file states no unit") && Catch::Contains("no unit in the column name \"acc_g\""));
  CHECK(runsafe::parse_record(table("time,acc_g", "{:.2f},{:.4f}"), "r.csv", with_unit(AccelUnit::g)).pga() ==
        Approx(2 * 9.80665));
  // A non-uniform time step is still located on its line (the header row counted).
  CHECK_THAT(error_of("time,acc [gal]\n0,1\n0.01,2\n0.05,3\n"), Catch::Contains("r.csv:3: time step is not uniform"));
}

TEST_CASE("plain: more columns, or a header that does not name a time first, need the column chosen", "[records]") {
  const std::string multi = table("time,ns,ew,ud", "{:.2f},{:.4f},{:.4f},{:.4f}");
  const std::string e = error_of(multi, with_unit(AccelUnit::gal));
  CHECK_THAT(e, Catch::StartsWith("r.csv:1: header row \"time,ns,ew,ud\" found (4 columns)") &&
                    Catch::Contains("choose the acceleration column by its name, e.g. ns"));
  RecordOptions o = with_unit(AccelUnit::gal);
  o.column_name = "ew";
  CHECK(runsafe::parse_record(multi, "r.csv", o).pga() == Approx(0.01));
  o.column_name = "EW";  // names match without regard to case
  CHECK(runsafe::parse_record(multi, "r.csv", o).pga() == Approx(0.01));
  o.column_name.clear();
  runsafe::choose_record_column(o, "4", false, "--column");  // numbers count from 1
  CHECK(o.column == 3);
  CHECK(runsafe::parse_record(multi, "r.csv", o).pga() == Approx(0.005));
  // A time column by name; the acceleration next to it.
  RecordOptions t = with_unit(AccelUnit::gal);
  t.column_name = "ns";
  t.time_column_name = "time";
  CHECK(runsafe::parse_record(multi, "r.csv", t).dt() == Approx(0.01));
  t.column_name = "up";
  CHECK_THAT(error_of(multi, t),
             Catch::Contains("acceleration column \"up\" is not in the header row (its columns: time, ns, ew, ud)"));
  t.column_name = "time";
  CHECK_THAT(error_of(multi, t), Catch::Contains("column 1 is both the time and the acceleration column"));
  // Two columns whose header does not name the first as a time: never guessed to be (t, a).
  CHECK_THAT(error_of(table("acc_ns,acc_ew", "{:.4f},{:.4f}"), with_unit(AccelUnit::gal)),
             Catch::Contains("the first not named as a time") && Catch::Contains("e.g. acc_ns"));
  // Without a header row, more than two columns are refused even with a time step (no silent
  // "last column").
  RecordOptions dt = with_unit(AccelUnit::gal);
  dt.dt = 0.01;
  CHECK_THAT(error_of(table("", "{:.2f} {:.4f} {:.4f}"), dt),
             Catch::Contains("3 columns found") && Catch::Contains("choose the acceleration column by its number (1 to 3)"));
  dt.column_name = "ns";
  CHECK_THAT(error_of(table("", "{:.2f} {:.4f}"), dt), Catch::Contains("requested by name, but the file has no header row"));
  // Numbers from 1; 0, negatives and empty text are refused.
  RecordOptions c;
  CHECK_THROWS_WITH(runsafe::choose_record_column(c, "0", false, "--column"), Catch::Contains("counted from 1"));
  CHECK_THROWS_WITH(runsafe::choose_record_column(c, "-1", true, "--time-column"), Catch::Contains("counted from 1"));
  CHECK_THROWS_AS(runsafe::choose_record_column(c, "", false, "--column"), runsafe::Error);
  runsafe::choose_record_column(c, "acc", false, "--column");
  CHECK(c.column_name == "acc");
}

TEST_CASE("plain: decimal commas are read when declared, refused when not", "[records]") {
  const std::string dot = table("Zeit;Beschleunigung [gal]", "{:.2f};{:.4f}");
  std::string comma = dot;
  for (std::size_t i = comma.find('\n'); i < comma.size(); ++i)
    if (comma[i] == '.') comma[i] = ',';
  CHECK_THAT(error_of(comma), Catch::StartsWith("r.csv:2: decimal commas found (\"0,00;0,0000\"") &&
                                  Catch::Contains("fields separated by ';'") &&
                                  Catch::Contains("read the file with the decimal comma declared"));
  RecordOptions o;
  o.decimal = runsafe::parse_decimal_mark("comma", "--decimal");
  const Motion a = runsafe::parse_record(comma, "r.csv", o);
  const Motion b = runsafe::parse_record(dot, "r.csv");
  CHECK(values(a) == values(b));
  CHECK(a.dt() == b.dt());
  // Tabs and blanks separate fields too; without the declaration, blanks with decimal commas are
  // refused rather than read as four columns.
  std::string tab = comma;
  for (char& ch : tab)
    if (ch == ';') ch = '\t';
  CHECK(values(runsafe::parse_record(tab, "r.txt", o)) == values(b));
  CHECK_THAT(error_of("# acc [gal]\n0,00 1,5\n0,01 2,5\n"), Catch::Contains("decimal commas found"));
  // Declared, but the file separates its fields with commas: the field is named, with the rule.
  CHECK_THAT(error_of("# acc [gal]\n0,00,1,5\n0,01,2,5\n", o),
             Catch::Contains("column 1: expected a finite number") && Catch::Contains("separated by ';', tabs or blanks"));
  // The same with a header row (the usual spreadsheet export): the count mismatch gives the rule too.
  CHECK_THAT(error_of("time_s,acc_gal\n0.00,1.5\n0.01,2.5\n", o),
             Catch::Contains("header row \"time_s,acc_gal\" names 2 columns, but line 2 has 1 field") &&
                 Catch::Contains("separated by ';', tabs or blanks"));
  CHECK_THROWS_WITH(runsafe::parse_decimal_mark("dot", "--decimal"), Catch::Contains("expected comma or point"));
  // Ordinary CSV is untouched: "0.0, 1.0" has no decimal comma.
  CHECK(runsafe::parse_record("# acc [gal]\n0.0, 1.0\n0.01, 2.0\n", "r.csv").pga() == Approx(0.02));
}

TEST_CASE("plain: a JSON file or a line of control characters is named for what it is", "[records]") {
  CHECK_THAT(error_of("{\"dt\": 0.01, \"acc\": [1, 2, 3]}\n"),
             Catch::StartsWith("r.csv:1: the file is JSON, not a record format runsafe reads"));
  CHECK_THAT(error_of("\n\n[1, 2, 3]\n"), Catch::StartsWith("r.csv:3: the file is JSON"));
  RecordOptions o = with_unit(AccelUnit::gal);
  o.dt = 0.01;
  CHECK_THAT(error_of("\x1b[31mtitle\n1\n2\n", o), Catch::Contains("expected numbers or a header row") &&
                                                       Catch::Contains("\\x1B"));
  // A one-column file with a name on top is a header row.
  CHECK(runsafe::parse_record("acc_gal\n1\n2\n", "r.txt", o).pga() == Approx(0.02));
}
