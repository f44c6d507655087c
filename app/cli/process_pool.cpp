#include "process_pool.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <thread>

extern char** environ;

namespace agrimap::cli {

Status ProcessPool::start(int tag, const Job& job) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, job.log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<char*> argv;
  for (const auto& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return Error{"cannot start " + job.argv[0] + ": " + std::strerror(rc)};
  running_.emplace_back(pid, tag);
  return {};
}

std::vector<std::pair<int, int>> ProcessPool::reap() {
  std::vector<std::pair<int, int>> ended;
  for (auto it = running_.begin(); it != running_.end();) {
    int status = 0;
    const pid_t r = waitpid(it->first, &status, WNOHANG);
    if (r == 0 || (r < 0 && errno == EINTR)) {
      ++it;
      continue;
    }
    const int code = r < 0                 ? 1
                     : WIFEXITED(status)   ? WEXITSTATUS(status)
                     : WIFSIGNALED(status) ? 128 + WTERMSIG(status)
                                           : 1;
    ended.emplace_back(it->second, code);
    it = running_.erase(it);
  }
  return ended;
}

void ProcessPool::kill_all(double grace_s) {
  if (running_.empty()) return;
  for (const auto& [pid, tag] : running_) ::kill(pid, SIGTERM);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_s);
  while (!running_.empty() && std::chrono::steady_clock::now() < until) {
    reap();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  for (const auto& [pid, tag] : running_) ::kill(pid, SIGKILL);
  for (const auto& [pid, tag] : running_) waitpid(pid, nullptr, 0);
  running_.clear();
}

}  // namespace agrimap::cli
