#include "server/service/request_checks.hpp"

#include <random>

#include "server/scenario/scenario.hpp"
#include "server/service/api_error.hpp"

namespace glint::service {

bool is_job_id(const std::string& s) {
  if (s.size() != 32) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

std::string new_job_id() {
  static thread_local std::random_device rd;
  static const char* hex = "0123456789abcdef";
  std::string id;
  for (int w = 0; w < 4; ++w) {
    std::uint32_t v = rd();
    for (int k = 0; k < 8; ++k, v >>= 4) id += hex[v & 15u];
  }
  return id;
}

void check_name(const std::string& name, const std::string& field) {
  bool ok = !name.empty() && name.size() <= 64 && name[0] != '.' && name.find("..") == std::string::npos;
  for (char c : name)
    ok = ok && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
                c == '.' || c == ':');
  if (!ok)
    throw ApiError(400, "invalid_name", "expected a name of letters, digits, '_', '-', '.', ':' (at most 64), got '" +
                                            name.substr(0, 80) + "'", field);
}

namespace {
bool names_a_file(const std::string& key) {
  auto ends = [&](const char* suffix) {
    const std::string s(suffix);
    return key.size() >= s.size() && key.compare(key.size() - s.size(), s.size(), s) == 0;
  };
  return key == "file" || key == "path" || key == "mesh" || key == "filename" || ends("_file") || ends("_path") ||
         ends("_dir");
}

std::string escape_pointer(const std::string& key) {
  std::string out;
  for (char c : key) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return out;
}

void walk(const nlohmann::json& j, const std::string& where) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string here = where + "/" + escape_pointer(it.key());
      if (names_a_file(it.key()))
        throw ApiError(400, "file_reference_refused",
                       "names a file on the server; over HTTP a scenario must carry its data inline (use the "
                       "command line for files)",
                       here);
      walk(it.value(), here);
    }
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) walk(j[i], where + "/" + std::to_string(i));
  }
}
}  // namespace

void refuse_file_references(const nlohmann::json& doc, const std::string& base_pointer) { walk(doc, base_pointer); }

nlohmann::json parse_body(const std::string& body) {
  if (body.empty()) throw ApiError(400, "missing_body", "expected a JSON document in the request body", "");
  return server::parse_json_text(body, "request body");
}

}  // namespace glint::service
