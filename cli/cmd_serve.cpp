// runsafe serve: the engine as an HTTP/JSON service with the nomogram page (serve/, docs/http-api.md).
#include <fmt/format.h>

#include <atomic>
#include <csignal>
#include <ctime>
#include <iostream>
#include <pthread.h>
#include <thread>

#include "commands.hpp"
#include "engine_options.hpp"
#include "runsafe/serve/server.hpp"

namespace runsafe::cli {
namespace {

struct ServeArgs {
  EngineArgs engine;
  std::string bind = "127.0.0.1";
  int port = 8080;
  serve::ServerOptions server;
  std::string lang = "en";  // --lang: the answers' and the page's language when a request names none
};

int run(ServeArgs& a) {
  serve::ServerOptions o = a.server;
  o.engine = a.engine.options();
  o.lang = parse_language(a.lang);
  // SIGINT/SIGTERM are taken by one thread (sigwait) that stops the server: every thread the
  // server starts inherits the blocked mask. Stopping is bounded: no new connection, the requests
  // in progress get --stop-grace seconds to finish, then their workers (a hung plugin's too) are
  // killed and they are answered 503; a second signal stops at once.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  serve::Server server(o);
  const int port = server.bind(a.bind, a.port);
  const std::string host = a.bind.find(':') != std::string::npos ? "[" + a.bind + "]" : a.bind;
  fmt::print("runsafe serve: http://{}:{}/\n", host, port);
  // The log in the server's --lang (the catalogue's serve.* rows); the URL line as it is.
  const auto say = [&](const std::string& id, const MessageArgs& args) { return message_text(id, args, o.lang); };
  fmt::print("{}\n", say(serve::is_loopback(a.bind) ? "serve.loopback" : "serve.exposed", {{"address", a.bind}}));
  const auto& so = server.options();
  fmt::print("{}\n", say("serve.limits", {{"workers", fmt::format("{}", so.workers)},
                                          {"queued", fmt::format("{}", so.max_queued)},
                                          {"body", fmt::format("{}", so.max_body_bytes)},
                                          {"record", fmt::format("{}", so.max_record_bytes)},
                                          {"limit", fmt::format("{}", so.time_limit_s)}}));
  std::fflush(stdout);
  std::atomic<bool> done{false};
  std::thread waiter([&] {
    const timespec tick{0, 200 * 1000 * 1000};
    bool stopping = false;
    while (!done) {
      if (sigtimedwait(&stop_signals, nullptr, &tick) > 0) {
        if (stopping) return server.halt();
        server.stop();
        stopping = true;
      }
    }
  });
  const bool ok = server.listen();
  done = true;
  waiter.join();
  if (!ok) throw Error(fmt::format("serve: listening on {}:{} failed", a.bind, port));
  // The log says how it stopped, so that a supervisor (or a test) reads the bound kept from the
  // server itself rather than timing it.
  const auto r = server.stop_report();
  const std::string grace = fmt::format("{}", so.stop_grace_s);
  if (!r.graceful)
    fmt::print("{}\n", say("serve.stopped_at_once", {}));
  else if (r.ended_at_grace == 0)
    fmt::print("{}\n", say("serve.stopped", {{"grace", grace}}));
  else
    fmt::print("{}\n", say("serve.stopped_at_grace",
                           {{"grace", grace},
                            {"n", std::to_string(r.ended_at_grace)},
                            {"dropped", r.dropped ? say("serve.dropped", {{"n", std::to_string(r.dropped)}}) : ""}}));
  std::fflush(stdout);
  return r.dropped ? 4 : 0;  // answers lost: the bound was not kept
}

const Registrar reg_serve("serve", 80, [](CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ServeArgs>();
  auto* c = app.add_subcommand("serve", "Serve the engine over HTTP: JSON API (check, compare, nomogram, report, "
                                        "editions, grounds, health) and the nomogram page at / (docs/http-api.md)");
  c->add_option("--port", args->port, "TCP port (default 8080; 0 = any free port)")->check(CLI::Range(0, 65535));
  c->add_option("--bind", args->bind, "Address to listen on (default 127.0.0.1, loopback only)");
  c->add_option("--workers", args->server.workers, "Concurrent assessments (default: the number of cores)");
  c->add_option("--max-queue", args->server.max_queued, "Assessments waiting for a worker before 503 (default 64)");
  c->add_option("--max-body", args->server.max_body_bytes, "Largest request body in bytes (default 8 MiB)");
  c->add_option("--max-record", args->server.max_record_bytes, "Largest uploaded record in bytes (default 4 MiB)");
  c->add_option("--time-limit", args->server.time_limit_s, "Seconds a request may take, waiting included, before 503; its worker "
                                      "process is then killed and replaced (default 30)")
      ->check(CLI::PositiveNumber);
  c->add_option("--stop-grace", args->server.stop_grace_s, "Seconds the requests in progress at SIGTERM/SIGINT may "
                                      "take to finish before they are ended with 503 (default 5)")
      ->check(CLI::NonNegativeNumber);
  add_lang_option(c, args->lang,
                  "Language of the answers' words (summary views, report, nomogram) and of the page when a "
                  "request names none (its \"lang\" field or ?lang= decides): en (default) or ja");
  args->engine.add(c);
  c->callback([args, &exit_code] {
    set_message_language(parse_language(args->lang));  // its errors too
    exit_code = run(*args);
  });
});

}  // namespace
}  // namespace runsafe::cli
