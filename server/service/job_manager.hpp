#pragma once
// Light-curve and survey jobs: a bounded queue in front of a fixed pool of workers, every transition
// recorded in the JobStore, results moved into place atomically (a job's files are written in
// tmp/<id>/ and the folder renamed to results/<id>/ when complete), retention by age and size.
// On start, jobs a crash left running are queued again and every queued job is resumed.
// A survey works in surveys/<id>/ (kept across restarts, so a re-queued survey continues
// from its finished curves) and is renamed to results/<id>/ when complete.
#include <nlohmann/json.hpp>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "server/pipeline/object_assets.hpp"
#include "server/pipeline/run_control.hpp"
#include "server/service/job_store.hpp"
#include "server/service/metrics.hpp"
#include "server/service/service_config.hpp"

namespace glint::service {

class JobManager {
 public:
  JobManager(const ServiceConfig& config, JobStore& store, Metrics& metrics);
  ~JobManager();
  JobManager(const JobManager&) = delete;
  JobManager& operator=(const JobManager&) = delete;

  /// Re-queues what a previous process left, starts the workers and the retention sweeper.
  void start();
  /// Queues a checked scenario document (`kind` "lightcurve", `units` its epochs) or survey
  /// document ("survey", its curves); ApiError 429 (with retry_after_s()) when full. `assets`,
  /// built while checking the scenario, are kept for the run (this process only).
  std::string submit(const nlohmann::json& document, std::uint64_t units, const std::string& kind = "lightcurve",
                     std::shared_ptr<const server::ObjectAssets> assets = nullptr);
  /// Cancels a queued or running job; ApiError 404 unknown, 409 already finished.
  JobRecord cancel(const std::string& id);
  /// The job's public view (state, progress, ETA, error, links); ApiError 404 if unknown.
  nlohmann::json view(const std::string& id);
  /// Waits until the job is final or `seconds` pass; true if final.
  bool wait_final(const std::string& id, double seconds);
  /// Stops taking jobs; running ones get `grace_s` to finish, then stop and are queued again.
  void shutdown(double grace_s);
  /// Deletes finished jobs past the retention limits now (also run periodically).
  void sweep();

  std::size_t queue_length() const;
  int running() const;
  int retry_after_s() const;
  bool accepting() const { return !stopping_.load(); }
  std::string result_dir(const std::string& id) const;
  std::string survey_work_dir(const std::string& id) const;

 private:
  struct Live {
    server::RunControl control;  ///< the job manager cancels through it (user or shutdown)
    std::atomic<bool> user_cancelled{false};
    std::atomic<std::uint64_t> done{0}, total{0};
    double started_steady_s = 0;
  };
  void worker_loop();
  void run_one(const std::string& id);
  void sweeper_loop();

  ServiceConfig config_;
  JobStore& store_;
  Metrics& metrics_;
  mutable std::mutex mu_;
  std::condition_variable work_cv_, final_cv_, sweep_cv_;
  std::deque<std::string> queue_;
  std::map<std::string, std::shared_ptr<Live>> live_;
  std::map<std::string, std::shared_ptr<const server::ObjectAssets>> prepared_;  ///< queued jobs' assets
  std::vector<std::thread> workers_;
  std::thread sweeper_;
  std::atomic<bool> stopping_{false};
  bool started_ = false;
  double mean_job_s_ = 10.0;  ///< running mean of job durations (Retry-After)
};

}  // namespace glint::service
