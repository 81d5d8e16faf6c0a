// The one table format (light curve, geometry, attitude): CSV and JSON carry the same cells,
// no value is an empty cell / null, numbers read back to the same double, rows have every column.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "server/output/table_writer.hpp"

using namespace glint::server;

namespace {
std::string table(TableFormat f) {
  TableText t(f, "glint-test/1", {"name", "x_m", "flags"}, {{"bands", {"V"}}});
  std::string s = t.head();
  const double values[] = {0.1, std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity()};
  for (int i = 0; i < 3; ++i) {
    auto row = t.row(s, static_cast<std::uint64_t>(i));
    row.text("r" + std::to_string(i));
    row.number(values[i]);
    row.flag_set(static_cast<std::uint32_t>(i), {"a", "b"});
    row.end();
  }
  return s + t.tail({{"k", 1}});
}
}  // namespace

TEST_CASE("CSV table: header, shortest numbers, empty cells for no value, ';'-joined flags", "[output][table]") {
  CHECK(table(TableFormat::csv) == "name,x_m,flags\nr0,0.1,\nr1,,a\nr2,,b\n");
}

TEST_CASE("JSON table: format, columns, extra members, one object per row, null for no value", "[output][table]") {
  const std::string text = table(TableFormat::json);
  CHECK(text.rfind("{\"format\":\"glint-test/1\",\n\"columns\":[\"name\",\"x_m\",\"flags\"],\n\"bands\":[\"V\"],\n\"rows\":[\n", 0) == 0);
  const auto j = nlohmann::json::parse(text);
  REQUIRE(j.at("rows").size() == 3);
  CHECK(j["rows"][0]["x_m"].get<double>() == 0.1);
  CHECK(j["rows"][1]["x_m"].is_null());
  CHECK(j["rows"][2]["x_m"].is_null());
  CHECK(j["rows"][1]["flags"] == nlohmann::json({"a"}));
  CHECK(j["rows"][0]["flags"] == nlohmann::json::array());
  CHECK(j["metadata"]["k"] == 1);
}

TEST_CASE("A table row must have one cell per column", "[output][table]") {
  TableText t(TableFormat::csv, "glint-test/1", {"a", "b"});
  std::string s;
  auto short_row = t.row(s, 0);
  short_row.number(1.0);
  CHECK_THROWS_AS(short_row.end(), std::logic_error);
  auto long_row = t.row(s, 1);
  long_row.number(1.0);
  long_row.number(2.0);
  CHECK_THROWS_AS(long_row.number(3.0), std::logic_error);
}
