// Shared by the libFuzzer harnesses: the path-based readers get the input through a file
// private to this process.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace agrimap::io::fuzz {

inline std::string write_input(const std::uint8_t* data, std::size_t size, const char* ext) {
  const std::string path = "/tmp/agrimap_fuzz_" + std::to_string(::getpid()) + ext;
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    if (size) std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace agrimap::io::fuzz
