#include "server/service/assets_cache.hpp"

namespace glint::service {

std::shared_ptr<const server::ObjectAssets> ObjectAssetsCache::find(const server::Scenario& scenario) {
  std::lock_guard<std::mutex> lk(mu_);
  for (auto it = lru_.begin(); it != lru_.end(); ++it)
    if ((*it)->fits(scenario)) {
      lru_.splice(lru_.begin(), lru_, it);
      return lru_.front();
    }
  return nullptr;
}

void ObjectAssetsCache::put(std::shared_ptr<const server::ObjectAssets> assets) {
  std::lock_guard<std::mutex> lk(mu_);
  if (capacity_ == 0) return;
  lru_.push_front(std::move(assets));
  while (lru_.size() > capacity_) lru_.pop_back();
}

}  // namespace glint::service
