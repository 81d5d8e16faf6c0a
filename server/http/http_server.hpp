#pragma once
// A listening HTTP server (cpprestsdk underneath, hidden here). Every request is turned into
// an HttpRequest, given to the handler on one of `threads` I/O threads, and its HttpResponse is
// sent back. The handler must not throw (a throw becomes a bare 500).
#include <cstddef>
#include <memory>
#include <string>

#include "server/http/http_types.hpp"

namespace glint::http {

struct HttpServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::size_t max_body_bytes = 8u << 20;  ///< bodies past this are not read (request.body_too_large)
  int timeout_s = 30;                     ///< socket timeout of the underlying library
  int threads = 32;                       ///< handler threads (process-wide, set once)
};

class HttpServer {
 public:
  HttpServer(HttpServerOptions options, HttpHandler handler);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  /// Binds and starts accepting; InputError (io_error) naming --host/--port on failure.
  void start();
  /// Stops accepting and waits for requests in flight (idempotent).
  void stop();
  /// "http://host:port".
  std::string url() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glint::http
