// HTTP service benchmark: small renders (GOES 8, 64×64, 16 samples per pixel) through
// `glint serve`'s server on loopback at concurrency 1 and 8 — requests/s, p50 and p99 latency,
// the overhead per request against calling the same route code in-process and against the bare
// render — and a ~1-second light-curve job submitted over HTTP (?wait=true) against
// run_simulation on the same scenario. Resident memory before and at the peak under load.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "renderer/integrator/render_engine.hpp"
#include "renderer/material/material.hpp"
#include "server/cli/render_model.hpp"
#include "server/http/http_server.hpp"
#include "server/pipeline/run_simulation.hpp"
#include "server/service/glint_service.hpp"

using namespace glint;
using Clock = std::chrono::steady_clock;

namespace {

const char* kRender =
    R"({"model":"goes8","sun_dir_body":[1,0,0],"obs_dir_body":[0.8,0.6,0],"resolution":64,"spp":16})";

long rss_kib() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return 0;
}

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// One blocking HTTP/1.1 request on a fresh loopback connection (what a simple client does).
int http_post(int port, const std::string& path, const std::string& body, std::string* response_body = nullptr) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    close(fd);
    return -1;
  }
  const std::string req = "POST " + path + " HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                          "Connection: close\r\nContent-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body;
  for (std::size_t sent = 0; sent < req.size();) {
    const ssize_t n = send(fd, req.data() + sent, req.size() - sent, 0);
    if (n <= 0) break;
    sent += static_cast<std::size_t>(n);
  }
  std::string resp;
  char buf[65536];
  for (ssize_t n; (n = recv(fd, buf, sizeof buf, 0)) > 0;) resp.append(buf, static_cast<std::size_t>(n));
  close(fd);
  if (resp.size() < 12) return -1;
  if (response_body) {
    const auto p = resp.find("\r\n\r\n");
    *response_body = p == std::string::npos ? std::string() : resp.substr(p + 4);
  }
  return std::stoi(resp.substr(9, 3));
}

struct Stats {
  double rps = 0, p50 = 0, p99 = 0;
  int non200 = 0;
};

Stats measure(int concurrency, int requests, const std::function<int()>& one) {
  std::vector<double> lat(static_cast<std::size_t>(requests));
  std::atomic<int> next{0}, bad{0};
  const auto t0 = Clock::now();
  std::vector<std::thread> pool;
  for (int c = 0; c < concurrency; ++c)
    pool.emplace_back([&] {
      for (int i; (i = next.fetch_add(1)) < requests;) {
        const auto t = Clock::now();
        if (one() != 200) ++bad;
        lat[static_cast<std::size_t>(i)] = ms_since(t);
      }
    });
  for (auto& t : pool) t.join();
  const double wall_s = ms_since(t0) / 1000.0;
  std::sort(lat.begin(), lat.end());
  return {requests / wall_s, lat[lat.size() / 2], lat[std::min(lat.size() - 1, lat.size() * 99 / 100)], bad.load()};
}

void print(const char* label, const Stats& s) {
  std::printf("  %-38s %7.1f req/s   p50 %7.2f ms   p99 %7.2f ms%s\n", label, s.rps, s.p50, s.p99,
              s.non200 ? ("   (" + std::to_string(s.non200) + " not 200)").c_str() : "");
}

}  // namespace

int main() {
  const std::string assets = GLINT_ASSETS_DIR;
  const auto data = std::filesystem::temp_directory_path() / "glint_bench_http";
  std::filesystem::remove_all(data);
  service::ServiceConfig cfg;
  cfg.data_dir = data.string();
  cfg.assets_dir = assets;
  cfg.render_slots = 8;  // the benchmark's concurrency: measure overhead, not admission
  cfg.render_queue = 16;
  cfg.workers = 1;
  const int port = 18000 + static_cast<int>(getpid() % 2000);
  cfg.port = port;
  service::GlintService svc(cfg);
  svc.start();
  http::HttpServerOptions ho;
  ho.port = port;
  ho.threads = 48;
  http::HttpServer server(ho, [&svc](const http::HttpRequest& r) { return svc.handle(r); });
  server.start();
  const long rss0 = rss_kib();

  // The pipeline called directly: the same engine render on a prepared model (the service keeps
  // prepared views of recent requests, so a repeated render costs the same there).
  cli::GlobalOptions g;
  g.assets_dir = assets;
  const auto materials = render::MaterialLibrary::load_directory(assets + "/materials");
  const Eigen::Vector3d sun(1, 0, 0), obs = Eigen::Vector3d(0.8, 0.6, 0).normalized();
  const auto rm = cli::load_render_model(g, "goes8", "", sun);
  render::RenderSettings rs;
  rs.spp = 16;
  rs.resolution = 64;
  const auto engine = render::make_path_tracer(rm.model, materials, rs);
  auto bare = [&] {
    engine->render(rm.pose, render::ViewGeometry{sun, obs, std::nullopt}, {}, nullptr);
    return 200;
  };
  http::HttpRequest req;
  req.method = "POST";
  req.path = "/v1/render";
  req.body = kRender;
  auto in_process = [&] { return svc.handle(req).status; };
  auto over_http = [&] { return http_post(port, "/v1/render", kRender); };
  for (int i = 0; i < 5; ++i) over_http();  // warm caches and the thread pool

  // The machine is shared: the three ways are interleaved in rounds and the medians of the
  // rounds' figures reported, so a load swing hits all three alike.
  const int rounds = 5, n = 40;
  std::printf("renders: GOES 8, 64x64, 16 spp, %u hardware threads, %d rounds of %d requests each way\n",
              std::thread::hardware_concurrency(), rounds, n);
  auto median_of = [](std::vector<Stats> v) {
    Stats m;
    auto med = [&](auto get) {
      std::vector<double> x;
      for (const auto& s : v) x.push_back(get(s));
      std::sort(x.begin(), x.end());
      return x[x.size() / 2];
    };
    m.rps = med([](const Stats& s) { return s.rps; });
    m.p50 = med([](const Stats& s) { return s.p50; });
    m.p99 = med([](const Stats& s) { return s.p99; });
    for (const auto& s : v) m.non200 += s.non200;
    return m;
  };
  std::vector<Stats> vb1, vp1, vh1, vb8, vh8;
  for (int r = 0; r < rounds; ++r) {
    vh1.push_back(measure(1, n, over_http));
    vp1.push_back(measure(1, n, in_process));
    vb1.push_back(measure(1, n, bare));
  }
  const Stats b1 = median_of(vb1), p1 = median_of(vp1), h1 = median_of(vh1);
  print("pipeline directly, concurrency 1", b1);
  print("route in-process (handle()), conc. 1", p1);
  print("HTTP loopback, concurrency 1", h1);
  std::atomic<long> peak{rss0};
  std::atomic<bool> sampling{true};
  std::thread sampler([&] {
    while (sampling) {
      peak = std::max(peak.load(), rss_kib());
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  for (int r = 0; r < rounds; ++r) {
    vh8.push_back(measure(8, 4 * n, over_http));
    vb8.push_back(measure(8, 4 * n, bare));
  }
  sampling = false;
  sampler.join();
  const Stats b8 = median_of(vb8), h8 = median_of(vh8);
  print("pipeline directly, concurrency 8", b8);
  print("HTTP loopback, concurrency 8", h8);
  std::printf("  overhead per request (p50, conc. 1): HTTP vs direct %.2f ms, HTTP vs in-process handle() %.2f ms (goal <= 2 ms)\n",
              h1.p50 - b1.p50, h1.p50 - p1.p50);
  std::printf("  throughput at concurrency 8: HTTP %.1f%% of direct\n", 100.0 * h8.rps / b8.rps);
  std::printf("  resident memory: %.0f MiB at start, %.0f MiB peak under load\n", rss0 / 1024.0, peak.load() / 1024.0);

  // A ~1-second light-curve job: the demo shortened; run_simulation called directly (it loads
  // the model and builds the BVHs) vs POST ?wait=true, twice: with --asset-cache 0 (submission
  // loads the model once while checking it, the run reuses what it built) and with the default
  // cache (a repeated model is not loaded again). Interleaved; medians of the repetitions.
  nlohmann::json scen = nlohmann::json::parse(std::ifstream(assets + "/scenarios/demo.json"));
  scen["time"] = {{"start_utc", "2005-04-20T05:00:00Z"}, {"duration_s", 300}, {"cadence_s", 5}};
  const server::Scenario sc = server::parse_scenario(scen);
  service::ServiceConfig cold_cfg = cfg;
  cold_cfg.data_dir = (data / "cold").string();
  cold_cfg.asset_cache = 0;
  cold_cfg.port = port + 1;
  service::GlintService cold_svc(cold_cfg);
  cold_svc.start();
  http::HttpServerOptions cold_ho = ho;
  cold_ho.port = cold_cfg.port;
  http::HttpServer cold_server(cold_ho, [&cold_svc](const http::HttpRequest& r) { return cold_svc.handle(r); });
  cold_server.start();
  const int reps = 7;
  std::vector<double> direct, via_cold, via_warm;
  auto job_over_http = [&](int p, std::vector<double>& into) {
    const auto t = Clock::now();
    std::string body;
    const int st = http_post(p, "/v1/lightcurves?wait=true", scen.dump(), &body);
    into.push_back(ms_since(t) / 1000.0);
    if (st != 200) std::printf("  job answered %d: %s\n", st, body.substr(0, 300).c_str());
  };
  for (int rep = 0; rep < reps; ++rep) {
    server::RunOptions ro;
    ro.out_dir = (data / "direct").string();
    ro.progress = Progress::Mode::quiet;
    ro.threads = static_cast<int>(std::thread::hardware_concurrency());
    const auto t = Clock::now();
    server::run_simulation(sc, assets, ro);
    direct.push_back(ms_since(t) / 1000.0);
    job_over_http(cold_cfg.port, via_cold);
    job_over_http(port, via_warm);
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double d = median(direct), c = median(via_cold), w = median(via_warm);
  std::printf("light-curve job (demo, 61 epochs), medians of %d interleaved runs:\n", reps);
  std::printf("  run_simulation directly          %.3f s\n", d);
  std::printf("  HTTP ?wait=true, --asset-cache 0 %.3f s   ratio %.3f  (overhead %+.1f%%, goal <= 5%%)\n", c, c / d,
              100.0 * (c - d) / d);
  std::printf("  HTTP ?wait=true, asset cache on  %.3f s   ratio %.3f  (overhead %+.1f%%)\n", w, w / d, 100.0 * (w - d) / d);
  cold_server.stop();
  cold_svc.shutdown(0);
  server.stop();
  svc.shutdown(0);
  std::filesystem::remove_all(data);
}
