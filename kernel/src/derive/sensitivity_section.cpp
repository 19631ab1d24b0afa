// The derivation report's "Sensitivity to the car's assumptions" section (`runsafe derive
// --sensitivity`): the Table section of a study written by scripts/sensitivity-report.py, copied
// with the study's name and SHA-256, and a link to its figure. Nothing of the study is recomputed.
#include <fmt/format.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>

#include "runsafe/derive.hpp"
#include "runsafe/error.hpp"
#include "runsafe/hash.hpp"

namespace runsafe {
namespace {

std::string first_cell(const std::string& row) {
  const auto a = row.find_first_not_of("| ");
  const auto b = row.find('|', a == std::string::npos ? row.size() : a);
  if (a == std::string::npos || b == std::string::npos) return {};
  std::string c = row.substr(a, b - a);
  while (!c.empty() && c.back() == ' ') c.pop_back();
  return c;
}

}  // namespace

DeriveSensitivity load_sensitivity_study(const std::filesystem::path& file, const std::filesystem::path& report) {
  namespace fs = std::filesystem;
  const std::string what = "--sensitivity " + file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot read the file", what));
  const std::string text(std::istreambuf_iterator<char>(in), {});
  const std::string expected =
      "expected a sensitivity study written by scripts/sensitivity-report.py (a \"## Table\" section with a "
      "table whose rows are the baseline and its variants)";

  DeriveSensitivity s;
  s.file = file.generic_string();
  s.sha256 = sha256_hex(text);
  std::istringstream lines(text);
  std::string line, baseline_line;
  std::vector<std::string> section;
  std::size_t n = 0, table_line = 0;
  bool in_table = false;
  while (std::getline(lines, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind("## ", 0) == 0) {
      if (in_table) break;
      in_table = line == "## Table";
      if (in_table) table_line = n;
      continue;
    }
    if (line.rfind("- baseline:", 0) == 0 && baseline_line.empty()) baseline_line = line;
    if (in_table && line.rfind("![", 0) != 0) section.push_back(line);  // the figure is linked apart
  }
  if (table_line == 0) throw Error(fmt::format("{}: no \"## Table\" section; {}", what, expected));
  while (!section.empty() && section.back().empty()) section.pop_back();
  while (!section.empty() && section.front().empty()) section.erase(section.begin());

  // the table: a header row, a |---| row, then a baseline row and at least one variant row
  std::vector<std::string> rows;
  for (const auto& l : section)
    if (l.rfind("|", 0) == 0) rows.push_back(l);
  bool baseline = false;
  for (std::size_t i = 2; i < rows.size(); ++i) {
    const std::string c = first_cell(rows[i]);
    if (c == "baseline")
      baseline = true;
    else if (!c.empty())
      s.variants.push_back(c);
  }
  if (rows.size() < 4 || rows[1].rfind("|---", 0) != 0 || !baseline || s.variants.empty())
    throw Error(fmt::format("{} line {}: the \"## Table\" section holds no table with a baseline row and a "
                            "variant row; {}",
                            what, table_line, expected));
  for (const auto& l : section) s.table += l + "\n";

  static const std::regex grid(R"(--teq-min (\S+) --teq-max (\S+) --teq-step (\S+))");
  std::smatch g;
  if (!std::regex_search(baseline_line, g, grid))
    throw Error(fmt::format("{}: no \"- baseline:\" line with its run's T_eq grid (--teq-min, --teq-max, "
                            "--teq-step); {}",
                            what, expected));
  s.grid = fmt::format("{}-{} s, step {} s", g[1].str(), g[2].str(), g[3].str());
  static const std::regex command("`(runsafe derive [^`]*)`");
  std::smatch c;
  if (std::regex_search(baseline_line, c, command)) s.baseline_command = c[1].str();

  fs::path svg = file;
  svg.replace_extension(".svg");
  std::error_code ec;
  if (!fs::is_regular_file(svg, ec))
    throw Error(fmt::format("{}: its figure {} does not exist (the study's .md and .svg are written together)",
                            what, svg.generic_string()));
  const fs::path from = fs::absolute(report).lexically_normal().parent_path();
  s.figure = fs::absolute(svg).lexically_normal().lexically_relative(from).generic_string();
  s.figure_sha256 = sha256_file(svg);
  return s;
}

std::string sensitivity_report_section(const DeriveSensitivity& st, double edition_teq_step,
                                       const std::string& index) {
  std::string variants;
  for (std::size_t i = 0; i < st.variants.size(); ++i)
    variants += (i == 0 ? "" : i + 1 == st.variants.size() ? " and " : ", ") + st.variants[i];
  std::string s = "\n## Sensitivity to the car's assumptions\n\n";
  s += fmt::format(
      "How far the car's least certain assumptions move SI_L (envelope and design curve): the Table section of "
      "the study `{}` (SHA-256 {}), copied unchanged, and its figure (SHA-256 {}); the numbers are the study's, "
      "not recomputed by this derivation. ",
      st.file, st.sha256, st.figure_sha256);
  s += fmt::format(
      "The study is on a T_eq grid of {} (this edition: step {:g} s), with the motion set and car of this "
      "edition as its baseline, and holds {} variant{}, each changing one vehicle parameter: {}.{}\n\n",
      st.grid, edition_teq_step, st.variants.size(), st.variants.size() == 1 ? "" : "s", variants,
      index == "PV" ? " It varies SI_L only; this edition's PV_L was not varied." : "");
  s += st.table;
  s += fmt::format("\n![SI_L envelope and design curve per variant (the sensitivity study)]({})\n", st.figure);
  return s;
}

}  // namespace runsafe
