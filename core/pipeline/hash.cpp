#include "pipeline/hash.h"

#include <xxhash.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace agrimap::pipeline {

Hasher::Hasher() : state_(XXH3_createState()) {
  XXH3_64bits_reset(static_cast<XXH3_state_t*>(state_));
}
Hasher::~Hasher() { XXH3_freeState(static_cast<XXH3_state_t*>(state_)); }

Hasher& Hasher::add(std::string_view bytes) {
  add(static_cast<std::uint64_t>(bytes.size()));
  XXH3_64bits_update(static_cast<XXH3_state_t*>(state_), bytes.data(), bytes.size());
  return *this;
}

Hasher& Hasher::add(std::uint64_t v) {
  unsigned char b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
  XXH3_64bits_update(static_cast<XXH3_state_t*>(state_), b, sizeof(b));
  return *this;
}

std::uint64_t Hasher::digest() const {
  return XXH3_64bits_digest(static_cast<XXH3_state_t*>(state_));
}

std::string to_hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

Expected<std::uint64_t> hash_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return Error{path + ": cannot open (" + std::strerror(errno) + ")"};
  XXH3_state_t* st = XXH3_createState();
  XXH3_64bits_reset(st);
  std::vector<char> buf(1 << 20);
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) XXH3_64bits_update(st, buf.data(), n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  const std::uint64_t h = XXH3_64bits_digest(st);
  XXH3_freeState(st);
  if (failed) return Error{path + ": read error"};
  return h;
}

std::string hash_text(std::uint64_t digest) { return "xxh3:" + to_hex(digest); }

Expected<std::string> file_hash_text(const std::string& path) {
  auto h = hash_file(path);
  if (!h.ok()) return Error{h.error()};
  return hash_text(*h);
}

}  // namespace agrimap::pipeline
