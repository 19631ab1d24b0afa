// The text of a figure (see runsafe/figure.hpp): a width model of DejaVu Sans, text boxes, line
// wrapping, XML escaping.
#include "runsafe/figure.hpp"

#include <string>
#include <vector>

namespace runsafe::figure {

namespace {

// DejaVu Sans advance widths (em) of U+0020..U+007E, from the font's hmtx table (2.37): one row
// per character, {regular, bold}.
struct Advance {
  double regular, bold;
};
constexpr Advance kAdvance[95] = {
    {0.318, 0.348}, {0.401, 0.456}, {0.460, 0.521}, {0.838, 0.838}, {0.636, 0.696}, {0.950, 1.002},
    {0.780, 0.872}, {0.275, 0.306}, {0.390, 0.457}, {0.390, 0.457}, {0.500, 0.523}, {0.838, 0.838},
    {0.318, 0.380}, {0.361, 0.415}, {0.318, 0.380}, {0.337, 0.365}, {0.636, 0.696}, {0.636, 0.696},
    {0.636, 0.696}, {0.636, 0.696}, {0.636, 0.696}, {0.636, 0.696}, {0.636, 0.696}, {0.636, 0.696},
    {0.636, 0.696}, {0.636, 0.696}, {0.337, 0.400}, {0.337, 0.400}, {0.838, 0.838}, {0.838, 0.838},
    {0.838, 0.838}, {0.531, 0.580}, {1.000, 1.000}, {0.684, 0.774}, {0.686, 0.762}, {0.698, 0.734},
    {0.770, 0.830}, {0.632, 0.683}, {0.575, 0.683}, {0.775, 0.821}, {0.752, 0.837}, {0.295, 0.372},
    {0.295, 0.372}, {0.656, 0.775}, {0.557, 0.637}, {0.863, 0.995}, {0.748, 0.837}, {0.787, 0.850},
    {0.603, 0.733}, {0.787, 0.850}, {0.695, 0.770}, {0.635, 0.720}, {0.611, 0.682}, {0.732, 0.812},
    {0.684, 0.774}, {0.989, 1.103}, {0.685, 0.771}, {0.611, 0.724}, {0.685, 0.725}, {0.390, 0.457},
    {0.337, 0.365}, {0.390, 0.457}, {0.838, 0.838}, {0.500, 0.500}, {0.500, 0.500}, {0.613, 0.675},
    {0.635, 0.716}, {0.550, 0.593}, {0.635, 0.716}, {0.615, 0.678}, {0.352, 0.435}, {0.635, 0.716},
    {0.634, 0.712}, {0.278, 0.343}, {0.278, 0.343}, {0.579, 0.665}, {0.278, 0.343}, {0.974, 1.042},
    {0.634, 0.712}, {0.612, 0.687}, {0.635, 0.716}, {0.635, 0.716}, {0.411, 0.493}, {0.521, 0.595},
    {0.392, 0.478}, {0.634, 0.712}, {0.592, 0.652}, {0.818, 0.924}, {0.592, 0.645}, {0.592, 0.652},
    {0.525, 0.582}, {0.636, 0.712}, {0.337, 0.365}, {0.636, 0.712}, {0.838, 0.838}};

// Decodes one UTF-8 code point at s[i] (advancing i); invalid bytes count as one character.
char32_t next_cp(std::string_view s, std::size_t& i) {
  const auto b = static_cast<unsigned char>(s[i]);
  int n = b < 0x80 ? 0 : (b >> 5) == 6 ? 1 : (b >> 4) == 14 ? 2 : (b >> 3) == 30 ? 3 : -1;
  if (n <= 0 || i + static_cast<std::size_t>(n) >= s.size() + (n > 0 ? 0 : 1)) {
    ++i;
    return n == 0 ? b : 0xFFFD;
  }
  char32_t c = b & (0x3F >> n);
  for (int k = 1; k <= n; ++k) c = (c << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
  i += static_cast<std::size_t>(n) + 1;
  return c;
}

bool wide(char32_t c) {
  return (c >= 0x1100 && c <= 0x11FF) || (c >= 0x2E80 && c <= 0xA4CF) || (c >= 0xAC00 && c <= 0xD7A3) ||
         (c >= 0xF900 && c <= 0xFAFF) || (c >= 0xFE30 && c <= 0xFE4F) || (c >= 0xFF00 && c <= 0xFF60) ||
         (c >= 0xFFE0 && c <= 0xFFE6);
}

}  // namespace

std::string xml_escape(std::string_view s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&#39;"; break;
      default: o += c;
    }
  }
  return o;
}

double text_width(std::string_view s, double fs, bool bold) {
  double em = 0;
  for (std::size_t i = 0; i < s.size();) {
    const char32_t c = next_cp(s, i);
    if (c >= 0x20 && c < 0x7F)
      em += bold ? kAdvance[c - 0x20].bold : kAdvance[c - 0x20].regular;
    else if (c >= 0x300 && c < 0x370)
      continue;  // combining marks take no advance
    else
      em += 1.0;  // wide characters and the upper bound of the rest (see the header)
  }
  return em * fs;
}

TextBox text_box(std::string_view s, double x, double y, double fs, bool bold, std::string_view anchor,
                 bool rotated) {
  const double w = text_width(s, fs, bold);
  const double a = anchor == "middle" ? w / 2 : anchor == "end" ? w : 0.0;
  // Ascender and descender of DejaVu Sans / Noto Sans CJK: 0.93 and 0.24 em at most; glyphs of
  // the labels used reach 0.8 above and 0.22 below the baseline.
  const double up = 0.8 * fs, down = 0.22 * fs;
  TextBox b;
  b.text = std::string(s);
  if (!rotated) {
    b.x0 = x - a;
    b.x1 = x - a + w;
    b.y0 = y - up;
    b.y1 = y + down;
  } else {  // rotate(-90) about (x, y): the text runs upwards from (x, y + a)
    b.x0 = x - up;
    b.x1 = x + down;
    b.y0 = y + a - w;
    b.y1 = y + a;
  }
  return b;
}

std::vector<std::string> wrap_text(std::string_view s, double max_width, double fs, bool bold) {
  std::vector<std::string> lines;
  max_width += 0.5;  // a text measured to exactly the room it was given fits
  if (text_width(s, fs, bold) <= max_width) {
    lines.emplace_back(s);
    return lines;
  }
  // Break points: after a space (dropped), or before/after a wide character.
  std::string line;
  std::string token;  // an unbreakable run
  auto flush_token = [&](bool space_after) {
    if (token.empty()) return;
    const std::string cand = line.empty() ? token : line + token;
    if (!line.empty() && text_width(cand, fs, bold) > max_width) {
      while (!line.empty() && line.back() == ' ') line.pop_back();
      lines.push_back(line);
      line = token;
    } else {
      line = cand;
    }
    if (space_after) line += ' ';
    token.clear();
  };
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t start = i;
    const char32_t c = next_cp(s, i);
    if (c == ' ') {
      flush_token(true);
    } else if (wide(c)) {
      flush_token(false);
      token.assign(s.substr(start, i - start));
      flush_token(false);
    } else {
      token.append(s.substr(start, i - start));
    }
  }
  flush_token(false);
  while (!line.empty() && line.back() == ' ') line.pop_back();
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace runsafe::figure
