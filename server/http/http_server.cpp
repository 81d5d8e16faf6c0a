// The cpprestsdk adapter: the only file of Glint that includes cpprest headers.
// Bodies are read asynchronously in chunks (a client that sends half a body holds no handler
// thread, and a body past the limit is never buffered), then the handler runs on the pool.
#include "server/http/http_server.hpp"

#include <cpprest/containerstream.h>
#include <cpprest/http_listener.h>
#include <pplx/threadpool.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <mutex>

#include "dynamics/core/error.hpp"

namespace glint::http {

namespace wh = web::http;
namespace lis = web::http::experimental::listener;

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

HttpRequest convert(const wh::http_request& req) {
  HttpRequest r;
  r.method = req.method();
  const web::uri uri = req.relative_uri();
  r.path = web::uri::decode(uri.path());
  for (const auto& [k, v] : web::uri::split_query(uri.query())) r.query[web::uri::decode(k)] = web::uri::decode(v);
  for (const auto& [k, v] : req.headers()) r.headers[lower(k)] = v;
  r.remote = req.remote_address();
  return r;
}

void send(wh::http_request req, const HttpResponse& res) {
  wh::http_response out(static_cast<wh::status_code>(res.status));
  for (const auto& [k, v] : res.headers) out.headers().add(k, v);
  std::string body = res.body;
  out.set_body(std::move(body), res.content_type);
  req.reply(out).then([](pplx::task<void> t) {
    try {
      t.get();
    } catch (...) {  // the client went away: nothing to tell it
    }
  });
}

struct BodyReader : std::enable_shared_from_this<BodyReader> {
  wh::http_request req;
  HttpRequest converted;
  std::size_t limit;
  HttpHandler* handler;
  concurrency::streams::container_buffer<std::string> buffer;
  std::size_t total = 0;  ///< bytes read (the buffer's string may be longer: it pre-allocates)

  void next() {
    auto self = shared_from_this();
    // Ask for one byte past the limit so a body of exactly the limit is accepted.
    const std::size_t want = std::min<std::size_t>(64 * 1024, limit + 1 - total);
    req.body().read(buffer, want).then([self](pplx::task<std::size_t> t) {
      std::size_t n = 0;
      try {
        n = t.get();
      } catch (...) {
        return;  // connection dropped mid-body: no one to answer
      }
      self->total += n;
      if (self->total > self->limit) {
        self->converted.body_too_large = true;
        self->finish();
      } else if (n == 0) {
        self->converted.body = std::move(self->buffer.collection());
        self->converted.body.resize(self->total);
        self->finish();
      } else {
        self->next();
      }
    });
  }
  void finish() {
    HttpResponse res;
    try {
      res = (*handler)(converted);
    } catch (...) {
      res = HttpResponse{500, "application/json", R"({"error":{"code":"internal","message":"unexpected failure","field":""}})", {}};
    }
    send(req, res);
  }
};

}  // namespace

struct HttpServer::Impl {
  HttpServerOptions options;
  HttpHandler handler;
  std::unique_ptr<lis::http_listener> listener;
  std::mutex mu;
  bool open = false;

  void on_request(wh::http_request req) {
    auto reader = std::make_shared<BodyReader>();
    reader->req = req;
    reader->converted = convert(req);
    reader->limit = options.max_body_bytes;
    reader->handler = &handler;
    const auto declared = req.headers().content_length();
    if (declared > options.max_body_bytes) {  // refused before reading a byte of it
      reader->converted.body_too_large = true;
      reader->finish();
      return;
    }
    reader->next();
  }
};

HttpServer::HttpServer(HttpServerOptions options, HttpHandler handler) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  impl_->handler = std::move(handler);
}

HttpServer::~HttpServer() { stop(); }

std::string HttpServer::url() const { return "http://" + impl_->options.host + ":" + std::to_string(impl_->options.port); }

void HttpServer::start() {
  static std::once_flag pool_once;
  std::call_once(pool_once, [&] {
    try {
      crossplat::threadpool::initialize_with_threads(static_cast<std::size_t>(std::max(4, impl_->options.threads)));
    } catch (const std::exception&) {  // already initialised by an earlier use in this process
    }
  });
  std::lock_guard<std::mutex> lk(impl_->mu);
  lis::http_listener_config cfg;
  cfg.set_timeout(std::chrono::seconds(impl_->options.timeout_s));
  try {
    impl_->listener = std::make_unique<lis::http_listener>(web::uri(url()), cfg);
    auto handler = [impl = impl_.get()](wh::http_request req) { impl->on_request(std::move(req)); };
    impl_->listener->support(handler);
    // cpprestsdk answers OPTIONS itself unless a handler is named for it (CORS is the service's call).
    impl_->listener->support(wh::methods::OPTIONS, handler);
    impl_->listener->open().wait();
  } catch (const std::exception& e) {
    impl_->listener.reset();
    throw InputError(ErrorCode::io_error, "--host/--port", "cannot listen on " + url() + ": " + e.what());
  }
  impl_->open = true;
}

void HttpServer::stop() {
  std::lock_guard<std::mutex> lk(impl_->mu);
  if (!impl_->open) return;
  impl_->open = false;
  try {
    impl_->listener->close().wait();
  } catch (...) {
  }
  impl_->listener.reset();
}

}  // namespace glint::http
