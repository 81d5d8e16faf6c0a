#include "server/service/api_error.hpp"

namespace glint::service {

nlohmann::json error_body(const std::string& code, const std::string& message, const std::string& field) {
  return {{"error", {{"code", code}, {"message", message}, {"field", field}}}};
}

http::HttpResponse error_response(int status, const std::string& code, const std::string& message,
                                  const std::string& field) {
  return json_response(status, error_body(code, message, field));
}

http::HttpResponse json_response(int status, const nlohmann::json& body) {
  http::HttpResponse r;
  r.status = status;
  r.content_type = "application/json";
  r.body = body.dump();
  return r;
}

}  // namespace glint::service
