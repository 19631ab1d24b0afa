#include "chromium_driver.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <array>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "test_files.hpp"  // read_file

namespace runsafe::test {

using nlohmann::json;

std::array<std::uint8_t, 4> Image::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height) throw std::out_of_range("pixel outside the image");
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

std::string base64_decode(const std::string& text) {
  std::string out;
  unsigned buf = 0;
  int bits = 0;
  for (char ch : text) {
    int v;
    if (ch >= 'A' && ch <= 'Z') v = ch - 'A';
    else if (ch >= 'a' && ch <= 'z') v = ch - 'a' + 26;
    else if (ch >= '0' && ch <= '9') v = ch - '0' + 52;
    else if (ch == '+') v = 62;
    else if (ch == '/') v = 63;
    else if (ch == '=' || ch == '\n' || ch == '\r') continue;
    else throw std::runtime_error("base64: bad character");
    buf = (buf << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<char>((buf >> bits) & 0xffu));
    }
  }
  return out;
}

namespace {

std::uint32_t be32(const std::string& s, std::size_t at) {
  return (static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at])) << 24) |
         (static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at + 1])) << 16) |
         (static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at + 2])) << 8) |
         static_cast<std::uint32_t>(static_cast<std::uint8_t>(s[at + 3]));
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

}  // namespace

Image decode_png(const std::string& png) {
  static const char sig[] = "\x89PNG\r\n\x1a\n";
  if (png.size() < 8 || png.compare(0, 8, sig, 8) != 0) throw std::runtime_error("png: no PNG signature");
  Image img;
  int channels = 0;
  std::string idat;
  for (std::size_t p = 8; p + 8 <= png.size();) {
    const std::uint32_t len = be32(png, p);
    const std::string type = png.substr(p + 4, 4);
    if (p + 12 + len > png.size()) throw std::runtime_error("png: truncated chunk");
    const std::size_t data = p + 8;
    if (type == "IHDR") {
      img.width = static_cast<int>(be32(png, data));
      img.height = static_cast<int>(be32(png, data + 4));
      const int depth = static_cast<std::uint8_t>(png[data + 8]), colour = static_cast<std::uint8_t>(png[data + 9]);
      const int interlace = static_cast<std::uint8_t>(png[data + 12]);
      if (depth != 8 || (colour != 2 && colour != 6) || interlace != 0)
        throw std::runtime_error("png: only 8-bit RGB/RGBA, non-interlaced");
      channels = colour == 6 ? 4 : 3;
    } else if (type == "IDAT") {
      idat.append(png, data, len);
    } else if (type == "IEND") {
      break;
    }
    p += 12 + len;
  }
  if (channels == 0 || img.width <= 0 || img.height <= 0) throw std::runtime_error("png: no IHDR");
  const std::size_t stride = static_cast<std::size_t>(img.width) * static_cast<std::size_t>(channels);
  std::vector<std::uint8_t> raw((stride + 1) * static_cast<std::size_t>(img.height));
  uLongf raw_len = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &raw_len, reinterpret_cast<const Bytef*>(idat.data()), static_cast<uLong>(idat.size())) != Z_OK ||
      raw_len != raw.size())
    throw std::runtime_error("png: bad image data");
  std::vector<std::uint8_t> cur(stride), prev(stride, 0);
  img.rgba.resize(static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height) * 4);
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t* row = raw.data() + static_cast<std::size_t>(y) * (stride + 1);
    const int filter = row[0];
    for (std::size_t i = 0; i < stride; ++i) {
      const int x = row[1 + i];
      const int a = i >= static_cast<std::size_t>(channels) ? cur[i - static_cast<std::size_t>(channels)] : 0;
      const int b = prev[i];
      const int c = i >= static_cast<std::size_t>(channels) ? prev[i - static_cast<std::size_t>(channels)] : 0;
      int v;
      switch (filter) {
        case 0: v = x; break;
        case 1: v = x + a; break;
        case 2: v = x + b; break;
        case 3: v = x + (a + b) / 2; break;
        case 4: v = x + paeth(a, b, c); break;
        default: throw std::runtime_error("png: bad filter type");
      }
      cur[i] = static_cast<std::uint8_t>(v & 0xff);
    }
    for (int x = 0; x < img.width; ++x) {
      const std::size_t o = (static_cast<std::size_t>(y) * static_cast<std::size_t>(img.width) + static_cast<std::size_t>(x)) * 4;
      const std::size_t s = static_cast<std::size_t>(x) * static_cast<std::size_t>(channels);
      img.rgba[o] = cur[s];
      img.rgba[o + 1] = cur[s + 1];
      img.rgba[o + 2] = cur[s + 2];
      img.rgba[o + 3] = channels == 4 ? cur[s + 3] : 255;
    }
    std::swap(cur, prev);
  }
  return img;
}

Chromium::Chromium(const std::string& exe, const std::filesystem::path& profile, int width, int height) {
  ::signal(SIGPIPE, SIG_IGN);  // a browser that died must fail the test, not kill it
  int to[2], from[2];
  if (::pipe(to) != 0 || ::pipe(from) != 0) throw std::runtime_error("chromium: pipe failed");
  log_file_ = profile.string() + ".log";
  const std::vector<std::string> args = {exe,
                                         "--headless",
                                         "--no-sandbox",
                                         "--disable-gpu",
                                         "--disable-quic",
                                         "--no-first-run",
                                         "--disable-background-networking",
                                         "--disable-component-update",
                                         "--disable-sync",
                                         "--user-data-dir=" + profile.string(),
                                         "--remote-debugging-pipe",
                                         "--force-device-scale-factor=1",
                                         "--hide-scrollbars",
                                         "--window-size=" + std::to_string(width) + "," + std::to_string(height),
                                         "about:blank"};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("chromium: fork failed");
  if (pid_ == 0) {
    ::setpgid(0, 0);  // its own group: the helper processes end with it
    // Move the pipe ends above 4 first, so that the dup2 onto 3 and 4 cannot clobber them.
    const int r = ::fcntl(to[0], F_DUPFD, 10), w = ::fcntl(from[1], F_DUPFD, 10);
    ::dup2(r, 3);
    ::dup2(w, 4);
    const int log = ::open(log_file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (log >= 0) {
      ::dup2(log, 1);
      ::dup2(log, 2);
    }
    for (int fd = 5; fd < 1024; ++fd) ::close(fd);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(to[0]);
  ::close(from[1]);
  to_ = to[1];
  from_ = from[0];
}

Chromium::~Chromium() {
  if (pid_ > 0) {
    try {
      call("Browser.close", json::object(), {}, 10);
    } catch (...) {
    }
    int status = 0;
    bool done = false;
    for (int i = 0; i < 100 && !done; ++i) {
      done = ::waitpid(pid_, &status, WNOHANG) == pid_;
      if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ::kill(-pid_, SIGKILL);  // the browser's own process group (started above)
    if (!done) ::waitpid(pid_, &status, 0);
  }
  if (to_ >= 0) ::close(to_);
  if (from_ >= 0) ::close(from_);
}

json Chromium::call(const std::string& method, const json& params, const std::string& session, double timeout_s) {
  const int id = next_id_++;
  json msg = {{"id", id}, {"method", method}, {"params", params}};
  if (!session.empty()) msg["sessionId"] = session;
  std::string out = msg.dump();
  out.push_back('\0');
  for (std::size_t done = 0; done < out.size();) {
    const ssize_t n = ::write(to_, out.data() + done, out.size() - done);
    if (n <= 0) throw std::runtime_error("chromium: the DevTools pipe is closed\n" + log());
    done += static_cast<std::size_t>(n);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    for (auto nul = buffer_.find('\0'); nul != std::string::npos; nul = buffer_.find('\0')) {
      const std::string text = buffer_.substr(0, nul);
      buffer_.erase(0, nul + 1);
      const json answer = json::parse(text, nullptr, false);
      if (answer.is_discarded() || !answer.contains("id") || answer["id"] != id) continue;  // events
      if (answer.contains("error")) throw std::runtime_error("chromium: " + method + ": " + answer["error"].dump());
      return answer.value("result", json::object());
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) throw std::runtime_error("chromium: no answer to " + method + "\n" + log());
    pollfd p{from_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    char buf[65536];
    const ssize_t n = ::read(from_, buf, sizeof buf);
    if (n <= 0) throw std::runtime_error("chromium: the browser closed the DevTools pipe\n" + log());
    buffer_.append(buf, static_cast<std::size_t>(n));
  }
}

std::string Chromium::open(const std::string& url) {
  const json t = call("Target.createTarget", {{"url", url}});
  const json a = call("Target.attachToTarget", {{"targetId", t["targetId"]}, {"flatten", true}});
  const std::string session = a["sessionId"];
  call("Page.enable", json::object(), session);
  call("Runtime.enable", json::object(), session);
  return session;
}

json Chromium::eval(const std::string& session, const std::string& expression, double timeout_s) {
  const json r = call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}, {"awaitPromise", true}},
                      session, timeout_s);
  if (r.contains("exceptionDetails")) throw std::runtime_error("page script failed: " + r["exceptionDetails"].dump());
  return r["result"].value("value", json());
}

bool Chromium::wait_for(const std::string& session, const std::string& expression, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    const json v = eval(session, expression);
    if (v.is_boolean() && v.get<bool>()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

std::string Chromium::screenshot(const std::string& session) {
  const json r = call("Page.captureScreenshot", {{"format", "png"}}, session);
  return base64_decode(r["data"].get<std::string>());
}

std::string Chromium::log() const { return read_file(log_file_); }

}  // namespace runsafe::test
