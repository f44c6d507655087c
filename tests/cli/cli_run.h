// Runs agrimap-cli as a user does (no display) for the end-to-end tests: exit code, stdout,
// stderr; plus scratch folders and file reads.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "test_files.h"

namespace agrimap::test {

struct CliResult {
  int code;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline const std::string kCli = std::string(AGRIMAP_BINARY_DIR) + "/bin/agrimap-cli";
inline const std::string kData = shared_data_dir();

inline std::filesystem::path cli_scratch(const std::string& name) {
  return scratch_dir("agrimap_cli_test", name);
}

inline CliResult run_cli(const std::string& args) {
  const std::filesystem::path err = std::filesystem::temp_directory_path() /
                                    ("agrimap_cli_stderr_" + std::to_string(::getpid()) + ".txt");
  // No display: the CLI must never need one.
  const std::string cmd =
      "env -u DISPLAY -u WAYLAND_DISPLAY " + kCli + " " + args + " 2>" + err.string();
  std::FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int status = pclose(p);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, read_bytes(err)};
}

}  // namespace agrimap::test
