#pragma once
// The real `gimbal` program as a child process for tests: started with an argv vector, its
// stdout and stderr together in a file, waited for with a time limit, signalled.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/paths.h"

extern char** environ;

namespace gimbal::test {

struct Finished {
  int exit_code = -1;   // the exit status, or 128 + the signal that ended it; -1: still running at the limit
  std::string output;   // stdout and stderr
  double seconds = 0;   // wall time from start to end
};

class Child {
 public:
  // Starts argv[0] (a path) with its arguments; output goes to `log`.
  Child(const std::vector<std::string>& argv, const std::filesystem::path& log) : log_(log) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    start_ = std::chrono::steady_clock::now();
    if (posix_spawn(&pid_, args[0], &fa, nullptr, args.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Child() {
    if (pid_ > 0 && !done_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  bool started() const { return pid_ > 0; }
  void signal(int sig) const { kill(pid_, sig); }
  // Waits up to `limit_s`; exit_code -1 when it still runs then (it is killed at destruction).
  Finished wait(double limit_s) {
    Finished f;
    int status = 0;
    while (true) {
      const pid_t r = waitpid(pid_, &status, WNOHANG);
      f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      if (r == pid_) {
        done_ = true;
        f.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        break;
      }
      if (f.seconds > limit_s) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    std::ifstream in(log_);
    std::stringstream ss;
    ss << in.rdbuf();
    f.output = ss.str();
    return f;
  }
  bool running() {
    if (done_) return false;
    int status = 0;
    return waitpid(pid_, &status, WNOHANG) == 0;
  }

 private:
  std::filesystem::path log_;
  pid_t pid_ = -1;
  bool done_ = false;
  std::chrono::steady_clock::time_point start_;
};

inline std::filesystem::path gimbal_program() { return binary_dir() / "gimbal"; }

// Runs `gimbal args...` to its end (at most limit_s), output in dir/<name>.log.
inline Finished run_gimbal(const std::vector<std::string>& args, const std::filesystem::path& log,
                           double limit_s = 120) {
  std::vector<std::string> argv = {gimbal_program().string()};
  argv.insert(argv.end(), args.begin(), args.end());
  Child c(argv, log);
  return c.wait(limit_s);
}

// Waits until `pred()` holds (polling every 5 ms), at most limit_s; returns whether it did.
template <class Pred>
bool wait_until(Pred pred, double limit_s) {
  const auto start = std::chrono::steady_clock::now();
  while (!pred()) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > limit_s) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace gimbal::test
