// The HTTP layer of runsafe serve: Boost.Beast connections on an Asio event loop (http_server.hpp).
#include "http_server.hpp"

#include <fmt/format.h>
#include <sys/socket.h>

#include <boost/asio/dispatch.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <optional>
#include <thread>
#include <vector>

#include "runsafe/error.hpp"

namespace runsafe::serve {

namespace beast = boost::beast;
namespace http = beast::http;
namespace net = boost::asio;
using tcp = net::ip::tcp;

namespace {

using Parser = http::request_parser<http::string_body>;

// Bodies up to this size need no reservation from the budget (bounded by the connection count).
constexpr std::size_t kSmallBody = 64u << 10;

std::chrono::milliseconds ms(double seconds) {
  return std::chrono::milliseconds(static_cast<long long>(seconds * 1000.0));
}

void configure(Parser& p, const HttpLimits& limits) {
  p.header_limit(static_cast<std::uint32_t>(limits.max_header));
  p.body_limit(static_cast<std::uint64_t>(limits.max_body));
}

// The status a parse error is answered with (the connection is closed after it).
int status_of(const beast::error_code& ec) {
  if (ec == http::error::body_limit) return 413;
  if (ec == http::error::header_limit || ec == http::error::buffer_overflow) return 431;
  return 400;
}

std::string message_of(int status, const HttpLimits& limits, const beast::error_code& ec) {
  if (status == 413)
    return fmt::format("the request body is larger than the limit of {} bytes (max_body_bytes; counted after "
                       "decoding, in every transfer encoding)",
                       limits.max_body);
  if (status == 431)
    return fmt::format("the request line and headers are larger than the limit of {} bytes", limits.max_header);
  return fmt::format("malformed HTTP request: {}", ec.message());
}

HttpRequest to_request(Parser& p) {
  auto& m = p.get();
  HttpRequest r;
  r.method = std::string(m.method_string());
  r.target = std::string(m.target());
  r.host = std::string(m[http::field::host]);
  r.origin = std::string(m[http::field::origin]);
  r.content_type = std::string(m[http::field::content_type]);
  r.body = std::move(m.body());
  return r;
}

}  // namespace

struct HttpServer::Impl {
  HttpLimits limits;
  Handler handler;
  ErrorBody error;
  std::atomic<std::size_t> connections{0}, reserved{0}, in_flight{0};
  std::atomic<bool> is_running{false}, stopped{false}, draining{false};
  // The graceful stop (shutdown()): its deadlines and what to do when the grace is over.
  std::chrono::steady_clock::time_point grace_end, hard_end;
  std::function<void()> on_grace_expired;
  bool grace_expired = false;
  // What the stop did (stop_report()): written by the event loop, read after run() returned.
  std::atomic<bool> graceful{false}, halted{false};
  std::atomic<std::size_t> ended_at_grace{0}, dropped_at_bound{0};
  // Declared last: destroyed first, with the handlers it holds (and the connections they hold).
  net::io_context ioc;
  tcp::acceptor acceptor{net::make_strand(ioc)};
  net::steady_timer drain_timer{acceptor.get_executor()};

  Impl(HttpLimits l, Handler h, ErrorBody e) : limits(l), handler(std::move(h)), error(std::move(e)) {
    if (limits.threads == 0) limits.threads = 1;
  }

  bool reserve(std::size_t n) {
    std::size_t cur = reserved.load();
    do {
      if (cur + n > limits.body_budget) return false;
    } while (!reserved.compare_exchange_weak(cur, cur + n));
    return true;
  }
  void release(std::size_t n) { reserved -= n; }

  void accept();
  void drain_step();
};

namespace {

class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket&& socket, HttpServer::Impl& server) : stream_(std::move(socket)), server_(server) {
    ++server_.connections;
    // An answer is one gather write, but the next request of a keep-alive client must not wait
    // for the delayed ACK of the last one (Nagle): ~40 ms per request without this.
    beast::error_code ignored;
    stream_.socket().set_option(tcp::no_delay(true), ignored);
  }
  ~Session() {
    release();
    if (in_flight_) --server_.in_flight;  // defensive: an answer is always written or failed first
    --server_.connections;
  }
  void start() {
    net::dispatch(stream_.get_executor(), beast::bind_front_handler(&Session::read_head, shared_from_this()));
  }

 private:
  void read_head() {
    if (server_.draining) return close();  // stopping: an idle connection is not kept open
    parser_.emplace();
    configure(*parser_, server_.limits);
    // One deadline for the whole head, from the moment the server waits for it: a client sending
    // a header line every few seconds (slowloris) is closed at it, whatever it sends.
    stream_.expires_after(ms(server_.limits.header_timeout_s));
    http::async_read_header(stream_, buffer_, *parser_,
                            beast::bind_front_handler(&Session::on_head, shared_from_this()));
  }

  void on_head(beast::error_code ec, std::size_t) {
    if (ec) return failed(ec);
    // The memory the body may take: its declared length, or the whole limit for a chunked one.
    const auto cl = parser_->content_length();
    const std::size_t need = cl ? static_cast<std::size_t>(*cl) : parser_->chunked() ? server_.limits.max_body : 0;
    if (need > kSmallBody) {
      if (!server_.reserve(need)) {
        close_ = true;
        return reply(server_.error(503, "busy", "the server holds as many request bodies as its memory budget "
                                                "allows: retry in a moment"),
                     {{"Retry-After", "1"}});
      }
      reserved_ = need;
    }
    stream_.expires_after(ms(server_.limits.body_timeout_s));
    const auto& m = parser_->get();
    if (beast::iequals(m[http::field::expect], "100-continue") && !parser_->is_done()) {
      auto cont = std::make_shared<http::response<http::empty_body>>(http::status::continue_, m.version());
      http::async_write(stream_, *cont, [self = shared_from_this(), cont](beast::error_code e, std::size_t) {
        if (e) return self->close();
        self->read_body();
      });
      return;
    }
    read_body();
  }

  void read_body() {
    http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&Session::on_body, shared_from_this()));
  }

  void on_body(beast::error_code ec, std::size_t) {
    if (ec) return failed(ec);
    keep_alive_ = parser_->get().keep_alive();
    stream_.expires_never();  // the handler's time limit bounds the wait
    HttpRequest req = to_request(*parser_);
    parser_.reset();
    if (server_.draining) {
      // Arrived after the stop began: not a request in progress; the client may retry elsewhere.
      close_ = true;
      return reply(server_.error(503, "busy", "the server is stopping"), {{"Retry-After", "1"}});
    }
    ++server_.in_flight;
    in_flight_ = true;
    auto self = shared_from_this();
    server_.handler(std::move(req), [self](Reply r) {
      net::post(self->stream_.get_executor(), [self, r = std::move(r)]() mutable { self->reply(std::move(r), {}); });
    });
  }

  void failed(const beast::error_code& ec) {
    // A closed or silent connection ends without an answer; a bad request gets one, then the
    // connection closes (what follows a refused body is not parsed as a new request).
    if (ec == http::error::end_of_stream || ec == beast::error::timeout || ec == net::error::operation_aborted ||
        ec == net::error::connection_reset || ec == net::error::eof || !parser_ || !parser_->got_some())
      return close();
    close_ = true;
    const int status = status_of(ec);
    reply(server_.error(status, status == 413 ? "too_large" : "usage", message_of(status, server_.limits, ec)), {});
  }

  void reply(Reply r, std::vector<std::pair<std::string, std::string>> extra) {
    auto res = std::make_shared<http::response<http::string_body>>();
    res->version(11);
    res->result(static_cast<unsigned>(r.status));
    res->set(http::field::content_type, r.content_type);
    for (const auto& [k, v] : r.headers) res->set(k, v);
    for (const auto& [k, v] : extra) res->set(k, v);
    res->body() = std::move(r.body);
    res->keep_alive(keep_alive_ && !close_ && !server_.draining);
    res->prepare_payload();
    stream_.expires_after(ms(server_.limits.write_timeout_s));
    http::async_write(stream_, *res, [self = shared_from_this(), res](beast::error_code ec, std::size_t) {
      self->release();
      if (self->in_flight_) {  // written (or failed): the request is no longer in progress
        self->in_flight_ = false;
        --self->server_.in_flight;
      }
      if (ec || !res->keep_alive()) return self->linger();
      self->read_head();
    });
  }

  void release() {
    if (reserved_ > 0) server_.release(reserved_);
    reserved_ = 0;
  }

  // After an answer that closes the connection: stop sending, then read and drop what the client
  // still sends, briefly, so that it reads the answer instead of a reset.
  void linger() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
    if (ec) return close();
    drained_ = 0;
    stream_.expires_after(std::chrono::seconds(2));
    drain();
  }
  void drain() {
    drop_.resize(16u << 10);
    stream_.async_read_some(net::buffer(drop_), [self = shared_from_this()](beast::error_code ec, std::size_t n) {
      self->drained_ += n;
      if (ec || self->drained_ > (4u << 20)) return self->close();
      self->drain();
    });
  }

  void close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
    stream_.close();
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_{32u << 10};  // holds the head and what is read past it
  std::optional<Parser> parser_;
  HttpServer::Impl& server_;
  std::string drop_;
  std::size_t reserved_ = 0, drained_ = 0;
  bool keep_alive_ = true, close_ = false, in_flight_ = false;
};

}  // namespace

void HttpServer::Impl::accept() {
  acceptor.async_accept(net::make_strand(ioc), [this](beast::error_code ec, tcp::socket socket) {
    if (ec) {
      if (!acceptor.is_open()) return;  // stopped
      return accept();  // e.g. EMFILE: keep serving the connections there are
    }
    if (connections.load() >= limits.max_connections) {
      // Too many open connections: a short answer, written without waiting, and close.
      const Reply r = error(503, "busy", fmt::format("the server has {} open connections, its limit: retry in a "
                                                     "moment", limits.max_connections));
      const std::string text = fmt::format(
          "HTTP/1.1 503 Service Unavailable\r\nContent-Type: {}\r\nContent-Length: {}\r\nRetry-After: 1\r\n"
          "Connection: close\r\n\r\n{}",
          r.content_type, r.body.size(), r.body);
      (void)::send(socket.native_handle(), text.data(), text.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
      beast::error_code ignored;
      socket.shutdown(tcp::socket::shutdown_both, ignored);
      socket.close(ignored);
    } else {
      std::make_shared<Session>(std::move(socket), *this)->start();
    }
    accept();
  });
}

HttpServer::HttpServer(HttpLimits limits, Handler handler, ErrorBody error)
    : impl_(std::make_shared<Impl>(limits, std::move(handler), std::move(error))) {}

HttpServer::~HttpServer() { stop(); }

int HttpServer::bind(const std::string& host, int port) {
  beast::error_code ec;
  const auto address = net::ip::make_address(host == "localhost" ? "127.0.0.1" : host, ec);
  if (ec) throw Error(fmt::format("serve: '{}' is not an IP address (give e.g. 127.0.0.1 or ::1)", host));
  const tcp::endpoint ep(address, static_cast<unsigned short>(port));
  auto& a = impl_->acceptor;
  a.open(ep.protocol(), ec);
  if (!ec) a.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) a.bind(ep, ec);
  if (!ec) a.listen(net::socket_base::max_listen_connections, ec);
  if (ec) {
    beast::error_code ignored;
    a.close(ignored);
    throw Error(port == 0 ? fmt::format("serve: cannot bind to {} (any port): {}", host, ec.message())
                          : fmt::format("serve: cannot bind to {}:{} ({}: in use, or not an address of this machine)",
                                        host, port, ec.message()));
  }
  return a.local_endpoint().port();
}

bool HttpServer::run() {
  auto& s = *impl_;
  if (!s.acceptor.is_open()) return false;
  s.is_running = true;
  if (!s.stopped) net::post(s.acceptor.get_executor(), [&s] { s.accept(); });
  std::vector<std::thread> threads;
  for (unsigned i = 1; i < s.limits.threads; ++i) threads.emplace_back([&s] { s.ioc.run(); });
  s.ioc.run();
  for (auto& t : threads) t.join();
  s.is_running = false;
  return true;
}

void HttpServer::stop() {
  auto& s = *impl_;
  s.stopped = true;
  s.halted = true;
  s.ioc.stop();  // run() returns in every thread; the open connections are dropped with the loop
}

void HttpServer::shutdown(double grace_s, std::function<void()> on_grace_expired) {
  auto& s = *impl_;
  if (s.draining.exchange(true)) return;
  s.stopped = true;
  // On the acceptor's strand: the acceptor and the timer are not safe to touch from other threads.
  s.graceful = true;
  net::post(s.acceptor.get_executor(), [&s, grace_s, f = std::move(on_grace_expired)]() mutable {
    beast::error_code ignored;
    s.acceptor.close(ignored);  // no new connection from now on
    const auto now = std::chrono::steady_clock::now();
    s.grace_end = now + ms(std::max(0.0, grace_s));
    s.hard_end = s.grace_end + ms(kAnswerBound_s);
    s.on_grace_expired = std::move(f);
    s.drain_step();
  });
}

// Polled every 20 ms while stopping: simple, and bounded by hard_end whatever the handler does.
void HttpServer::Impl::drain_step() {
  const auto now = std::chrono::steady_clock::now();
  if (in_flight == 0) return ioc.stop();
  if (now >= grace_end && !grace_expired) {
    grace_expired = true;
    ended_at_grace = in_flight.load();
    if (on_grace_expired) on_grace_expired();  // the handler answers what is left (503)
    if (in_flight == 0) return ioc.stop();
  }
  if (now >= hard_end) {  // answers that could not be written in time are dropped
    dropped_at_bound = in_flight.load();
    return ioc.stop();
  }
  drain_timer.expires_after(std::chrono::milliseconds(20));
  drain_timer.async_wait([this](beast::error_code) { drain_step(); });
}

std::size_t HttpServer::in_flight() const noexcept { return impl_->in_flight; }

HttpServer::StopReport HttpServer::stop_report() const noexcept {
  const auto& s = *impl_;
  return {s.graceful && !s.halted, s.ended_at_grace, s.dropped_at_bound};
}

bool HttpServer::running() const noexcept { return impl_->is_running; }
std::size_t HttpServer::connections() const noexcept { return impl_->connections; }

int parse_http_request(std::string_view bytes, const HttpLimits& limits, HttpRequest& out) {
  Parser p;
  configure(p, limits);
  p.eager(true);
  std::size_t used = 0;
  beast::error_code ec;
  // A connection's buffer holds at most 32 KiB of what is not yet parsed: the same bound here.
  while (!p.is_done()) {
    const std::size_t avail = std::min<std::size_t>(bytes.size() - used, 32u << 10);
    if (avail == 0) return -1;
    const std::size_t n = p.put(net::buffer(bytes.data() + used, avail), ec);
    if (ec == http::error::need_more) {
      if (avail == (32u << 10) && n == 0) return 431;  // as the connection's buffer_overflow
      if (bytes.size() - used == avail) return -1;
      ec = {};
      if (n == 0) return -1;
    } else if (ec) {
      return status_of(ec);
    }
    used += n;
  }
  out = to_request(p);
  return 0;
}

}  // namespace runsafe::serve
