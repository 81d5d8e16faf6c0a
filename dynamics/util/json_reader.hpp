#pragma once
// JsonReader: strict, pointer-tracking access to one JSON object. Every key must be consumed
// (read or explicitly ignored) before finish(), so unknown keys are rejected, not ignored.
// Errors are InputError naming the JSON pointer, the expected form and the value found.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dynamics/core/error.hpp"

namespace glint {

/// Short printable form of a JSON value for error messages.
std::string json_excerpt(const nlohmann::json& value);
/// JSON pointer escaping of one key (~ → ~0, / → ~1).
std::string json_pointer_append(const std::string& base, const std::string& key);

struct Range {
  double min = -1e308, max = 1e308;
  bool min_open = false, max_open = false;  ///< exclusive bounds
  static Range positive() { return {0.0, 1e308, true, false}; }
  static Range non_negative() { return {0.0, 1e308, false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  bool contains(double v) const;
  std::string describe() const;
};

class JsonReader {
 public:
  JsonReader(const nlohmann::json& object, std::string pointer);

  const std::string& pointer() const { return pointer_; }
  std::string at(const std::string& key) const { return json_pointer_append(pointer_, key); }
  bool has(const std::string& key) const { return obj_.contains(key); }
  const nlohmann::json& raw(const std::string& key);  ///< marks key consumed; must exist

  std::string get_string(const std::string& key);
  std::optional<std::string> opt_string(const std::string& key);
  std::string get_enum(const std::string& key, const std::vector<std::string>& allowed);
  std::optional<std::string> opt_enum(const std::string& key, const std::vector<std::string>& allowed);
  /// get_enum / opt_enum as the enum E whose enumerators are listed in `names` order.
  template <typename E>
  E get_enum_as(const std::string& key, const std::vector<std::string>& names) {
    const std::string s = get_enum(key, names);
    return static_cast<E>(std::find(names.begin(), names.end(), s) - names.begin());
  }
  template <typename E>
  std::optional<E> opt_enum_as(const std::string& key, const std::vector<std::string>& names) {
    const std::optional<std::string> s = opt_enum(key, names);
    if (!s) return std::nullopt;
    return static_cast<E>(std::find(names.begin(), names.end(), *s) - names.begin());
  }
  double get_number(const std::string& key, Range range = {});
  std::optional<double> opt_number(const std::string& key, Range range = {});
  double get_number_or(const std::string& key, double fallback, Range range = {});
  std::int64_t get_int(const std::string& key, std::int64_t min, std::int64_t max);
  std::optional<std::int64_t> opt_int(const std::string& key, std::int64_t min, std::int64_t max);
  /// The full unsigned 64-bit range (seeds); negative or fractional values are errors.
  std::uint64_t get_uint64(const std::string& key);
  std::optional<std::uint64_t> opt_uint64(const std::string& key);
  bool get_bool_or(const std::string& key, bool fallback);
  std::vector<double> get_numbers(const std::string& key, size_t count, Range range = {});
  std::optional<std::vector<double>> opt_numbers(const std::string& key, size_t count, Range range = {});
  std::vector<std::string> get_strings(const std::string& key, size_t min_count = 0);
  JsonReader object(const std::string& key);               ///< required sub-object
  std::optional<JsonReader> opt_object(const std::string& key);

  /// Exactly one of `keys` must be present; returns it.
  std::string one_of(const std::vector<std::string>& keys);
  /// Throws on any key not consumed.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, ErrorCode code, const std::string& message) const;

 private:
  const nlohmann::json& need(const std::string& key);
  const nlohmann::json& obj_;
  std::string pointer_;
  std::set<std::string> used_;
};

/// Checks that `value` is an object, naming `pointer` if not.
void require_object(const nlohmann::json& value, const std::string& pointer);
/// Number validation shared by readers: finite and within range.
double checked_number(const nlohmann::json& value, const std::string& pointer, Range range);

}  // namespace glint
