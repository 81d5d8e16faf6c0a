// The route table compiled into the service equals the paths and methods of the committed
// OpenAPI document (server/openapi.json), both ways.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>

#include "server/service/glint_service.hpp"

using namespace glint;

TEST_CASE("service routes are exactly the OpenAPI paths", "[service][openapi]") {
  std::ifstream in(std::string(GLINT_TEST_DIR) + "/../server/openapi.json");
  REQUIRE(in);
  const auto doc = nlohmann::json::parse(in);
  std::set<std::pair<std::string, std::string>> documented, served;
  for (const auto& [path, ops] : doc.at("paths").items())
    for (const auto& [method, op] : ops.items()) {
      std::string m = method;
      std::transform(m.begin(), m.end(), m.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
      documented.insert({m, path});
    }
  service::ServiceConfig cfg;
  cfg.data_dir = (std::filesystem::temp_directory_path() / "glint-test-service-routes").string();
  cfg.assets_dir = GLINT_ASSETS_DIR;
  {
    service::GlintService svc(cfg);  // not started: no workers, no listener
    for (const auto& r : svc.routes()) served.insert(r);
  }
  std::filesystem::remove_all(cfg.data_dir);
  CHECK(served == documented);
  CHECK(served.size() == 21);  // catches a route lost from both
}

TEST_CASE("constant-time token comparison", "[service][security]") {
  CHECK(service::constant_time_equal("Bearer abc", "Bearer abc"));
  CHECK_FALSE(service::constant_time_equal("Bearer abc", "Bearer abd"));
  CHECK_FALSE(service::constant_time_equal("Bearer ab", "Bearer abc"));
  CHECK_FALSE(service::constant_time_equal("", "Bearer abc"));
  CHECK(service::constant_time_equal("", ""));
}
