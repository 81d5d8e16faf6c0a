#pragma once
// JSON text to a document, for every JSON file Glint reads (scenarios, sites, bands,
// materials, model descriptors), so all of them report syntax errors the same way:
// InputError(invalid_json) at "origin:line:column".
#include <string>

#include <nlohmann/json.hpp>

namespace glint {

/// Parses JSON text; a syntax error becomes InputError(ErrorCode::invalid_json) located at
/// origin:line:column (origin is usually the file path).
nlohmann::json parse_json_text(const std::string& text, const std::string& origin);

/// Reads and parses a JSON file. InputError(file_not_found, path, not_found_message) if it
/// cannot be opened; syntax errors as parse_json_text.
nlohmann::json read_json_file(const std::string& path, const std::string& not_found_message);

}  // namespace glint
