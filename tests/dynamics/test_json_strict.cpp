// Strict JSON parsing (issue #11, items 1, 17, 22): depth limit at parse time naming the
// pointer, duplicate keys refused naming the pointer, raw bytes never echoed.
#include <catch2/catch.hpp>

#include <string>

#include "dynamics/core/error.hpp"
#include "dynamics/util/json_parse.hpp"

using namespace glint;

namespace {
InputError parse_error_of(const std::string& text) {
  try {
    parse_json_text(text, "x.json");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("accepted: " << text.substr(0, 80));
  return InputError(ErrorCode::invalid_value, "", "");
}

std::string nested(std::size_t depth, const std::string& open, const std::string& close, const std::string& leaf = "1") {
  std::string s;
  for (std::size_t i = 0; i < depth; ++i) s += open;
  s += leaf;
  for (std::size_t i = 0; i < depth; ++i) s += close;
  return s;
}
}  // namespace

TEST_CASE("JSON nesting up to the limit parses, beyond it is refused at the pointer", "[json][hardening]") {
  CHECK(parse_json_text(nested(kMaxJsonDepth, "[", "]"), "x.json").is_array());
  // 60,000 levels under a known key (crashed in recursive copy/dump before): refused, pointer named.
  const std::string deep = "{\"attitude\": " + nested(60000, "[", "]") + "}";
  const InputError e = parse_error_of(deep);
  CHECK(e.code_name() == "too_deep");
  std::string expect = "/attitude";
  for (std::size_t i = 1; i < kMaxJsonDepth; ++i) expect += "/0";
  CHECK(e.where() == expect);
  // Objects count too; the pointer names keys and array indices.
  const InputError o = parse_error_of("{\"a\": [1, 2, " + nested(kMaxJsonDepth, "{\"k\": ", "}") + "]}");
  CHECK(o.code_name() == "too_deep");
  CHECK(o.where().rfind("/a/2/k/k", 0) == 0);
  CHECK(parse_error_of(nested(100000, "[", "]")).code_name() == "too_deep");  // top-level [[[…]]]
}

TEST_CASE("duplicate keys are refused naming the pointer", "[json][hardening]") {
  InputError e = parse_error_of(R"({"time": {"cadence_s": 1, "cadence_s": 2}})");
  CHECK(e.code_name() == "duplicate");
  CHECK(e.where() == "/time/cadence_s");
  e = parse_error_of(R"({"a": [{}, {"x~/y": 1, "x~/y": 1}]})");
  CHECK(e.where() == "/a/1/x~0~1y");
  // The same key in sibling objects is fine.
  CHECK(parse_json_text(R"({"a": {"k": 1}, "b": {"k": 2}, "c": [{"k": 1}, {"k": 2}]})", "x.json")["c"][1]["k"] == 2);
}

TEST_CASE("syntax errors give line:column and never echo raw bytes", "[json][hardening]") {
  const InputError e = parse_error_of("{\n  \"a\": \xff\xfe\x1b[31m\n}");
  CHECK(e.code_name() == "invalid_json");
  CHECK(e.where() == "x.json:2:8");
  const std::string what = e.what();
  for (unsigned char c : what) CHECK((c >= 0x20 || c == '\n' || c == '\t'));
  CHECK(what.find("\xff") == std::string::npos);
}
