#pragma once
/// \file server.hpp  `runsafe serve`: the engine as an HTTP/JSON service and a self-contained
/// nomogram page (docs/http-api.md). Every result is the CLI's: the same kernel calls and the
/// same helpers (cli/command_core.hpp), the same trace JSON bit for bit.
///
///   runsafe::serve::Server server(options);          // loads the Engine, starts the worker processes
///   const int port = server.bind("127.0.0.1", 0);    // 0: a free port
///   server.listen();                                 // blocks until stop()
///
/// Everything is bounded: connections, request head and body (any transfer encoding) and their
/// deadlines, JSON nesting, uploaded record size and samples, nomogram grid, concurrent
/// assessments (worker processes; a full queue answers 503 with Retry-After), time per request
/// (the worker is killed and replaced at it). A worker that crashes ends its request, not the
/// server. A loopback server answers only requests whose Host is a loopback name and whose Origin,
/// if any, is the server itself. No path from a request is ever opened: data directories are fixed
/// when the server starts, and answers name them relatively.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "runsafe/engine.hpp"
#include "runsafe/summary.hpp"

namespace runsafe::serve {

/// Limits and resources of a server.
struct ServerOptions {
  EngineOptions engine;                    ///< data and plugins (fixed for the server's life)
  unsigned workers = 0;                    ///< assessment workers, one Engine each (0: cores, ≥ 1)
  std::size_t max_queued = 64;             ///< assessments waiting for a worker; more → 503
  unsigned http_threads = 2;               ///< event-loop threads of the HTTP layer (any number of connections)
  std::size_t max_connections = 512;       ///< open connections; more are answered 503 and closed
  double header_timeout_s = 10;            ///< a request's line and headers must arrive within this (idle included)
  double body_timeout_s = 30;              ///< its body within this, once the headers are in
  std::size_t max_body_bytes = 8u << 20;   ///< request body; larger → 413
  std::size_t max_record_bytes = 4u << 20; ///< uploaded record text (field `motion`); larger → 413
  std::size_t max_record_samples = 1000000;  ///< samples of an uploaded record; more → 413
  std::size_t max_grid_points = 2000;      ///< T_eq points of one nomogram request; more → 400
  double time_limit_s = 30.0;              ///< per request, waiting included: then 503, and its worker is killed and replaced
  std::size_t worker_memory_bytes = std::size_t{4} << 30;  ///< address space of a worker process (0: no limit)
  int retry_after_s = 1;                   ///< Retry-After of a 503
  std::size_t nomogram_cache = 32;         ///< nomograms kept (curves; a new mark is redrawn only)
  std::size_t clear_cache_every = 4096;    ///< a worker drops its engine's response cache after so many jobs
  /// The language of an answer's words (summary views, report, nomogram) when the request names
  /// none, and the page's language when its address has no ?lang= (`runsafe serve --lang`).
  Language lang = Language::en;
  /// stop(): seconds the requests in progress may take to finish; then their workers are killed
  /// and they are answered 503 (the server exits at most HttpServer's 2 s of writing later).
  double stop_grace_s = 5.0;
  /// Test hook: runs on the worker's dispatcher thread (in the server) before each job.
  std::function<void()> before_job;
  /// Test hook: runs in the worker process before each job, with the request body (e.g. to crash it).
  std::function<void(const std::string& body)> in_worker;
};

/// The HTTP server. Not copyable; stop() may be called from any thread.
class Server {
 public:
  /// Loads the Engine (throws Error when the data cannot be loaded) and starts the worker processes.
  /// It forks once, here (the workers' zygote): construct the Server before this process starts
  /// threads that may hold a lock at that moment. glibc's malloc is safe across fork, but a lock of
  /// another library (or of ASan's allocator, clang 14) taken by a thread at the instant of the fork
  /// stays taken in the child and hangs every worker. `runsafe serve` builds it first thing.
  explicit Server(ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Binds to `host`:`port` (port 0: a free port); returns the port, or throws Error.
  int bind(const std::string& host, int port);
  /// Serves until stop(); returns false when the listening socket failed.
  bool listen();
  /// Stops gracefully, without blocking the caller: no new connection is accepted, a new request
  /// on an open connection is answered 503, and the requests in progress (running or queued) get
  /// their answers; those not answered within `stop_grace_s` are ended (their workers killed) and
  /// answered 503 "the server is stopping". listen() returns when every answer is written, at
  /// most stop_grace_s + 2 s after this call. Any thread (not a request's own callback); idempotent.
  void stop();
  /// Stops at once: listen() returns, open connections are dropped without an answer (a second
  /// SIGTERM in `runsafe serve`).
  void halt();
  /// How the last stop went, read after listen() returned (`runsafe serve` logs it).
  struct StopReport {
    bool graceful = false;           ///< stop(), not halt(): the requests in progress were waited for
    std::size_t ended_at_grace = 0;  ///< still in progress at the stop grace deadline: ended, answered 503
    std::size_t dropped = 0;         ///< answers not written within 2 s after the grace (connections dropped)
  };
  StopReport stop_report() const;
  /// True while listen() runs.
  bool running() const;
  /// The options in force (workers resolved).
  const ServerOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// True for a loopback address ("127.x.y.z", "::1", "localhost").
bool is_loopback(const std::string& host);

}  // namespace runsafe::serve
