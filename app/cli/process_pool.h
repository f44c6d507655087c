// A small pool of child processes for `sweep`: at most N at once, each started with
// posix_spawn (no shell, no fork of a large address space) with stdout and stderr into a log
// file. Polled, not waited on, so the caller can print progress and react to Ctrl-C.
// (Debian 12's Boost 1.74 has Boost.Process, but it needs Boost.Filesystem linked and
// compiles slowly; posix_spawn + waitpid is all a pool of `agrimap-cli run`s needs.)
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

#include "model/expected.h"

namespace agrimap::cli {

// One job: the command (argv[0] an absolute path) and the file its output goes to.
struct Job {
  std::vector<std::string> argv;
  std::string log;
};

class ProcessPool {
 public:
  explicit ProcessPool(int max_running) : max_(max_running < 1 ? 1 : max_running) {}
  ~ProcessPool() { kill_all(); }

  bool full() const { return static_cast<int>(running_.size()) >= max_; }
  std::size_t running() const { return running_.size(); }
  // Starts `job` as job number `tag`; the error names the command.
  Status start(int tag, const Job& job);
  // Reaps the jobs that ended since the last call: (tag, exit code; 128+signal when killed).
  std::vector<std::pair<int, int>> reap();
  // SIGTERM to every running job (they cancel as on Ctrl-C), then waits for them; SIGKILL
  // after `grace_s` seconds.
  void kill_all(double grace_s = 5.0);

 private:
  int max_;
  std::vector<std::pair<pid_t, int>> running_;  // pid, tag
};

}  // namespace agrimap::cli
