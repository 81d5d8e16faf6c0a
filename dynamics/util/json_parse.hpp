#pragma once
// Strict JSON text → nlohmann::json for every input file Glint reads (scenarios, model.json,
// materials, bands, sites, glTF-side JSON). Beyond the grammar it refuses, at parse time:
//  - nesting deeper than kMaxJsonDepth (deep values crash recursive copy/dump; issue #11),
//  - duplicate keys in one object (the schema is strict: the last one must not silently win).
// Errors are InputError "invalid_json" located at `origin:line:col`, naming the JSON pointer.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace glint {

/// Deepest nesting of arrays/objects accepted (docs/limits.md). The deepest schema path is ~6.
inline constexpr std::size_t kMaxJsonDepth = 64;

nlohmann::json parse_json_text(const std::string& text, const std::string& origin);
/// read_input_file (regular file, size limit) + parse_json_text. `what` names the file kind.
nlohmann::json parse_json_file(const std::string& path, const std::string& what);

}  // namespace glint
