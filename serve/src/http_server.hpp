#pragma once
// The HTTP/1.1 layer of `runsafe serve`: Boost.Beast on an Asio event loop (a few threads for any
// number of connections), so that slow or idle clients cost a socket and a few KiB, never a thread
// (docs/http-api.md, "HTTP layer", says why Beast replaced cpp-httplib).
//
// Every connection is bounded: its request head (16 KiB, within a deadline counted from the moment
// the server waits for it, keep-alive idle time included), its body (max_body in every transfer
// encoding: Beast's parser counts the decoded bytes of a chunked body and stops at the limit,
// before the body grows past it; a Content-Length above it is refused before a byte of the body is
// read) and the deadline of that body. The number of connections is bounded, and so is the memory
// that bodies may hold at once (body_budget). The handler is called once per request and answers
// through its Respond callback, from any thread.
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "worker_pool.hpp"

namespace runsafe::serve {

/// One request as the handler sees it (the body complete and within its limit).
struct HttpRequest {
  std::string method, target, host, origin, content_type;
  std::string body;
};

/// Limits of the HTTP layer.
struct HttpLimits {
  std::size_t max_body = 8u << 20;          ///< decoded body bytes, any transfer encoding → 413
  std::size_t max_header = 16u << 10;       ///< request line and headers → 431
  std::size_t max_connections = 512;        ///< open connections; more are answered 503 and closed
  std::size_t body_budget = 64u << 20;      ///< bytes all bodies above 64 KiB may reserve at once → 503
  double header_timeout_s = 10;             ///< to receive a request head (idle keep-alive included)
  double body_timeout_s = 30;               ///< to receive its body, once the head is in
  double write_timeout_s = 30;              ///< to send an answer
  unsigned threads = 2;                     ///< event-loop threads
};

/// Answers through this, once, from any thread.
using Respond = std::function<void(Reply)>;
using Handler = std::function<void(HttpRequest&&, Respond)>;
/// The JSON error body of the API for errors of the HTTP layer itself (status, class, message).
using ErrorBody = std::function<Reply(int, const std::string&, const std::string&)>;

class HttpServer {
 public:
  HttpServer(HttpLimits limits, Handler handler, ErrorBody error);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  /// Binds and listens (backlog SOMAXCONN); returns the port (0: a free one). Throws Error.
  int bind(const std::string& host, int port);
  /// Runs the event loop on `threads` threads (this one included) until stop().
  bool run();
  /// Ends run() at once: no new connection, open ones are dropped (requests in progress get no
  /// answer). Any thread, any time (also before run()).
  void stop();
  /// Ends run() gracefully, without blocking the caller: the listening socket closes at once (no
  /// new connection), a request that arrives on an open connection from now on is answered 503,
  /// and the requests in progress (handed to the handler) are answered and written. When they
  /// are not all answered within `grace_s`, `on_grace_expired` runs (once, on an event-loop
  /// thread: it must make the handler answer them, e.g. with 503); run() returns when every
  /// request in progress has been written, and at the latest `kAnswerBound_s` after the grace.
  /// Idle connections are closed. Any thread, any time; a second call does nothing.
  void shutdown(double grace_s, std::function<void()> on_grace_expired);
  /// Seconds after the grace that the answers written by `on_grace_expired` may take.
  static constexpr double kAnswerBound_s = 2.0;
  /// How the last stop went, for the log (read after run() returned).
  struct StopReport {
    bool graceful = false;          ///< shutdown() and not stop(): requests in progress were waited for
    std::size_t ended_at_grace = 0;  ///< requests still in progress when the grace ran out (answered by on_grace_expired)
    std::size_t dropped = 0;         ///< answers not written within kAnswerBound_s after the grace
  };
  StopReport stop_report() const noexcept;
  /// Requests handed to the handler whose answer is not yet written.
  std::size_t in_flight() const noexcept;
  bool running() const noexcept;
  /// Open connections now.
  std::size_t connections() const noexcept;

  struct Impl;  // the event loop, the acceptor and the connections' shared state

 private:
  std::shared_ptr<Impl> impl_;
};

/// Parses `bytes` as one request with the limits of a connection (head, body, encodings), as a
/// connection's parser does, without a socket: for the fuzz target. Returns 0 for a complete
/// request (in `out`), else the status a connection would answer (400, 413, 431), or -1 when
/// the bytes end before the request does.
int parse_http_request(std::string_view bytes, const HttpLimits& limits, HttpRequest& out);

}  // namespace runsafe::serve
