#pragma once
// The HTTP vocabulary the service speaks, free of any HTTP library's types: routes, jobs and
// storage see only these structs, so the library behind server/http/http_server.cpp can be
// replaced by changing that folder alone.
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace glint::http {

struct HttpRequest {
  std::string method;                          ///< "GET", "POST", ...
  std::string path;                            ///< decoded path, no query ("/v1/jobs/ab12")
  std::map<std::string, std::string> query;    ///< decoded query parameters
  std::map<std::string, std::string> headers;  ///< names in lower case
  std::string body;
  bool body_too_large = false;                 ///< the adapter stopped reading past the limit
  std::string remote;                          ///< peer address, for logs

  /// Header value or "" (name in lower case).
  std::string header(const std::string& name) const {
    auto it = headers.find(name);
    return it == headers.end() ? std::string() : it->second;
  }
  std::string query_value(const std::string& name) const {
    auto it = query.find(name);
    return it == query.end() ? std::string() : it->second;
  }
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;  ///< extra headers (Location, Retry-After, ...)
};

using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;

}  // namespace glint::http
