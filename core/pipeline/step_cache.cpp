#include "pipeline/step_cache.h"

namespace agrimap::pipeline {

const ProductMap* StepCache::find(std::uint64_t key) {
  auto it = entries_.find(key);
  if (it == entries_.end()) return nullptr;
  order_.splice(order_.begin(), order_, it->second.lru);
  return &it->second.outputs;
}

void StepCache::put(std::uint64_t key, const ProductMap& outputs) {
  std::size_t bytes = 0;
  for (const auto& [name, p] : outputs) bytes += p.bytes() + name.size();
  if (auto it = entries_.find(key); it != entries_.end()) {
    bytes_ -= it->second.bytes;
    order_.erase(it->second.lru);
    entries_.erase(it);
  }
  order_.push_front(key);
  entries_[key] = Entry{outputs, bytes, order_.begin()};
  bytes_ += bytes;
  // Keep at least the newest entry even when it alone exceeds the budget.
  while (bytes_ > budget_ && order_.size() > 1) {
    const std::uint64_t victim = order_.back();
    order_.pop_back();
    bytes_ -= entries_[victim].bytes;
    entries_.erase(victim);
  }
}

void StepCache::clear() {
  entries_.clear();
  order_.clear();
  bytes_ = 0;
}

}  // namespace agrimap::pipeline
