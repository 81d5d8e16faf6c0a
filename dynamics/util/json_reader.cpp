#include "dynamics/util/json_reader.hpp"

#include <cmath>
#include <sstream>

namespace glint {

std::string json_excerpt(const nlohmann::json& value) {
  std::string s = value.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::string json_pointer_append(const std::string& base, const std::string& key) {
  std::string k;
  for (char c : key) {
    if (c == '~') k += "~0";
    else if (c == '/') k += "~1";
    else k += c;
  }
  return base + "/" + k;
}

bool Range::contains(double v) const {
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string Range::describe() const {
  std::ostringstream os;
  bool lo = min > -1e307, hi = max < 1e307;
  if (lo && hi) os << (min_open ? "(" : "[") << min << ", " << max << (max_open ? ")" : "]");
  else if (lo) os << (min_open ? "> " : ">= ") << min;
  else if (hi) os << (max_open ? "< " : "<= ") << max;
  else os << "any finite number";
  return os.str();
}

void require_object(const nlohmann::json& value, const std::string& pointer) {
  if (!value.is_object())
    throw InputError(ErrorCode::wrong_type, pointer.empty() ? "/" : pointer, "expected an object, found " + json_excerpt(value));
}

double checked_number(const nlohmann::json& v, const std::string& pointer, Range range) {
  if (!v.is_number()) throw InputError(ErrorCode::wrong_type, pointer, "expected a number, found " + json_excerpt(v));
  double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(ErrorCode::out_of_range, pointer, "expected a finite number");
  if (!range.contains(d))
    throw InputError(ErrorCode::out_of_range, pointer, "expected a number " + range.describe() + ", found " + json_excerpt(v));
  return d;
}

JsonReader::JsonReader(const nlohmann::json& object, std::string pointer) : obj_(object), pointer_(std::move(pointer)) {
  require_object(obj_, pointer_);
}

void JsonReader::fail(const std::string& key, ErrorCode code, const std::string& message) const {
  throw InputError(code, key.empty() ? pointer_ : at(key), message);
}

const nlohmann::json& JsonReader::need(const std::string& key) {
  auto it = obj_.find(key);
  if (it == obj_.end()) fail(key, ErrorCode::missing_field, "required field is missing");
  used_.insert(key);
  return *it;
}

const nlohmann::json& JsonReader::raw(const std::string& key) { return need(key); }

std::string JsonReader::get_string(const std::string& key) {
  const auto& v = need(key);
  if (!v.is_string()) fail(key, ErrorCode::wrong_type, "expected a string, found " + json_excerpt(v));
  return v.get<std::string>();
}

std::optional<std::string> JsonReader::opt_string(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return get_string(key);
}

std::string JsonReader::get_enum(const std::string& key, const std::vector<std::string>& allowed) {
  std::string s = get_string(key);
  for (const auto& a : allowed)
    if (a == s) return s;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
  fail(key, ErrorCode::invalid_value, "expected one of " + list + ", found \"" + s + "\"");
}

std::optional<std::string> JsonReader::opt_enum(const std::string& key, const std::vector<std::string>& allowed) {
  if (!has(key)) return std::nullopt;
  return get_enum(key, allowed);
}

double JsonReader::get_number(const std::string& key, Range range) { return checked_number(need(key), at(key), range); }

std::optional<double> JsonReader::opt_number(const std::string& key, Range range) {
  if (!has(key)) return std::nullopt;
  return get_number(key, range);
}

double JsonReader::get_number_or(const std::string& key, double fallback, Range range) {
  return has(key) ? get_number(key, range) : fallback;
}

std::int64_t JsonReader::get_int(const std::string& key, std::int64_t min, std::int64_t max) {
  const auto& v = need(key);
  if (!v.is_number_integer())
    fail(key, ErrorCode::wrong_type, "expected an integer, found " + json_excerpt(v));
  // An unsigned literal above INT64_MAX is out of range, not clamped (issue #11, item 16).
  if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
    fail(key, ErrorCode::out_of_range, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], found " + json_excerpt(v));
  const std::int64_t i = v.get<std::int64_t>();
  if (i < min || i > max)
    fail(key, ErrorCode::out_of_range, "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], found " + json_excerpt(v));
  return i;
}

std::uint64_t JsonReader::get_uint64(const std::string& key) {
  const auto& v = need(key);
  if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<std::int64_t>() < 0))
    fail(key, v.is_number_integer() ? ErrorCode::out_of_range : ErrorCode::wrong_type,
         "expected an integer in [0, 18446744073709551615], found " + json_excerpt(v));
  return v.get<std::uint64_t>();
}

std::optional<std::uint64_t> JsonReader::opt_uint64(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return get_uint64(key);
}

std::optional<std::int64_t> JsonReader::opt_int(const std::string& key, std::int64_t min, std::int64_t max) {
  if (!has(key)) return std::nullopt;
  return get_int(key, min, max);
}

bool JsonReader::get_bool_or(const std::string& key, bool fallback) {
  if (!has(key)) return fallback;
  const auto& v = need(key);
  if (!v.is_boolean()) fail(key, ErrorCode::wrong_type, "expected true or false, found " + json_excerpt(v));
  return v.get<bool>();
}

std::vector<double> JsonReader::get_numbers(const std::string& key, size_t count, Range range) {
  const auto& v = need(key);
  if (!v.is_array() || (count && v.size() != count))
    fail(key, ErrorCode::wrong_type, "expected an array of " + (count ? std::to_string(count) + " " : std::string()) + "numbers, found " + json_excerpt(v));
  std::vector<double> out;
  for (size_t i = 0; i < v.size(); ++i) out.push_back(checked_number(v[i], at(key) + "/" + std::to_string(i), range));
  return out;
}

std::optional<std::vector<double>> JsonReader::opt_numbers(const std::string& key, size_t count, Range range) {
  if (!has(key)) return std::nullopt;
  return get_numbers(key, count, range);
}

std::vector<std::string> JsonReader::get_strings(const std::string& key, size_t min_count) {
  const auto& v = need(key);
  if (!v.is_array()) fail(key, ErrorCode::wrong_type, "expected an array of strings, found " + json_excerpt(v));
  if (v.size() < min_count) fail(key, ErrorCode::out_of_range, "expected at least " + std::to_string(min_count) + " entries, found " + std::to_string(v.size()));
  std::vector<std::string> out;
  for (size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string())
      throw InputError(ErrorCode::wrong_type, at(key) + "/" + std::to_string(i), "expected a string, found " + json_excerpt(v[i]));
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

JsonReader JsonReader::object(const std::string& key) { return JsonReader(need(key), at(key)); }

std::optional<JsonReader> JsonReader::opt_object(const std::string& key) {
  if (!has(key)) return std::nullopt;
  return object(key);
}

std::string JsonReader::one_of(const std::vector<std::string>& keys) {
  std::string found;
  std::string list;
  for (const auto& k : keys) {
    list += (list.empty() ? "\"" : ", \"") + k + "\"";
    if (has(k)) {
      if (!found.empty()) fail(k, ErrorCode::conflicting_fields, "give only one of " + list + "... (both \"" + found + "\" and \"" + k + "\" are present)");
      found = k;
    }
  }
  if (found.empty()) fail("", ErrorCode::missing_field, "expected exactly one of " + list);
  return found;
}

void JsonReader::finish() const {
  for (auto it = obj_.begin(); it != obj_.end(); ++it) {
    if (!used_.count(it.key()))
      throw InputError(ErrorCode::unknown_field, at(it.key()), "unknown field (not part of the schema; check its spelling)");
  }
}

}  // namespace glint
