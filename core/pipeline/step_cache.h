// Least-recently-used store of step outputs by cache key, bounded by an estimate of memory.
#pragma once

#include <cstdint>
#include <list>
#include <unordered_map>

#include "pipeline/product.h"

namespace agrimap::pipeline {

class StepCache {
 public:
  explicit StepCache(std::size_t budget_bytes) : budget_(budget_bytes) {}
  // nullptr on a miss; a hit becomes the most recently used entry.
  const ProductMap* find(std::uint64_t key);
  void put(std::uint64_t key, const ProductMap& outputs);
  void clear();
  std::size_t size() const { return entries_.size(); }
  std::size_t bytes() const { return bytes_; }

 private:
  struct Entry {
    ProductMap outputs;
    std::size_t bytes;
    std::list<std::uint64_t>::iterator lru;
  };
  std::size_t budget_;
  std::size_t bytes_ = 0;
  std::list<std::uint64_t> order_;  // front: most recent
  std::unordered_map<std::uint64_t, Entry> entries_;
};

}  // namespace agrimap::pipeline
