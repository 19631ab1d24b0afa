// runsafe serve: routes, request checks and the worker processes behind them (docs/http-api.md).
#include "runsafe/serve/server.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <list>
#include <map>
#include <mutex>
#include <thread>

#include "api.hpp"
#include "http_server.hpp"
#include "json_bounds.hpp"
#include "runsafe/bundle.hpp"
#include "runsafe/edition.hpp"
#include "runsafe/ground.hpp"
#include "runsafe/version.hpp"
#include "worker_pool.hpp"

namespace runsafe::serve {

extern const unsigned char kPageHtml[];   // web/index.html, embedded at build time (page_data.cpp)
extern const std::size_t kPageHtmlSize;

bool is_loopback(const std::string& host) {
  if (host == "localhost" || host == "::1") return true;
  in_addr a{};
  if (::inet_pton(AF_INET, host.c_str(), &a) == 1) return (ntohl(a.s_addr) >> 24) == 127;
  return false;
}

namespace {

// The curves of recent nomograms (a new check point only redraws the figure).
class NomogramCache {
 public:
  explicit NomogramCache(std::size_t capacity) : capacity_(capacity) {}
  std::shared_ptr<const Nomogram> find(const std::string& key) {
    std::lock_guard lock(mutex_);
    const auto it = map_.find(key);
    if (it == map_.end()) return nullptr;
    order_.splice(order_.begin(), order_, it->second.second);
    return it->second.first;
  }
  void put(const std::string& key, std::shared_ptr<const Nomogram> n) {
    if (capacity_ == 0) return;
    std::lock_guard lock(mutex_);
    if (map_.count(key)) return;
    order_.push_front(key);
    map_[key] = {std::move(n), order_.begin()};
    while (map_.size() > capacity_) {
      map_.erase(order_.back());
      order_.pop_back();
    }
  }

 private:
  std::size_t capacity_;
  std::mutex mutex_;
  std::list<std::string> order_;
  std::map<std::string, std::pair<std::shared_ptr<const Nomogram>, std::list<std::string>::iterator>> map_;
};

// The URL's query parameters.
std::vector<std::pair<std::string, std::string>> query_params(const std::string& target) {
  std::vector<std::pair<std::string, std::string>> out;
  const auto q = target.find('?');
  if (q == std::string::npos) return out;
  std::size_t pos = q + 1;
  while (pos < target.size()) {
    auto amp = target.find('&', pos);
    if (amp == std::string::npos) amp = target.size();
    const std::string item = target.substr(pos, amp - pos);
    const auto eq = item.find('=');
    if (!item.empty()) out.emplace_back(item.substr(0, eq), eq == std::string::npos ? "" : item.substr(eq + 1));
    pos = amp + 1;
  }
  return out;
}

Reply nomogram_reply(const Nomogram& curves, const NomogramInput& in) {
  Nomogram n = curves;
  if (in.mark) {
    n.mark_teq = in.mark->first;
    n.mark_value = in.mark->second;
  }
  n.lang = in.options.lang;  // the cached curves serve every language and width
  n.figure_width = in.options.figure_width;
  n.mark_label = in.mark_label.empty() ? (n.lang == "ja" ? "照査点" : "check point") : in.mark_label;  // as build_nomogram()
  Reply r;
  if (in.format == "svg") {
    r.body = nomogram_svg(n);
    r.content_type = "image/svg+xml";
  } else if (in.format == "csv") {
    r.body = nomogram_csv(n);
    r.content_type = "text/csv";
  } else {
    r.body = nomogram_json(n);
  }
  return r;
}

// What a worker is asked (WorkRequest::kind) and its flags.
enum Kind : std::uint32_t { kCheck = 1, kCompare = 2, kNomogram = 3, kReport = 4, kBundle = 5 };
constexpr std::uint32_t kSummary = 1;

// Every error: ApiError → its status, runsafe::Error → 400 (the CLI's exit 3), anything else →
// 500 (exit 4).
template <class F>
Reply guarded(F&& f) {
  try {
    return f();
  } catch (const ApiError& e) {
    return error_reply(e.status, e.kind, e.message);
  } catch (const Error& e) {
    return error_reply(400, "input", e.what());
  } catch (const std::bad_alloc&) {
    return error_reply(500, "internal", "internal error: out of memory (the worker's memory limit)");
  } catch (const std::exception& e) {
    return error_reply(500, "internal", fmt::format("internal error: {}", e.what()));
  }
}

// The media type of a Content-Type header, lower case, without parameters.
std::string media_type(const std::string& content_type) {
  std::string t = content_type.substr(0, content_type.find(';'));
  t.erase(std::remove_if(t.begin(), t.end(), [](unsigned char c) { return std::isspace(c); }), t.end());
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  return t;
}

// The host of a Host header or of an Origin's authority ("127.0.0.1:8080" → "127.0.0.1",
// "[::1]:80" → "::1").
std::string host_name(const std::string& authority) {
  if (!authority.empty() && authority[0] == '[') {
    const auto e = authority.find(']');
    return e == std::string::npos ? authority : authority.substr(1, e - 1);
  }
  return authority.substr(0, authority.find(':'));
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// The absolute data directories (as given and canonical) and the names that replace them in answers.
std::vector<std::pair<std::string, std::string>> scrubbed_dirs(const EngineOptions& e) {
  std::vector<std::filesystem::path> dirs = e.plugin_dirs;
  dirs.push_back(e.provisions_dir.empty() ? EditionCatalog::default_directory() : e.provisions_dir);
  dirs.push_back(e.ground_dir.empty() ? GroundCatalog::default_directory() : e.ground_dir);
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& d : dirs) {
    if (d.empty()) continue;
    std::error_code ec;
    const auto abs = std::filesystem::absolute(d, ec).lexically_normal();
    std::string name = abs.filename().string();
    if (name.empty()) name = abs.parent_path().filename().string();
    for (const auto& p : {abs, std::filesystem::weakly_canonical(abs, ec)}) {
      std::string text = p.string();
      while (text.size() > 1 && text.back() == '/') text.pop_back();
      if (text.size() > 1) out.emplace_back(text, name);
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  return out;
}

}  // namespace

struct Server::Impl {
  ServerOptions opt;
  ApiLimits limits;
  std::string editions, grounds;
  std::string page;  // web/index.html, in the server's --lang
  std::vector<std::pair<std::string, std::string>> dirs;  // absolute data directory → its name
  bool loopback = true;
  // The HTTP layer outlives the pool (declared first: destroyed last): a job still queued holds
  // its connection's answer callback.
  std::unique_ptr<HttpServer> http;
  std::unique_ptr<WorkerPool> pool;

  explicit Impl(ServerOptions o) : opt(std::move(o)) {
    if (opt.workers == 0) opt.workers = std::max(1u, std::thread::hardware_concurrency());
    limits = {opt.max_record_bytes, opt.max_record_samples, opt.max_grid_points};
    dirs = scrubbed_dirs(opt.engine);
    WorkerPool::Options po;
    po.workers = opt.workers;
    po.max_queued = opt.max_queued;
    po.clear_every = opt.clear_cache_every;
    po.memory_limit = opt.worker_memory_bytes;
    po.before_job = opt.before_job;
    if (opt.in_worker) po.in_worker = [hook = opt.in_worker](const WorkRequest& w) { hook(w.body); };
    // Each worker process has its own copy of this cache (made before the fork): a new check
    // point on the same curves only redraws the figure when the same worker answers.
    auto cache = std::make_shared<NomogramCache>(opt.nomogram_cache);
    pool = std::make_unique<WorkerPool>(opt.engine, po,
                                        [lim = limits, cache, lang = opt.lang](Engine& engine, const WorkRequest& w) {
                                          return guarded([&] { return execute(engine, w, lim, *cache, lang); });
                                        });
    // The page in the server's language: its script takes <html lang> when the address has no ?lang=.
    page.assign(reinterpret_cast<const char*>(kPageHtml), kPageHtmlSize);
    if (opt.lang == Language::ja)
      if (const auto at = page.find("<html lang=\"en\">"); at != std::string::npos)
        page.replace(at, 16, "<html lang=\"ja\">");
    // The catalogs do not change while the server runs: their answers are made once.
    // messages built in this process name data directories relatively (the answers are scrubbed too)
    set_message_directories(pool->engine(), opt.engine.plugin_dirs);
    editions = scrub(editions_json(pool->engine()));
    grounds = scrub(grounds_json(pool->engine()));
    HttpLimits hl;
    hl.max_body = opt.max_body_bytes;
    hl.max_connections = opt.max_connections;
    hl.header_timeout_s = opt.header_timeout_s;
    hl.body_timeout_s = opt.body_timeout_s;
    hl.threads = opt.http_threads;
    hl.body_budget = std::max<std::size_t>(64u << 20, 4 * opt.max_body_bytes);
    http = std::make_unique<HttpServer>(
        hl, [this](HttpRequest&& req, Respond respond) { handle(std::move(req), std::move(respond)); },
        [](int status, const std::string& kind, const std::string& message) {
          return error_reply(status, kind, message);
        });
  }

  // In the worker process: the answer to one request (parsed again there: the parent checked it).
  static Reply execute(Engine& engine, const WorkRequest& w, const ApiLimits& lim, NomogramCache& cache,
                       Language lang) {
    switch (w.kind) {
      case kCheck: {
        const CheckInput in = parse_check(w.body, lim, false, lang);
        AssessmentRequest r = in.request;
        r.motion = read_uploaded_motion(in, lim);
        return check_reply(engine.assess(r), (w.flags & kSummary) != 0, in.lang, engine.editions().directory());
      }
      case kCompare: {
        const CompareInput in = parse_compare(w.body, lang);
        return compare_reply(cli::compare_editions(engine, in.ground, in.level, in.teq), (w.flags & kSummary) != 0,
                             in.lang, engine.editions().directory());
      }
      case kNomogram: {
        const NomogramInput in = parse_nomogram(w.body, lim, lang);
        if (in.motion_text) return nomogram_reply(site_record_nomogram(engine, in, lim), in);
        auto n = cache.find(in.cache_key);
        if (!n) {
          NomogramOptions o = in.options;
          o.threads = 1;  // the worker is the unit of concurrency
          n = std::make_shared<const Nomogram>(build_nomogram(engine, o));
          cache.put(in.cache_key, n);
        }
        return nomogram_reply(*n, in);
      }
      case kReport: {
        const CheckInput in = parse_check(w.body, lim, true, lang);
        AssessmentRequest r = in.request;
        const std::optional<Motion> motion = read_uploaded_motion(in, lim);
        r.motion = motion;
        const Verdict v = engine.assess(r);
        // `runsafe report` on the trace `runsafe check --json` wrote: the same context.
        ReportContext ctx;
        ctx.precision = in.precision;
        ctx.lang = in.lang;
        ctx.editions_dir = engine.editions().directory();
        ctx.title = in.title;
        cli::add_replay_and_figure(engine, v.trace, [&motion] { return motion; }, in.report, ctx);
        Reply out;
        out.body = report_html(v.trace, ctx);
        out.content_type = "text/html; charset=utf-8";
        out.headers = {{"X-Runsafe-Verdict", v.trace.status},
                       {"Content-Disposition", "attachment; filename=\"runsafe-report.html\""}};
        return out;
      }
      case kBundle: {
        // The audit bundle of a check (docs/bundle.md): the body of /api/check, design motions only.
        const CheckInput in = parse_check(w.body, lim, false);
        const Verdict v = engine.assess(in.request);
        if (v.status == VerdictStatus::error) throw Error(v.message);
        Reply out;
        out.body = make_bundle(engine, v.trace);
        out.content_type = "application/x-tar";
        out.headers = {{"X-Runsafe-Verdict", v.trace.status},
                       {"Content-Disposition", "attachment; filename=\"check.rsb\""}};
        return out;
      }
      default:
        return error_reply(500, "internal", "internal error: unknown request kind");
    }
  }

  // No absolute path of the server's machine in an answer: the data directories by their names.
  std::string scrub(std::string body) const {
    for (const auto& [from, to] : dirs)
      for (auto pos = body.find(from); pos != std::string::npos; pos = body.find(from, pos + to.size()))
        body.replace(pos, from.size(), to);
    return body;
  }

  Reply busy() const {
    Reply r = error_reply(503, "busy", fmt::format("all {} workers are busy and {} requests are waiting: retry after {} s",
                                                   pool->workers(), pool->max_queued(), opt.retry_after_s));
    r.headers.emplace_back("Retry-After", std::to_string(opt.retry_after_s));
    return r;
  }

  Reply finish(WorkerPool::Outcome out, Reply r) const {
    using O = WorkerPool::Outcome;
    if (out == O::answered) return r;
    if (out == O::time_limit) {
      r = error_reply(503, "time_limit",
                      fmt::format("the request did not finish within the time limit of {} s: its computation was "
                                  "stopped (the worker was ended and replaced); retry later or ask for less",
                                  opt.time_limit_s));
    } else if (out == O::worker_died) {
      r = error_reply(500, "internal",
                      "internal error: the worker process computing this request ended before it answered (a plugin "
                      "that crashed or exited? the server's log names it); the server goes on with a new worker");
    } else {
      r = error_reply(503, "busy", fmt::format("the server is stopping: this request did not finish within its stop "
                                               "grace of {} s and was ended; retry it when the server is back",
                                               opt.stop_grace_s));
    }
    r.headers.emplace_back("Retry-After", std::to_string(opt.retry_after_s));
    return r;
  }

  // A loopback server is for this machine's browser and tools: a Host that is not a loopback name
  // is a DNS-rebinding page's (its own name resolved to 127.0.0.1), and an Origin that is not this
  // server is another site's page.
  std::optional<Reply> refused(const HttpRequest& req) const {
    const std::string host = lower(host_name(req.host));
    if (loopback && !(host == "localhost" || is_loopback(host)))
      return error_reply(403, "forbidden",
                         fmt::format("Host \"{}\" is not a loopback name: this server is bound to loopback and answers "
                                     "requests to 127.0.0.1, [::1] or localhost only",
                                     host.substr(0, 64)));
    if (!req.origin.empty() && lower(req.origin) != "http://" + lower(req.host))
      return error_reply(403, "forbidden",
                         fmt::format("Origin \"{}\" is not this server: cross-origin requests are refused",
                                     req.origin.substr(0, 80)));
    return std::nullopt;
  }

  static void no_params(const std::string& target, const char* where) {
    const auto q = query_params(target);
    if (!q.empty())
      throw ApiError{400, "usage", fmt::format("{}: no query parameters are accepted, got \"{}\"", where,
                                               q.front().first)};
  }

  void handle(HttpRequest&& req, Respond respond) {
    const std::string path = req.target.substr(0, req.target.find('?'));
    bool queued = false;
    Reply r = guarded([&] { return route(req, path, respond, queued); });
    if (!queued) respond(r);
  }

  Reply route(HttpRequest& req, const std::string& path, const Respond& respond, bool& queued) {
    if (auto no = refused(req)) return *no;
    static const std::vector<std::string> posts = {"/api/check", "/api/compare", "/api/nomogram", "/api/report",
                                                    "/api/bundle"};
    static const std::vector<std::string> gets = {"/api/editions", "/api/grounds", "/api/health", "/"};
    const bool is_post = std::find(posts.begin(), posts.end(), path) != posts.end();
    const bool is_get = std::find(gets.begin(), gets.end(), path) != gets.end();
    if (!is_post && !is_get)
      return error_reply(404, "not_found", fmt::format("no endpoint {} {} (see docs/http-api.md: POST /api/check, "
                                                       "/api/compare, /api/nomogram, /api/report, /api/bundle; GET /api/editions, "
                                                       "/api/grounds, /api/health, /)",
                                                       req.method.substr(0, 16), path.substr(0, 200)));
    const char* want = is_post ? "POST" : "GET";
    if (req.method != want) {
      Reply m = error_reply(405, "method", is_post ? fmt::format("{}: use POST with a JSON body (docs/http-api.md)", path)
                                                   : fmt::format("{}: use GET", path));
      m.headers.emplace_back("Allow", want);
      return m;
    }
    if (is_get) return get(req, path);
    // Only JSON: a browser sends a cross-origin POST without asking first only as text/plain,
    // form or multipart; application/json needs a preflight, which this server never grants.
    if (media_type(req.content_type) != "application/json")
      return error_reply(415, "usage", fmt::format("{}: send the request as Content-Type: application/json (got \"{}\")",
                                                   path, req.content_type.substr(0, 80)));
    check_json_bounds(req.body, path.c_str());
    WorkRequest w;
    // ?view=trace|summary of /api/check and /api/compare.
    const auto view = [&](const char* where) {
      for (const auto& [k, v] : query_params(req.target)) {
        if (k != "view")
          throw ApiError{400, "usage", fmt::format("{}: unknown query parameter \"{}\" (accepted: view)", where, k)};
        if (v != "summary" && v != "trace")
          throw ApiError{400, "usage", fmt::format("{}: view must be trace or summary, got \"{}\"", where, v)};
        w.flags = v == "summary" ? kSummary : 0;
      }
    };
    if (path == "/api/check") {
      view("/api/check");
      (void)parse_check(req.body, limits, false);  // a bad request is answered here, without a worker
      w.kind = kCheck;
    } else if (path == "/api/compare") {
      view("/api/compare");
      (void)parse_compare(req.body);
      w.kind = kCompare;
    } else if (path == "/api/nomogram") {
      no_params(req.target, "/api/nomogram");
      (void)parse_nomogram(req.body, limits);
      w.kind = kNomogram;
    } else if (path == "/api/bundle") {
      no_params(req.target, "/api/bundle");
      const CheckInput in = parse_check(req.body, limits, false);
      if (in.motion_text)
        throw ApiError{400, "usage", "/api/bundle: bundles a check on a ground class's design motions; for a site "
                                     "record use `runsafe bundle TRACE --motion FILE`"};
      w.kind = kBundle;
    } else {
      no_params(req.target, "/api/report");
      (void)parse_check(req.body, limits, true);
      w.kind = kReport;
    }
    w.body = std::move(req.body);
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(opt.time_limit_s));
    queued = pool->submit(std::move(w), deadline, [this, respond](WorkerPool::Outcome out, Reply r) {
      r = finish(out, std::move(r));
      r.body = scrub(std::move(r.body));
      respond(std::move(r));
    });
    if (!queued) return busy();
    return {};
  }

  Reply get(const HttpRequest& req, const std::string& path) const {
    if (path == "/") {
      Reply r{200, page, "text/html; charset=utf-8", {}};
      // Nothing may be fetched from elsewhere: the page's own script and style only.
      r.headers = {{"Content-Security-Policy",
                    "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; "
                    "img-src 'self' data: blob:; connect-src 'self'; base-uri 'none'; form-action 'none'"},
                   {"X-Content-Type-Options", "nosniff"}};
      return r;
    }
    no_params(req.target, path.c_str());
    if (path == "/api/editions") return Reply{200, editions, "application/json", {}};
    if (path == "/api/grounds") return Reply{200, grounds, "application/json", {}};
    nlohmann::json j = {{"status", "ok"},
                        {"engine_version", kEngineVersion},
                        {"workers", pool->workers()},
                        {"busy", pool->busy()},
                        {"queued", pool->queued()},
                        {"workers_started", pool->spawned()},
                        {"connections", http->connections()},
                        {"limits",
                         {{"max_body_bytes", opt.max_body_bytes},
                          {"max_record_bytes", opt.max_record_bytes},
                          {"max_record_samples", opt.max_record_samples},
                          {"max_grid_points", opt.max_grid_points},
                          {"max_queued", opt.max_queued},
                          {"max_connections", opt.max_connections},
                          {"header_timeout_s", opt.header_timeout_s},
                          {"body_timeout_s", opt.body_timeout_s},
                          {"time_limit_s", opt.time_limit_s}}}};
    return Reply{200, j.dump(2) + "\n", "application/json", {}};
  }
};

Server::Server(ServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Server::~Server() {
  halt();  // a destructor does not wait: listen() has returned, or returns now
  if (impl_) impl_->pool->stop();  // before the HTTP layer goes: the jobs' answers are posted to it
}

int Server::bind(const std::string& host, int port) {
  if (port < 0 || port > 65535) throw Error(fmt::format("serve: port {} is not in 0-65535", port));
  impl_->loopback = is_loopback(host);
  return impl_->http->bind(host, port);
}

bool Server::listen() { return impl_->http->run(); }
void Server::stop() {
  if (!impl_) return;
  // At the end of the grace the pool ends its jobs: each is answered 503 ("the server is
  // stopping", finish()) through its connection, which the HTTP layer still writes.
  impl_->http->shutdown(impl_->opt.stop_grace_s, [impl = impl_.get()] { impl->pool->stop(); });
}
void Server::halt() {
  if (impl_) impl_->http->stop();
}
bool Server::running() const { return impl_->http->running(); }
Server::StopReport Server::stop_report() const {
  const auto r = impl_->http->stop_report();
  return {r.graceful, r.ended_at_grace, r.dropped};
}
const ServerOptions& Server::options() const { return impl_->opt; }

}  // namespace runsafe::serve
