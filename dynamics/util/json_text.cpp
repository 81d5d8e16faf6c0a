#include "dynamics/util/json_text.hpp"

#include <fstream>
#include <sstream>

#include "dynamics/core/error.hpp"

namespace glint {

nlohmann::json parse_json_text(const std::string& text, const std::string& origin) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // Translate the byte offset into line:column for people.
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') { ++line; col = 1; } else { ++col; }
    }
    std::string what = e.what();
    auto pos = what.find("syntax error");
    throw InputError(ErrorCode::invalid_json, origin + ":" + std::to_string(line) + ":" + std::to_string(col),
                     "not valid JSON (" + (pos == std::string::npos ? what : what.substr(pos)) + ")");
  } catch (const nlohmann::json::exception& e) {
    // e.g. a number too large for a double (found by fuzzing: tests/fuzz/regressions/scenario/)
    throw InputError(ErrorCode::invalid_json, origin, std::string("not valid JSON (") + e.what() + ")");
  }
}

nlohmann::json read_json_file(const std::string& path, const std::string& not_found_message) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(ErrorCode::file_not_found, path, not_found_message);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_json_text(ss.str(), path);
}

}  // namespace glint
