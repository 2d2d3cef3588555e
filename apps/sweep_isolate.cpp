// A sweep's design stage in a child process (apps/sweep_isolate.hpp).
#include "apps/sweep_isolate.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

#include "core/error.hpp"

extern char** environ;

namespace fowt::apps {

std::string self_executable() {
  char b[4096];
  const ssize_t n = ::readlink("/proc/self/exe", b, sizeof b - 1);
  if (n <= 0) throw Error(std::string("sweep: cannot find this executable (/proc/self/exe): ") + std::strerror(errno));
  return std::string(b, static_cast<std::size_t>(n));
}

std::string run_child(const std::vector<std::string>& args, double max_wall_s) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  if (rc != 0) return std::string("cannot start a child process: ") + std::strerror(rc);
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  bool timed_out = false;
  for (;;) {
    const pid_t w = ::waitpid(pid, &status, max_wall_s > 0.0 ? WNOHANG : 0);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) return std::string("waiting for the child process: ") + std::strerror(errno);
    if (max_wall_s > 0.0 && !timed_out &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > max_wall_s) {
      ::kill(pid, SIGKILL);
      timed_out = true;
    }
    if (max_wall_s > 0.0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  char b[160];
  if (timed_out) {
    std::snprintf(b, sizeof b, "timeout: stopped after --max-wall %g s", max_wall_s);
    return b;
  }
  if (WIFSIGNALED(status)) {
    const int s = WTERMSIG(status);
    const char* name = s == SIGSEGV ? "SIGSEGV" : s == SIGABRT ? "SIGABRT" : s == SIGBUS ? "SIGBUS" : s == SIGFPE ? "SIGFPE"
                       : s == SIGKILL ? "SIGKILL" : s == SIGILL ? "SIGILL" : s == SIGTERM ? "SIGTERM" : s == SIGINT ? "SIGINT" : "";
    std::snprintf(b, sizeof b, "crashed: signal %d%s%s%s", s, *name ? " (" : "", name, *name ? ")" : "");
    return b;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) != 0) {
    std::snprintf(b, sizeof b, "exited with status %d", WEXITSTATUS(status));
    return b;
  }
  return "";
}

}  // namespace fowt::apps
