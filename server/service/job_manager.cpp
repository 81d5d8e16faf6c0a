#include "server/service/job_manager.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include "dynamics/core/error.hpp"
#include "dynamics/core/log.hpp"
#include "server/service/api_error.hpp"
#include "server/service/job_runner.hpp"
#include "server/service/request_checks.hpp"
#include "server/survey/survey_spec.hpp"

namespace glint::service {

namespace fs = std::filesystem;

namespace {
double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}
double steady_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
std::uint64_t folder_bytes(const fs::path& dir) {
  std::uint64_t n = 0;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec)) n += it->file_size(ec);
  return n;
}
}  // namespace

JobManager::JobManager(const ServiceConfig& config, JobStore& store, Metrics& metrics)
    : config_(config), store_(store), metrics_(metrics) {}

JobManager::~JobManager() { shutdown(0); }

std::string JobManager::result_dir(const std::string& id) const { return config_.data_dir + "/results/" + id; }
std::string JobManager::survey_work_dir(const std::string& id) const { return config_.data_dir + "/surveys/" + id; }

void JobManager::start() {
  fs::create_directories(config_.data_dir + "/results");
  fs::remove_all(config_.data_dir + "/tmp");  // partial outputs of jobs a previous process did not finish
  fs::create_directories(config_.data_dir + "/tmp");
  fs::create_directories(config_.data_dir + "/surveys");  // not cleared: interrupted surveys resume from it
  const int requeued = store_.requeue_running();
  if (requeued > 0) log::info("serve: " + std::to_string(requeued) + " job(s) interrupted earlier are queued again");
  {
    std::lock_guard<std::mutex> lk(mu_);
    for (const JobRecord& j : store_.in_state(JobState::queued)) queue_.push_back(j.id);
    started_ = true;
  }
  for (int i = 0; i < std::max(1, config_.workers); ++i) workers_.emplace_back([this] { worker_loop(); });
  sweeper_ = std::thread([this] { sweeper_loop(); });
}

std::string JobManager::submit(const nlohmann::json& doc, std::uint64_t units, const std::string& kind,
                               std::shared_ptr<const server::ObjectAssets> assets) {
  std::unique_lock<std::mutex> lk(mu_);
  if (stopping_) throw ApiError(503, "shutting_down", "the server is shutting down; submit again after it restarts");
  if (queue_.size() >= static_cast<std::size_t>(config_.queue))
    throw ApiError(429, "queue_full",
                   "the job queue is full (" + std::to_string(config_.queue) + " jobs, --queue); retry later");
  JobRecord j;
  j.id = new_job_id();
  j.created_s = unix_now();
  j.kind = kind;
  j.epochs_total = units;
  j.request = doc.dump();
  store_.insert(j);
  queue_.push_back(j.id);
  if (assets) prepared_[j.id] = std::move(assets);
  lk.unlock();
  work_cv_.notify_one();
  return j.id;
}

JobRecord JobManager::cancel(const std::string& id) {
  std::unique_lock<std::mutex> lk(mu_);
  auto rec = store_.get(id);
  if (!rec) throw ApiError(404, "unknown_job", "no job with id '" + id + "'", "id");
  if (is_final(rec->state))
    throw ApiError(409, "job_finished", std::string("the job is already ") + to_string(rec->state), "id");
  auto q = std::find(queue_.begin(), queue_.end(), id);
  if (q != queue_.end()) {
    queue_.erase(q);
    prepared_.erase(id);
    store_.mark_final(id, JobState::cancelled, unix_now(), nullptr, 0);
    std::error_code ec;
    fs::remove_all(survey_work_dir(id), ec);  // a re-queued survey's finished curves, kept to resume
    lk.unlock();
    final_cv_.notify_all();
  } else if (auto it = live_.find(id); it != live_.end()) {
    it->second->user_cancelled = true;
    it->second->control.cancel();  // the worker records "cancelled" once the epochs in hand are done
  }
  return *store_.get(id);
}

nlohmann::json JobManager::view(const std::string& id) {
  auto rec = store_.get(id);
  if (!rec) throw ApiError(404, "unknown_job", "no job with id '" + id + "'", "id");
  std::uint64_t done = rec->epochs_done, total = rec->epochs_total;
  double elapsed = 0;
  bool cancelling = false;
  {
    std::lock_guard<std::mutex> lk(mu_);
    if (auto it = live_.find(id); it != live_.end() && rec->state == JobState::running) {
      done = it->second->done.load();
      elapsed = steady_now() - it->second->started_steady_s;
      cancelling = it->second->user_cancelled.load();
    }
  }
  const bool survey = rec->kind == "survey";
  nlohmann::json v = {{"id", rec->id},
                      {"kind", rec->kind},
                      {"state", to_string(rec->state)},
                      {survey ? "curves_done" : "epochs_done", done},
                      {survey ? "curves_total" : "epochs_total", total},
                      {"progress", total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 0.0},
                      {"created_unix_s", rec->created_s},
                      {"error", rec->error}};
  if (cancelling) v["cancel_requested"] = true;
  if (rec->started_s > 0) v["started_unix_s"] = rec->started_s;
  if (rec->finished_s > 0) v["finished_unix_s"] = rec->finished_s;
  v["eta_s"] = (rec->state == JobState::running && done > 0)
                   ? nlohmann::json(elapsed / static_cast<double>(done) * static_cast<double>(total - done))
                   : nlohmann::json();
  if (rec->state == JobState::done) {
    v["result"] = (survey ? "/v1/surveys/" : "/v1/lightcurves/") + id;
    v["result_bytes"] = rec->result_bytes;
  }
  return v;
}

bool JobManager::wait_final(const std::string& id, double seconds) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::unique_lock<std::mutex> lk(mu_);
  for (;;) {
    auto rec = store_.get(id);
    if (!rec || is_final(rec->state)) return true;
    if (final_cv_.wait_until(lk, deadline) == std::cv_status::timeout) {
      rec = store_.get(id);
      return !rec || is_final(rec->state);
    }
  }
}

void JobManager::worker_loop() {
  for (;;) {
    std::string id;
    {
      std::unique_lock<std::mutex> lk(mu_);
      work_cv_.wait(lk, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      id = queue_.front();
      queue_.pop_front();
      live_[id] = std::make_shared<Live>();
    }
    run_one(id);
  }
}

void JobManager::run_one(const std::string& id) {
  std::shared_ptr<Live> live;
  std::shared_ptr<const server::ObjectAssets> assets;
  {
    std::lock_guard<std::mutex> lk(mu_);
    live = live_[id];
    if (auto it = prepared_.find(id); it != prepared_.end()) {
      assets = std::move(it->second);
      prepared_.erase(it);
    }
  }
  const std::string tmp = config_.data_dir + "/tmp/" + id;
  const double t0 = steady_now();
  live->started_steady_s = t0;
  JobState final_state = JobState::failed;
  bool survey = false;
  nlohmann::json error;
  std::uint64_t bytes = 0;
  bool requeue = false;
  try {
    auto rec = store_.get(id);
    if (!rec) throw InternalError("job vanished from the store");
    store_.mark_running(id, unix_now());
    survey = rec->kind == "survey";
    live->total = rec->epochs_total;
    if (!survey) fs::remove_all(tmp);
    JobRunOptions o;
    o.assets_dir = config_.assets_dir;
    o.threads = config_.job_threads > 0 ? config_.job_threads
                                        : std::max(1, static_cast<int>(std::thread::hardware_concurrency()) /
                                                          std::max(1, config_.workers));
    o.timeout_s = config_.job_timeout_s;
    o.control = &live->control;
    auto last_write = std::make_shared<std::atomic<double>>(t0);
    auto write_mu = std::make_shared<std::mutex>();
    o.progress = [this, id, live, last_write, write_mu](std::uint64_t done, std::uint64_t) {
      std::uint64_t prev = live->done.load();
      while (prev < done && !live->done.compare_exchange_weak(prev, done)) {
      }
      // The store gets the count at most once a second (a restart re-runs the job anyway).
      const double now = steady_now();
      if (now - last_write->load() < 1.0) return;
      std::unique_lock<std::mutex> lk(*write_mu, std::try_to_lock);
      if (!lk) return;
      last_write->store(now);
      store_.set_progress(id, live->done.load());
    };
    o.assets = std::move(assets);
    const std::string out = survey ? survey_work_dir(id) : tmp;
    o.out_dir = out;
    if (survey) {
      const bool resume = fs::exists(out + "/manifest.json");  // a previous process started it
      run_survey_job(server::parse_survey(nlohmann::json::parse(rec->request), "."), resume, o);
    } else {
      run_lightcurve_job(server::parse_scenario(nlohmann::json::parse(rec->request)), o);
    }
    bytes = folder_bytes(out);
    fs::remove_all(result_dir(id));
    fs::rename(out, result_dir(id));  // the whole result appears at once
    final_state = JobState::done;
  } catch (const server::RunCancelled&) {
    if (live->user_cancelled) {
      final_state = JobState::cancelled;
    } else {
      requeue = true;  // stopped by shutdown: the next start runs it again
    }
  } catch (const JobTimedOut& e) {
    error = error_body("timeout", e.what(), "")["error"];
  } catch (const InputError& e) {
    error = error_body(std::string(e.code_name()), e.message(), e.where())["error"];
  } catch (const ComputeError& e) {
    error = error_body(std::string(e.code_name()), e.what(), "")["error"];
  } catch (const std::exception& e) {
    error = error_body("internal", std::string("internal error: ") + e.what(), "")["error"];
  }
  std::error_code ec;
  fs::remove_all(tmp, ec);
  if (survey && !requeue) fs::remove_all(survey_work_dir(id), ec);  // kept only to resume
  const double took = steady_now() - t0;
  if (requeue) {
    store_.mark_queued(id);
  } else {
    store_.mark_final(id, final_state, unix_now(), error, bytes);
    metrics_.observe_compute(survey ? "survey" : "lightcurve", took);
  }
  {
    std::lock_guard<std::mutex> lk(mu_);
    live_.erase(id);
    if (final_state == JobState::done) mean_job_s_ = 0.8 * mean_job_s_ + 0.2 * took;
  }
  final_cv_.notify_all();
  if (final_state == JobState::done) sweep_cv_.notify_one();  // new bytes: check the size limit
}

std::size_t JobManager::queue_length() const {
  std::lock_guard<std::mutex> lk(mu_);
  return queue_.size();
}

int JobManager::running() const {
  std::lock_guard<std::mutex> lk(mu_);
  return static_cast<int>(live_.size());
}

int JobManager::retry_after_s() const {
  std::lock_guard<std::mutex> lk(mu_);
  const double s = mean_job_s_ * static_cast<double>(queue_.size()) / std::max(1, config_.workers);
  return static_cast<int>(std::clamp(std::ceil(s), 1.0, 3600.0));
}

void JobManager::sweep() {
  const double now = unix_now();
  const double max_age_s = config_.retention_hours * 3600.0;
  std::vector<JobRecord> finished = store_.finished_oldest_first();
  double total = 0;
  for (const auto& j : finished) total += static_cast<double>(j.result_bytes);
  for (const auto& j : finished) {
    const bool too_old = now - j.finished_s > max_age_s;
    const bool too_big = total > config_.retention_bytes;
    if (!too_old && !too_big) continue;
    std::error_code ec;
    fs::remove_all(result_dir(j.id), ec);
    store_.erase(j.id);
    total -= static_cast<double>(j.result_bytes);
    log::info("serve: retention removed job " + j.id + (too_old ? " (age)" : " (total size)"));
  }
}

void JobManager::sweeper_loop() {
  std::unique_lock<std::mutex> lk(mu_);
  while (!stopping_) {
    lk.unlock();
    try {
      sweep();
    } catch (const std::exception& e) {
      log::warn(std::string("serve: retention sweep failed: ") + e.what());
    }
    lk.lock();
    sweep_cv_.wait_for(lk, std::chrono::seconds(60), [&] { return stopping_.load(); });
  }
}

void JobManager::shutdown(double grace_s) {
  std::vector<std::shared_ptr<Live>> running;
  {
    std::lock_guard<std::mutex> lk(mu_);
    if (!started_) return;
    started_ = false;
    stopping_ = true;
  }
  work_cv_.notify_all();
  sweep_cv_.notify_all();
  {
    // Running jobs may finish within the grace period; then they are stopped between epochs.
    std::unique_lock<std::mutex> lk(mu_);
    final_cv_.wait_for(lk, std::chrono::duration<double>(grace_s), [&] { return live_.empty(); });
    for (auto& [id, l] : live_) l->control.cancel();
  }
  for (auto& t : workers_) t.join();
  workers_.clear();
  if (sweeper_.joinable()) sweeper_.join();
}

}  // namespace glint::service
