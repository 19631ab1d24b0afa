#pragma once
// A small driver of headless Chromium over the DevTools protocol on a pipe (--remote-debugging-pipe:
// the browser reads commands on fd 3 and writes answers on fd 4, NUL-separated JSON), enough to
// load a page, run script in it, and take PNG screenshots; and a PNG decoder (zlib) to read their
// pixels. No npm, no network: Debian's chromium only.
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <filesystem>
#include <system_error>
#include <string>
#include <vector>

namespace runsafe::test {

/// Decoded 8-bit RGBA image.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< row-major, 4 bytes a pixel
  /// The pixel at (x, y) as {r, g, b, a}; throws std::out_of_range outside the image.
  std::array<std::uint8_t, 4> at(int x, int y) const;
};

/// Decodes a non-interlaced 8-bit RGB or RGBA PNG (what Chromium writes); throws std::runtime_error.
Image decode_png(const std::string& bytes);

/// Base64 → bytes; throws std::runtime_error on a bad character.
std::string base64_decode(const std::string& text);

/// Removes a browser test's scratch folder when the test ends. Declared before the browsers, it
/// runs after they have stopped: removing the folder while a browser still writes its profile
/// there fails ("Directory not empty").
struct RemoveWhenDone {
  std::filesystem::path dir;
  ~RemoveWhenDone() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

/// One headless Chromium process driven over its DevTools pipe.
class Chromium {
 public:
  /// Starts `exe` with the flags of the report test, a fresh profile in `profile`, the window size
  /// and device scale factor 1. Throws std::runtime_error when it cannot start.
  Chromium(const std::string& exe, const std::filesystem::path& profile, int width, int height);
  ~Chromium();
  Chromium(const Chromium&) = delete;
  Chromium& operator=(const Chromium&) = delete;

  /// Sends a command (to a page when `session` is given) and waits for its answer's "result";
  /// throws std::runtime_error on a protocol error or after `timeout_s`.
  nlohmann::json call(const std::string& method, const nlohmann::json& params = nlohmann::json::object(),
                      const std::string& session = {}, double timeout_s = 60);
  /// Opens `url` in a new page; returns the page's session id.
  std::string open(const std::string& url);
  /// Evaluates `expression` in the page (promises awaited) and returns its value.
  nlohmann::json eval(const std::string& session, const std::string& expression, double timeout_s = 60);
  /// Polls `expression` until it is true or `timeout_s` passes; returns whether it became true.
  bool wait_for(const std::string& session, const std::string& expression, double timeout_s);
  /// A PNG screenshot of the page's viewport.
  std::string screenshot(const std::string& session);
  /// Everything the browser wrote on stderr so far (for messages).
  std::string log() const;

 private:
  int pid_ = -1, to_ = -1, from_ = -1;
  int next_id_ = 1;
  std::string buffer_;
  std::filesystem::path log_file_;
};

}  // namespace runsafe::test
