// A named, immutable result of a step (a cloud, a scan, a grid, a trajectory ...), shared
// between the cache, later steps and the views without copying.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <typeinfo>
#include <utility>
#include <vector>

namespace agrimap::pipeline {

// Fallback memory estimate for the step cache; types with heap data overload
// `product_bytes(const T&)` in their own namespace.
template <class T>
std::size_t product_bytes(const T&) {
  return sizeof(T);
}

class Product {
 public:
  Product() = default;
  template <class T>
  static Product make(T value, std::uint64_t key) {
    Product p;
    using agrimap::pipeline::product_bytes;
    p.bytes_ = product_bytes(value);
    p.data_ = std::make_shared<const T>(std::move(value));
    p.type_ = typeid(T).name();
    p.key_ = key;
    return p;
  }
  // nullptr when empty or of another type. Types are compared by mangled name, which is
  // stable across the core library and dlopen'ed plugins.
  template <class T>
  const T* get() const {
    return data_ && type_ == typeid(T).name() ? static_cast<const T*>(data_.get()) : nullptr;
  }
  template <class T>
  std::shared_ptr<const T> shared() const {
    return get<T>() ? std::static_pointer_cast<const T>(data_) : nullptr;
  }
  // The same data under another cache key.
  Product rekeyed(std::uint64_t key) const {
    Product p = *this;
    p.key_ = key;
    return p;
  }
  bool empty() const { return !data_; }
  std::uint64_t key() const { return key_; }         // the cache key of the run that made it
  const std::string& type() const { return type_; }  // mangled, for comparisons
  std::string type_name() const;                     // readable, e.g. agrimap::PointCloudFrame
  std::size_t bytes() const { return bytes_; }

 private:
  std::shared_ptr<const void> data_;
  std::string type_;
  std::uint64_t key_ = 0;
  std::size_t bytes_ = 0;
};

using ProductMap = std::map<std::string, Product>;

// Several messages of one stream in stamp order, e.g. a windowed secondary input.
struct ProductList {
  std::vector<Product> items;
};
inline std::size_t product_bytes(const ProductList& l) {
  std::size_t b = sizeof(l);
  for (const auto& p : l.items) b += p.bytes();
  return b;
}

}  // namespace agrimap::pipeline
