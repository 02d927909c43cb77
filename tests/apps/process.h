#pragma once
// Running a program with a time limit, for the CLI tests and the input fuzzer: how it ended
// (exit code or signal, or killed at the deadline) and what it printed.

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

namespace coons::test {

struct ProcessResult {
  bool exited = false;  ///< ended by exit(); else by `signal` (or killed at the deadline)
  int code = -1;        ///< exit code when `exited`
  int signal = 0;       ///< the signal that ended it, when not `exited`
  bool timedOut = false;
  std::string output;  ///< stdout and stderr, interleaved
  double seconds = 0.0;
};

/// Runs `argv` (argv[0] is the program path) with stdin from /dev/null, killing it (SIGKILL)
/// after `timeoutSeconds`. Output beyond `maxOutput` bytes is dropped. A non-empty
/// `workingDir` is the child's current folder (the run fails with exit 127 when it is absent).
inline ProcessResult RunProcess(const std::vector<std::string>& argv, double timeoutSeconds,
                                std::size_t maxOutput = 1 << 16,
                                const std::string& workingDir = "") {
  ProcessResult r;
  int fds[2];
  // Close-on-exec, so that children started at the same time from other threads do not hold
  // this pipe open (dup2 gives the child its own copies without the flag).
  if (::pipe2(fds, O_CLOEXEC) != 0) return r;
  // Built before the fork: the child of a multithreaded parent only calls what is safe there.
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    return r;
  }
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::dup2(fds[1], 2);
    ::close(fds[0]);
    ::close(fds[1]);
    const int devNull = ::open("/dev/null", O_RDONLY);
    if (devNull >= 0) ::dup2(devNull, 0);
    if (!workingDir.empty() && ::chdir(workingDir.c_str()) != 0) ::_exit(127);
    ::execv(args[0], args.data());
    ::_exit(127);
  }
  ::close(fds[1]);
  const auto deadline = start + std::chrono::duration<double>(timeoutSeconds);
  char buf[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      r.timedOut = true;
      ::kill(pid, SIGKILL);
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready < 0) break;
    if (ready == 0) continue;
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n <= 0) break;  // closed: the child is done (or closed its output)
    if (r.output.size() < maxOutput) r.output.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  if (!r.timedOut) {
    // The output closed; wait for the exit, still within the deadline.
    for (;;) {
      const pid_t done = ::waitpid(pid, &status, WNOHANG);
      if (done == pid) break;
      if (std::chrono::steady_clock::now() >= deadline) {
        r.timedOut = true;
        ::kill(pid, SIGKILL);
        break;
      }
      ::usleep(2000);
    }
  }
  if (r.timedOut) ::waitpid(pid, &status, 0);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (r.timedOut) return r;
  r.exited = WIFEXITED(status);
  if (r.exited) r.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

/// "exit 1", "signal 11", "timed out after 30 s".
inline std::string Describe(const ProcessResult& r) {
  if (r.timedOut) return "timed out after " + std::to_string(static_cast<int>(r.seconds)) + " s";
  if (r.exited) return "exit " + std::to_string(r.code);
  return "signal " + std::to_string(r.signal);
}

}  // namespace coons::test
