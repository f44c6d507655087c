// Stable 64-bit content hashing (xxHash XXH3) for step-cache keys, project input hashes and
// provenance. Stable across runs and machines, so keys can be printed and compared.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "model/expected.h"

namespace agrimap::pipeline {

class Hasher {
 public:
  Hasher();
  ~Hasher();
  Hasher(const Hasher&) = delete;
  Hasher& operator=(const Hasher&) = delete;
  // Each field is length-prefixed, so ("ab","c") and ("a","bc") hash differently.
  Hasher& add(std::string_view bytes);
  Hasher& add(std::uint64_t v);
  std::uint64_t digest() const;

 private:
  void* state_;
};

std::string to_hex(std::uint64_t v);
// XXH3-64 of a file's bytes, streamed; an error names the file.
Expected<std::uint64_t> hash_file(const std::string& path);
// "xxh3:<16 hex>": how project files, reports and export provenance record a content hash.
std::string hash_text(std::uint64_t digest);
// hash_text() of a file's bytes; an error names the file.
Expected<std::string> file_hash_text(const std::string& path);

}  // namespace agrimap::pipeline
