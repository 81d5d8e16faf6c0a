// Every JSON file Glint reads reports syntax errors at file:line:column (dynamics/util/json_parse).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "dynamics/core/error.hpp"
#include "dynamics/site/site.hpp"
#include "dynamics/util/json_parse.hpp"

namespace fs = std::filesystem;
using glint::ErrorCode;
using glint::InputError;

namespace {
// A document whose error is on line 3, column 8 (the ']' after "b":).
const char* kBroken = "{\n  \"a\": 1,\n  \"b\": ]\n}";

fs::path scratch(const std::string& tag) {
  const fs::path d = fs::temp_directory_path() / ("glint_json_files_" + tag);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST_CASE("parse_json_text: syntax errors at origin:line:column", "[json]") {
  CHECK(glint::parse_json_text("{\"a\": [1, 2]}", "x.json")["a"][1] == 2);
  try {
    glint::parse_json_text(kBroken, "x.json");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.code() == ErrorCode::invalid_json);
    CHECK(e.where() == "x.json:3:8");
  }
}

TEST_CASE("parse_json_file: missing file and syntax errors", "[json]") {
  const fs::path d = scratch("read");
  try {
    glint::parse_json_file((d / "none.json").string(), "thing");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.code() == ErrorCode::file_not_found);
    CHECK(e.message().find("cannot open the thing") == 0);
  }
  std::ofstream(d / "bad.json") << kBroken;
  try {
    glint::parse_json_file((d / "bad.json").string(), "thing");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.code() == ErrorCode::invalid_json);
    CHECK(e.where() == (d / "bad.json").string() + ":3:8");
  }
}

TEST_CASE("an asset file (sites.json) with a syntax error names line and column", "[json][site]") {
  const fs::path d = scratch("sites");
  std::ofstream(d / "sites.json") << kBroken;
  try {
    glint::load_sites(d.string());
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.code() == ErrorCode::invalid_json);
    CHECK(e.where() == (d / "sites.json").string() + ":3:8");
  }
}
