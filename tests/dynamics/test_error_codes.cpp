// The error vocabulary: one table, documented in docs/errors.md, and the only way product code
// reports errors (no free-string codes, no stray std::logic_error / std::invalid_argument).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "dynamics/core/error.hpp"

namespace fs = std::filesystem;
using namespace glint;

namespace {

const fs::path kRoot = fs::path(GLINT_TEST_DIR).parent_path();

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::set<std::string> table_names() {
  std::set<std::string> names;
  for (const auto& e : kErrorCodes) names.insert(std::string(e.name));
  return names;
}

/// Product sources: everything under dynamics/, renderer/, server/.
std::vector<fs::path> product_sources() {
  std::vector<fs::path> out;
  for (const char* dir : {"dynamics", "renderer", "server"})
    for (const auto& f : fs::recursive_directory_iterator(kRoot / dir))
      if (f.is_regular_file() && (f.path().extension() == ".cpp" || f.path().extension() == ".hpp"))
        out.push_back(f.path());
  REQUIRE(out.size() > 50);
  return out;
}

}  // namespace

TEST_CASE("error codes: names are unique snake_case and round-trip", "[errors]") {
  std::set<std::string> seen;
  const std::regex snake("[a-z][a-z0-9_]*");
  for (const auto& e : kErrorCodes) {
    const std::string n(e.name);
    INFO(n);
    CHECK(std::regex_match(n, snake));
    CHECK(seen.insert(n).second);
    CHECK(to_string(e.code) == e.name);
    REQUIRE(error_code_from_string(e.name).has_value());
    CHECK(*error_code_from_string(e.name) == e.code);
  }
  CHECK_FALSE(error_code_from_string("no_such_code").has_value());
  CHECK(InputError(ErrorCode::out_of_range, "/x", "m").code_name() == "out_of_range");
  CHECK(std::string(InputError(ErrorCode::out_of_range, "/x", "m").what()) == "/x: m");
}

/// docs/errors.md split at its "## HTTP service only" section: the ErrorCode part and the HTTP part.
std::pair<std::string, std::string> errors_doc_parts() {
  const std::string doc = slurp(kRoot / "docs" / "errors.md");
  REQUIRE_FALSE(doc.empty());
  const auto start = doc.find("\n## HTTP service only");
  REQUIRE(start != std::string::npos);
  const auto end = doc.find("\n## ", start + 1);
  return {doc.substr(0, start) + (end == std::string::npos ? "" : doc.substr(end)),
          doc.substr(start, end == std::string::npos ? std::string::npos : end - start)};
}

TEST_CASE("error codes: docs/errors.md lists exactly the codes of the table", "[errors]") {
  const std::string doc = errors_doc_parts().first;
  std::set<std::string> documented;
  const std::regex row(R"(\n\| `([a-z0-9_]+)` \|)");
  for (std::sregex_iterator it(doc.begin(), doc.end(), row), end; it != end; ++it) documented.insert((*it)[1]);
  const auto table = table_names();
  for (const auto& n : table) {
    INFO("undocumented code: " << n);
    CHECK(documented.count(n) == 1);
  }
  for (const auto& n : documented) {
    INFO("documented but not in kErrorCodes: " << n);
    CHECK(table.count(n) == 1);
  }
}

// The service's own codes: the string literals its sources pass to ApiError(status, "code", ...),
// error_response(status, "code", ...) and error_body("code", ...) that are not ErrorCode names.
TEST_CASE("error codes: docs/errors.md lists exactly the HTTP service's own codes", "[errors]") {
  const auto table = table_names();
  std::set<std::string> documented;
  const std::string http = errors_doc_parts().second;
  const std::regex row(R"(\n\| `([a-z0-9_]+)` \| [0-9])");
  for (std::sregex_iterator it(http.begin(), http.end(), row), end; it != end; ++it) documented.insert((*it)[1]);
  REQUIRE(documented.size() > 10);
  std::set<std::string> used;
  const std::regex call(R"re((?:ApiError\(\s*[0-9]+,\s*|error_response\(\s*[0-9]+,\s*|error_body\(\s*)"([a-z0-9_]+)")re");
  for (const char* dir : {"server/service", "server/http"})
    for (const auto& f : fs::recursive_directory_iterator(kRoot / dir)) {
      if (!f.is_regular_file()) continue;
      const std::string text = slurp(f.path());
      for (std::sregex_iterator it(text.begin(), text.end(), call), end; it != end; ++it)
        if (!table.count((*it)[1])) used.insert((*it)[1]);
    }
  REQUIRE(used.size() > 10);  // the scan found the service's throw sites
  for (const auto& n : used) {
    INFO("HTTP code used by the service but not in docs/errors.md's HTTP table: " << n);
    CHECK(documented.count(n) == 1);
  }
  for (const auto& n : documented) {
    INFO("documented as HTTP-only but not given by the service, or an ErrorCode: " << n);
    CHECK(used.count(n) == 1);
    CHECK(table.count(n) == 0);
  }
}

TEST_CASE("error codes: every code the sources use is in the table; no free-string codes", "[errors]") {
  const auto table = table_names();
  const std::regex used(R"(ErrorCode::([a-z0-9_]+))");
  // A string literal where the code goes, or an exception type that bypasses the exit codes.
  const std::regex free_code(R"((InputError|ComputeError)\(\s*")");
  const std::regex stray(R"(throw\s+std::(logic_error|invalid_argument|runtime_error|out_of_range|domain_error)\b)");
  std::size_t uses = 0;
  for (const auto& f : product_sources()) {
    const std::string text = slurp(f);
    INFO(f.string());
    for (std::sregex_iterator it(text.begin(), text.end(), used), end; it != end; ++it) {
      ++uses;
      INFO("code " << (*it)[1]);
      CHECK(table.count((*it)[1]) == 1);
    }
    CHECK_FALSE(std::regex_search(text, free_code));
    CHECK_FALSE(std::regex_search(text, stray));
  }
  CHECK(uses > 100);  // the scan found the throw sites
}

TEST_CASE("GLINT_CHECK throws InternalError naming the condition, only when it fails", "[errors]") {
  CHECK_NOTHROW([] { GLINT_CHECK(1 + 1 == 2, "arithmetic"); }());
  try {
    GLINT_CHECK(1 + 1 == 3, "arithmetic broke");
    FAIL("GLINT_CHECK did not throw");
  } catch (const InternalError& e) {
    const std::string what = e.what();
    CHECK(what.find("arithmetic broke") != std::string::npos);
    CHECK(what.find("1 + 1 == 3") != std::string::npos);
    CHECK(e.code() == ErrorCode::internal);
  }
}
