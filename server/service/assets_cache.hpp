#pragma once
// Object assets (model, materials, bands, engine with its BVHs) of recent light-curve
// submissions, keyed by the scenario's /object and /render sections. Submission checks a
// scenario's references by building them; keeping what it built means the job's run loads
// nothing again, and a repeated model is not loaded at all. Least recently used out; entries
// are immutable and shared (a queued job holds its own reference, see JobManager::submit).
// Results are unchanged: a Simulation over shared assets is the same curve (server/pipeline).
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>

#include "server/pipeline/object_assets.hpp"

namespace glint::service {

class ObjectAssetsCache {
 public:
  explicit ObjectAssetsCache(std::size_t capacity) : capacity_(capacity) {}
  /// Assets built from this scenario's /object and /render, or null.
  std::shared_ptr<const server::ObjectAssets> find(const server::Scenario& scenario);
  void put(std::shared_ptr<const server::ObjectAssets> assets);

 private:
  const std::size_t capacity_;
  std::mutex mu_;
  std::list<std::shared_ptr<const server::ObjectAssets>> lru_;  ///< front = most recent
};

}  // namespace glint::service
