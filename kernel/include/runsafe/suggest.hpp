#pragma once
/// \file suggest.hpp  "Did you mean": the names nearest to a mistyped one by edit distance. One
/// rule for the command line's commands and options (cli/suggest.hpp) and the ids the engine looks
/// up (an unknown edition, EditionCatalog::at).
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace runsafe {

/// Edit distance with adjacent transpositions (optimal string alignment): "chekc" is 1 from "check".
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

/// The candidates nearest to `word` (all at the smallest distance, at most 5), or none when even
/// the nearest is too far to be a typo: at most 1 edit for words up to 4 letters, 2 beyond; a word
/// of 3 letters or more that begins a candidate counts as near ("--lev" → --level). Leading '-'
/// are ignored on both sides (option names).
inline std::vector<std::string> nearest_names(const std::string& word, const std::vector<std::string>& candidates) {
  auto bare = [](const std::string& s) { return s.substr(s.find_first_not_of('-') == std::string::npos ? 0 : s.find_first_not_of('-')); };
  const std::string w = bare(word);
  const std::size_t limit = w.size() <= 4 ? 1 : 2;
  std::size_t best = limit + 1;
  std::vector<std::string> out;
  for (const auto& c : candidates) {
    const std::string b = bare(c);
    std::size_t dist = edit_distance(w, b);
    if (w.size() >= 3 && b.size() > w.size() && b.compare(0, w.size(), w) == 0) dist = std::min<std::size_t>(dist, 1);
    if (dist < best) {
      best = dist;
      out.clear();
    }
    if (dist == best && dist <= limit && std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  }
  if (out.size() > 5) out.resize(5);  // a short prefix of many names: the first few
  return out;
}

/// "a", "a or b", "a, b or c": the names of a suggestion.
inline std::string or_list(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i == 0 ? "" : i + 1 == v.size() ? " or " : ", ") + v[i];
  return s;
}

}  // namespace runsafe
