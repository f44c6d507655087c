// File helpers shared by every test target (agrimap_add_test puts this folder on the include
// path): fresh scratch folders, whole-file reads and the shared real-data folder.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace agrimap::test {

// An empty folder <tmp>/<prefix>_<pid>/<name>, removed first if a previous run left it.
inline std::filesystem::path scratch_dir(const std::string& prefix, const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A file of ../shared/data (AGRIMAP_SHARED_DATA_DIR), by its path relative to that folder.
inline std::string shared_data(const std::string& relative) {
  return std::string(AGRIMAP_SHARED_DATA_DIR) + "/" + relative;
}

}  // namespace agrimap::test
