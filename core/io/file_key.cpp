#include "io/file_key.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <vector>

#include "pipeline/hash.h"

namespace agrimap::io {

Expected<std::uint64_t> quick_file_key(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return Error{path + ": cannot open (" + std::strerror(errno) + ")"};
  const auto size = static_cast<std::uint64_t>(in.tellg());
  constexpr std::uint64_t kPart = 1 << 20;
  pipeline::Hasher h;
  h.add(size);
  std::vector<char> buf;
  auto part = [&](std::uint64_t offset, std::uint64_t n) {
    buf.resize(n);
    in.seekg(static_cast<std::streamoff>(offset));
    in.read(buf.data(), static_cast<std::streamsize>(n));
    h.add(std::string_view(buf.data(), static_cast<std::size_t>(in.gcount())));
  };
  if (size <= 2 * kPart) {
    part(0, size);
  } else {
    part(0, kPart);
    part(size - kPart, kPart);
  }
  if (in.bad()) return Error{path + ": read error"};
  return h.digest();
}

}  // namespace agrimap::io
