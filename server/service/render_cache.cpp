#include "server/service/render_cache.hpp"

namespace glint::service {

std::shared_ptr<const PreparedView> RenderCache::get(const std::string& key,
                                                     const std::function<std::shared_ptr<const PreparedView>()>& build) {
  {
    std::lock_guard<std::mutex> lk(mu_);
    for (auto it = lru_.begin(); it != lru_.end(); ++it)
      if (it->first == key) {
        lru_.splice(lru_.begin(), lru_, it);
        return lru_.front().second;
      }
  }
  std::shared_ptr<const PreparedView> built = build();
  std::lock_guard<std::mutex> lk(mu_);
  if (capacity_ == 0) return built;
  lru_.emplace_front(key, built);
  while (lru_.size() > capacity_) lru_.pop_back();
  return built;
}

}  // namespace glint::service
