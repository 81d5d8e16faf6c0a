// Entry point of the HTTP service module (glint_service.so): `glint serve` after its flags are
// parsed (server/service/cmd_serve.cpp). Everything that needs cpprestsdk, OpenSSL or SQLite is
// in this module; Glint's own code is resolved from the glint executable.
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <memory>

#include "dynamics/core/error.hpp"
#include "dynamics/core/log.hpp"
#include "server/cli/global_options.hpp"
#include "server/http/http_server.hpp"
#include "server/service/glint_service.hpp"
#include "server/service/serve_module.hpp"

namespace glint::cli {

namespace {

std::string self_executable() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("glint");
}

void run_serve(const GlobalOptions& global, service::ServiceConfig cfg) {
  // Signals are taken synchronously by this thread; every thread started after this line
  // (HTTP pool, job workers, TBB) inherits the blocked mask.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGTERM);
  sigaddset(&stop_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  signal(SIGPIPE, SIG_IGN);  // a client that hangs up must not end the process

  cfg.assets_dir = assets_dir(global);
  cfg.glint_executable = self_executable();
  if (const char* t = std::getenv("GLINT_API_TOKEN"); t && *t) cfg.token = t;
  if (cfg.port < 1 || cfg.port > 65535) throw InputError(ErrorCode::out_of_range, "--port", "expected 1..65535");

  service::GlintService svc(cfg);
  svc.start();
  http::HttpServerOptions ho;
  ho.host = cfg.host;
  ho.port = cfg.port;
  ho.max_body_bytes = cfg.max_body_bytes;
  ho.timeout_s = static_cast<int>(cfg.request_timeout_s);
  // Handler threads: every synchronous slot and waiter may block one, plus room for I/O.
  ho.threads = cfg.render_slots + 2 * cfg.render_queue + 8;
  http::HttpServer server(ho, [&svc](const http::HttpRequest& r) { return svc.handle(r); });
  server.start();
  std::cerr << "glint serve: listening on " << server.url() << "\nglint serve: config " << cfg.describe().dump()
            << std::endl;

  int sig = 0;
  sigwait(&stop_signals, &sig);
  std::cerr << "glint serve: " << (sig == SIGTERM ? "SIGTERM" : "SIGINT") << ", stopping (grace " << cfg.grace_s
            << " s)" << std::endl;
  server.stop();
  svc.shutdown(cfg.grace_s);
  std::cerr << "glint serve: stopped" << std::endl;
}

}  // namespace

}  // namespace glint::cli

extern "C" const glint::service::ServeModule* glint_service_module_v1() {
  static const glint::service::ServeModule table{glint::cli::run_serve};
  return &table;
}
