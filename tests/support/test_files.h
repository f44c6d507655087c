// File helpers shared by every test target (agrimap_add_test puts this folder on the include
// path): fresh scratch folders, whole-file reads and the shared real-data folder.
#pragma once

#include <unistd.h>

#include <cstdlib>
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

// The shared real-data folder: the environment variable AGRIMAP_SHARED_DATA_DIR when set (a
// worktree, a CI runner, or a run with the data hidden), else ../shared/data beside the checkout.
inline std::string shared_data_dir() {
  const char* env = std::getenv("AGRIMAP_SHARED_DATA_DIR");
  return env && *env ? std::string(env) : std::string(AGRIMAP_SHARED_DATA_DIR);
}

// A file of the shared data folder, by its path relative to that folder.
inline std::string shared_data(const std::string& relative) {
  return shared_data_dir() + "/" + relative;
}

// Skips the calling gtest only when the whole shared data folder is absent (an outside
// checkout); a missing file inside it fails the test. Sources that use this or shared_data()
// get the ctest label `data` (agrimap_add_test), and scripts/test.sh fails when one skipped.
#define AGRIMAP_REQUIRE_SHARED_DATA()                                                          \
  if (!std::filesystem::is_directory(agrimap::test::shared_data_dir())) {                      \
    GTEST_SKIP() << "shared data folder " << agrimap::test::shared_data_dir() << " is absent"; \
  }

}  // namespace agrimap::test
