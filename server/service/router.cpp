#include "server/service/router.hpp"

#include "server/service/api_error.hpp"

namespace glint::service {

namespace {
std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : path) {
    if (c == '/') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool match(const std::vector<std::string>& tmpl, const std::vector<std::string>& path, PathParams* params) {
  if (tmpl.size() != path.size()) return false;
  PathParams p;
  for (std::size_t i = 0; i < tmpl.size(); ++i) {
    const std::string& t = tmpl[i];
    if (t.size() > 2 && t.front() == '{' && t.back() == '}')
      p[t.substr(1, t.size() - 2)] = path[i];
    else if (t != path[i])
      return false;
  }
  if (params) *params = std::move(p);
  return true;
}
}  // namespace

void Router::add(const std::string& method, const std::string& path_template, RouteHandler handler) {
  routes_.push_back({method, path_template, split_path(path_template), std::move(handler)});
}

http::HttpResponse Router::dispatch(const http::HttpRequest& req, std::string* route) const {
  const auto path = split_path(req.path);
  std::string allow;
  for (const Route& r : routes_) {
    PathParams params;
    if (!match(r.segments, path, &params)) continue;
    if (r.method == req.method || (req.method == "HEAD" && r.method == "GET")) {
      if (route) *route = r.path_template;
      return r.handler(req, params);
    }
    allow += (allow.empty() ? "" : ", ") + r.method;
  }
  if (!allow.empty()) {
    if (route) *route = "(method not allowed)";
    auto res = error_response(405, "method_not_allowed", req.method + " is not allowed here (allowed: " + allow + ")");
    res.headers.emplace_back("Allow", allow);
    return res;
  }
  if (route) *route = "(unknown)";
  return error_response(404, "unknown_route", "no route " + req.path.substr(0, 200) + " (see /v1/openapi.json)");
}

std::vector<std::pair<std::string, std::string>> Router::routes() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Route& r : routes_) out.emplace_back(r.method, r.path_template);
  return out;
}

}  // namespace glint::service
