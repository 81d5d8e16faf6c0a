#include "server/service/job_store.hpp"

#include <sqlite3.h>

#include <stdexcept>

#include "dynamics/core/error.hpp"

namespace glint::service {

const char* to_string(JobState s) {
  switch (s) {
    case JobState::queued: return "queued";
    case JobState::running: return "running";
    case JobState::done: return "done";
    case JobState::failed: return "failed";
    case JobState::cancelled: return "cancelled";
  }
  return "failed";
}

JobState job_state_from(const std::string& s) {
  for (JobState st : {JobState::queued, JobState::running, JobState::done, JobState::failed, JobState::cancelled})
    if (s == to_string(st)) return st;
  throw InternalError("job store: unknown state '" + s + "'");
}

namespace {

// One prepared statement, finalised on scope exit; errors become runtime_error (a broken
// store is a server failure, not bad input).
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &st_, nullptr) != SQLITE_OK) fail("prepare");
  }
  ~Statement() { sqlite3_finalize(st_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(st_, i, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(st_, i, v);
    return *this;
  }
  Statement& bind(int i, std::uint64_t v) {
    sqlite3_bind_int64(st_, i, static_cast<sqlite3_int64>(v));
    return *this;
  }
  bool step() {
    const int rc = sqlite3_step(st_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) fail("step");
    return false;
  }
  std::string text(int c) const {
    const unsigned char* p = sqlite3_column_text(st_, c);
    return p ? std::string(reinterpret_cast<const char*>(p), static_cast<std::size_t>(sqlite3_column_bytes(st_, c)))
             : std::string();
  }
  double real(int c) const { return sqlite3_column_double(st_, c); }
  std::uint64_t u64(int c) const { return static_cast<std::uint64_t>(sqlite3_column_int64(st_, c)); }

 private:
  [[noreturn]] void fail(const char* what) const {
    throw ComputeError(ErrorCode::io_error, std::string("job store ") + what + ": " + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* st_ = nullptr;
};

constexpr const char* kColumns =
    "id, kind, state, created_s, started_s, finished_s, epochs_total, epochs_done, error, request, result_bytes";

JobRecord read_row(const Statement& s) {
  JobRecord j;
  j.id = s.text(0);
  j.kind = s.text(1);
  j.state = job_state_from(s.text(2));
  j.created_s = s.real(3);
  j.started_s = s.real(4);
  j.finished_s = s.real(5);
  j.epochs_total = s.u64(6);
  j.epochs_done = s.u64(7);
  const std::string err = s.text(8);
  j.error = err.empty() ? nlohmann::json() : nlohmann::json::parse(err);
  j.request = s.text(9);
  j.result_bytes = s.u64(10);
  return j;
}

}  // namespace

JobStore::JobStore(const std::string& path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr) !=
      SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw InputError(ErrorCode::io_error, "--data-dir", "cannot open the job database " + path + ": " + msg);
  }
  sqlite3_busy_timeout(db_, 5000);
  // WAL: readers never block the writer; synchronous=NORMAL is durable across a process crash
  // (the SIGKILL case) and only risks the last commits on a power loss.
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=NORMAL");
  exec(
      "CREATE TABLE IF NOT EXISTS jobs ("
      " seq INTEGER PRIMARY KEY AUTOINCREMENT, id TEXT UNIQUE NOT NULL, kind TEXT NOT NULL, state TEXT NOT NULL,"
      " created_s REAL NOT NULL, started_s REAL NOT NULL DEFAULT 0, finished_s REAL NOT NULL DEFAULT 0,"
      " epochs_total INTEGER NOT NULL DEFAULT 0, epochs_done INTEGER NOT NULL DEFAULT 0,"
      " error TEXT NOT NULL DEFAULT '', request TEXT NOT NULL, result_bytes INTEGER NOT NULL DEFAULT 0)");
}

JobStore::~JobStore() { sqlite3_close(db_); }

void JobStore::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : "unknown";
    sqlite3_free(err);
    throw ComputeError(ErrorCode::io_error, std::string("job store: ") + msg + " in " + sql);
  }
}

void JobStore::insert(const JobRecord& j) {
  std::lock_guard<std::mutex> lk(mu_);
  Statement s(db_,
              "INSERT INTO jobs (id, kind, state, created_s, epochs_total, request) VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
  s.bind(1, j.id).bind(2, j.kind).bind(3, std::string(to_string(j.state))).bind(4, j.created_s);
  s.bind(5, j.epochs_total).bind(6, j.request);
  s.step();
}

std::optional<JobRecord> JobStore::get(const std::string& id) {
  std::lock_guard<std::mutex> lk(mu_);
  Statement s(db_, (std::string("SELECT ") + kColumns + " FROM jobs WHERE id = ?1").c_str());
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_row(s);
}

void JobStore::mark_running(const std::string& id, double started_s) {
  std::lock_guard<std::mutex> lk(mu_);
  Statement s(db_, "UPDATE jobs SET state = 'running', started_s = ?2, epochs_done = 0 WHERE id = ?1");
  s.bind(1, id).bind(2, started_s);
  s.step();
}

void JobStore::set_progress(const std::string& id, std::uint64_t done) {
  std::lock_guard<std::mutex> lk(mu_);
  Statement s(db_, "UPDATE jobs SET epochs_done = ?2 WHERE id = ?1");
  s.bind(1, id).bind(2, done);
  s.step();
}

void JobStore::mark_final(const std::string& id, JobState state, double finished_s, const nlohmann::json& error,
                          std::uint64_t result_bytes) {
  std::lock_guard<std::mutex> lk(mu_);
  Statement s(db_,
              "UPDATE jobs SET state = ?2, finished_s = ?3, error = ?4, result_bytes = ?5,"
              " epochs_done = CASE WHEN ?2 = 'done' THEN epochs_total ELSE epochs_done END WHERE id = ?1");
  s.bind(1, id).bind(2, std::string(to_string(state))).bind(3, finished_s);
  s.bind(4, error.is_null() ? std::string() : error.dump()).bind(5, result_bytes);
  s.step();
}

int JobStore::requeue_running() {
  std::lock_guard<std::mutex> lk(mu_);
  Statement s(db_, "UPDATE jobs SET state = 'queued', started_s = 0, epochs_done = 0 WHERE state = 'running'");
  s.step();
  return sqlite3_changes(db_);
}

void JobStore::mark_queued(const std::string& id) {
  std::lock_guard<std::mutex> lk(mu_);
  Statement s(db_, "UPDATE jobs SET state = 'queued', started_s = 0, epochs_done = 0 WHERE id = ?1");
  s.bind(1, id);
  s.step();
}

std::vector<JobRecord> JobStore::in_state(JobState state) {
  std::lock_guard<std::mutex> lk(mu_);
  Statement s(db_, (std::string("SELECT ") + kColumns + " FROM jobs WHERE state = ?1 ORDER BY seq").c_str());
  s.bind(1, std::string(to_string(state)));
  std::vector<JobRecord> out;
  while (s.step()) out.push_back(read_row(s));
  return out;
}

std::vector<JobRecord> JobStore::finished_oldest_first() {
  std::lock_guard<std::mutex> lk(mu_);
  Statement s(db_, (std::string("SELECT ") + kColumns +
                    " FROM jobs WHERE state IN ('done', 'failed', 'cancelled') ORDER BY finished_s, seq")
                       .c_str());
  std::vector<JobRecord> out;
  while (s.step()) out.push_back(read_row(s));
  return out;
}

std::map<JobState, std::int64_t> JobStore::counts() {
  std::lock_guard<std::mutex> lk(mu_);
  std::map<JobState, std::int64_t> out;
  for (JobState st : {JobState::queued, JobState::running, JobState::done, JobState::failed, JobState::cancelled})
    out[st] = 0;
  Statement s(db_, "SELECT state, COUNT(*) FROM jobs GROUP BY state");
  while (s.step()) out[job_state_from(s.text(0))] = static_cast<std::int64_t>(s.u64(1));
  return out;
}

void JobStore::erase(const std::string& id) {
  std::lock_guard<std::mutex> lk(mu_);
  Statement s(db_, "DELETE FROM jobs WHERE id = ?1");
  s.bind(1, id);
  s.step();
}

}  // namespace glint::service
