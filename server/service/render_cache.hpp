#pragma once
// Renders of the same model, pose and settings reuse one engine: loading a model and building
// its BVHs costs ~100× a small render, so POST /v1/render keeps the last few prepared views
// (least recently used out). Entries are immutable and shared: a request keeps its entry alive
// while it renders even if the cache drops it. Results are unchanged (a render is a pure
// function of model, settings, pose, view and key).
#include <cstddef>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "renderer/integrator/render_engine.hpp"
#include "renderer/material/material.hpp"
#include "renderer/model/model.hpp"

namespace glint::service {

struct PreparedView {
  render::Model model;
  render::MaterialLibrary materials;
  render::Pose pose;
  render::JointAngles angles;                    ///< the pose's joint angles [rad] (overlay view)
  std::unique_ptr<render::RenderEngine> engine;  ///< built over model and materials above
};

class RenderCache {
 public:
  explicit RenderCache(std::size_t capacity) : capacity_(capacity) {}
  /// The entry for `key`, built by `build` on a miss (outside the lock; a concurrent miss on
  /// the same key may build twice, and one copy is kept).
  std::shared_ptr<const PreparedView> get(const std::string& key,
                                          const std::function<std::shared_ptr<const PreparedView>()>& build);

 private:
  const std::size_t capacity_;
  std::mutex mu_;
  std::list<std::pair<std::string, std::shared_ptr<const PreparedView>>> lru_;  ///< front = most recent
};

}  // namespace glint::service
