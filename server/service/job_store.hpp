#pragma once
// Job metadata in SQLite (WAL mode, one connection behind a mutex): what a restart needs to
// lose nothing. Result files live beside the database (see result_files.hpp); this table only
// says which jobs exist, their state, progress and error.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

struct sqlite3;

namespace glint::service {

enum class JobState { queued, running, done, failed, cancelled };
const char* to_string(JobState s);
JobState job_state_from(const std::string& s);
inline bool is_final(JobState s) { return s == JobState::done || s == JobState::failed || s == JobState::cancelled; }

struct JobRecord {
  std::string id;
  std::string kind = "lightcurve";
  JobState state = JobState::queued;
  double created_s = 0, started_s = 0, finished_s = 0;  ///< [s] Unix time; 0 = not yet
  std::uint64_t epochs_total = 0, epochs_done = 0;
  nlohmann::json error;        ///< null, or {"code","message","field"}
  std::string request;         ///< the scenario document as submitted
  std::uint64_t result_bytes = 0;
};

class JobStore {
 public:
  /// Opens (creating) the database; InputError naming --data-dir when it cannot.
  explicit JobStore(const std::string& path);
  ~JobStore();
  JobStore(const JobStore&) = delete;
  JobStore& operator=(const JobStore&) = delete;

  void insert(const JobRecord& job);
  std::optional<JobRecord> get(const std::string& id);
  void mark_running(const std::string& id, double started_s);
  void set_progress(const std::string& id, std::uint64_t done);
  void mark_final(const std::string& id, JobState state, double finished_s, const nlohmann::json& error,
                  std::uint64_t result_bytes);
  /// running -> queued (after a crash or a shutdown that stopped them); returns how many.
  int requeue_running();
  void mark_queued(const std::string& id);
  /// Jobs in `state`, oldest first.
  std::vector<JobRecord> in_state(JobState state);
  /// Finished jobs, oldest first (retention).
  std::vector<JobRecord> finished_oldest_first();
  std::map<JobState, std::int64_t> counts();
  void erase(const std::string& id);

 private:
  void exec(const char* sql);
  sqlite3* db_ = nullptr;
  std::mutex mu_;
};

}  // namespace glint::service
