// The SQLite job store: state transitions, what a restart re-queues, retention order.
#include <catch2/catch.hpp>

#include <filesystem>

#include "server/service/job_store.hpp"
#include "server/service/api_error.hpp"
#include "server/service/request_checks.hpp"

using namespace glint::service;

namespace {
struct TempDb {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("glint-test-store-" + new_job_id());
  TempDb() { std::filesystem::create_directories(dir); }
  ~TempDb() { std::filesystem::remove_all(dir); }
  std::string path() const { return (dir / "jobs.sqlite").string(); }
};
JobRecord job(const std::string& id, double created) {
  JobRecord j;
  j.id = id;
  j.created_s = created;
  j.epochs_total = 10;
  j.request = R"({"schema":"glint.scenario/1"})";
  return j;
}
}  // namespace

TEST_CASE("job store keeps jobs across reopen and re-queues running ones", "[service][store]") {
  TempDb t;
  const std::string a = new_job_id(), b = new_job_id(), c = new_job_id();
  {
    JobStore s(t.path());
    s.insert(job(a, 1));
    s.insert(job(b, 2));
    s.insert(job(c, 3));
    s.mark_running(a, 10);
    s.set_progress(a, 4);
    s.mark_running(b, 11);
    s.mark_final(b, JobState::failed, 12, {{"code", "x"}, {"message", "m"}, {"field", ""}}, 0);
    auto got = s.get(a);
    REQUIRE(got);
    CHECK(got->state == JobState::running);
    CHECK(got->epochs_done == 4);
  }  // closed as a crash would leave it (WAL on disk)
  JobStore s(t.path());
  CHECK(s.requeue_running() == 1);
  const auto queued = s.in_state(JobState::queued);
  REQUIRE(queued.size() == 2);
  CHECK(queued[0].id == a);  // submission order kept
  CHECK(queued[1].id == c);
  CHECK(queued[0].epochs_done == 0);
  CHECK(s.get(b)->error.at("code") == "x");
  CHECK(s.counts().at(JobState::failed) == 1);
  s.mark_final(a, JobState::done, 20, nullptr, 123);
  CHECK(s.get(a)->epochs_done == 10);  // done means every epoch
  CHECK(s.get(a)->result_bytes == 123);
  const auto fin = s.finished_oldest_first();
  REQUIRE(fin.size() == 2);
  CHECK(fin[0].id == b);
  s.erase(b);
  CHECK_FALSE(s.get(b));
}

TEST_CASE("ids and names", "[service][security]") {
  for (int i = 0; i < 100; ++i) CHECK(is_job_id(new_job_id()));
  CHECK_FALSE(is_job_id("../../../../etc/passwd0000000000"));
  CHECK_FALSE(is_job_id(std::string(32, 'A')));
  CHECK_FALSE(is_job_id(std::string(31, 'a')));
  CHECK_NOTHROW(check_name("goes8", "/model"));
  CHECK_NOTHROW(check_name("builtin:sphere", "/model"));
  for (const char* bad : {"..", "../x", "a/b", ".hidden", "", "a\\b", "x..y"}) CHECK_THROWS(check_name(bad, "/model"));
}

TEST_CASE("file references anywhere in a scenario are refused with their pointer", "[service][security]") {
  auto pointer_of = [](const nlohmann::json& j) {
    try {
      refuse_file_references(j);
    } catch (const std::exception& e) {
      return std::string(dynamic_cast<const glint::service::ApiError&>(e).field());
    }
    return std::string();
  };
  CHECK(pointer_of(nlohmann::json::parse(R"({"attitude":{"model":"tabulated","file":"/etc/passwd"}})")) == "/attitude/file");
  CHECK(pointer_of(nlohmann::json::parse(R"({"a":[{"b":{"tle_file":"x"}}]})")) == "/a/0/b/tle_file");
  CHECK(pointer_of(nlohmann::json::parse(R"({"a/b":{"mesh":"x"}})")) == "/a~1b/mesh");
  CHECK(pointer_of(nlohmann::json::parse(R"({"object":{"model":"goes8"},"render":{"spp":4}})")).empty());
}
