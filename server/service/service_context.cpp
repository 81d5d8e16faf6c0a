#include "server/service/service_context.hpp"

#include <fstream>
#include <sstream>

#include "server/service/api_error.hpp"

namespace glint::service {

AdmissionGate::Ticket enter_gate(ServiceContext& ctx) {
  AdmissionGate::Ticket t = ctx.gate.enter();
  if (!t)
    throw ApiError(429, "busy",
                   "the server is computing as many synchronous requests as it takes (--render-slots, "
                   "--render-queue); retry shortly");
  return t;
}

std::string read_whole_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ApiError(404, "not_found", what + " does not exist");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

http::HttpResponse file_response(const std::string& path, const std::string& content_type, const std::string& what) {
  http::HttpResponse r;
  r.content_type = content_type;
  r.body = read_whole_file(path, what);
  return r;
}

}  // namespace glint::service
