#pragma once
// Method + path-template dispatch ("/v1/jobs/{id}"). The table of templates is also what the
// OpenAPI test compares with server/openapi.json, so the document cannot drift from the code.
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "server/http/http_types.hpp"

namespace glint::service {

using PathParams = std::map<std::string, std::string>;
using RouteHandler = std::function<http::HttpResponse(const http::HttpRequest&, const PathParams&)>;

class Router {
 public:
  void add(const std::string& method, const std::string& path_template, RouteHandler handler);
  /// The response of the matching route; 404 for an unknown path, 405 (with Allow) for a known
  /// path and another method. `route` receives the template matched ("" if none).
  http::HttpResponse dispatch(const http::HttpRequest& request, std::string* route) const;
  /// Every (method, template) served, in registration order.
  std::vector<std::pair<std::string, std::string>> routes() const;

 private:
  struct Route {
    std::string method, path_template;
    std::vector<std::string> segments;
    RouteHandler handler;
  };
  std::vector<Route> routes_;
};

}  // namespace glint::service
