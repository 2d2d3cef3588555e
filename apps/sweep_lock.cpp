// The lock of a sweep's output folder (apps/sweep_lock.hpp).
#include "apps/sweep_lock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.hpp"

namespace fowt::apps {

namespace fs = std::filesystem;

namespace {

const std::string kPrefix = "sweep.lock";

std::string host_name() {
  char h[256] = {};
  if (::gethostname(h, sizeof h - 1) != 0) return "unknown";
  return h;
}

/// Whether process `pid` of this host is gone: no such process, or a zombie (killed, its exit
/// status not yet collected by its parent: it writes nothing any more).
bool process_gone(long pid) {
  if (::kill(static_cast<pid_t>(pid), 0) != 0) return errno == ESRCH;
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(f, line)) return false;
  const std::size_t p = line.rfind(')');  // "PID (COMM) STATE ...": COMM may hold spaces and ')'
  return p != std::string::npos && p + 2 < line.size() && line[p + 2] == 'Z';
}

/// "task-K-of-N" -> N ("" and unparsable: 0).
long split_count(const std::string& share) {
  const std::size_t p = share.rfind("-of-");
  return p == std::string::npos ? 0 : std::strtol(share.c_str() + p + 4, nullptr, 10);
}

bool conflicts(const std::string& a, const std::string& b) {
  return a.empty() || b.empty() || a == b || split_count(a) != split_count(b);
}

struct Holder {
  long pid = 0;
  std::string host, share;
  bool read = false;
};

Holder read_holder(const fs::path& p) {
  Holder h;
  std::ifstream f(p);
  for (std::string k, v; f >> k >> v;) {
    if (k == "pid") h.pid = std::strtol(v.c_str(), nullptr, 10);
    if (k == "host") h.host = v;
  }
  h.read = h.pid > 0 && !h.host.empty();
  return h;
}

/// The live conflicting lock's description ("" if none); stale ones (dead PID, this host) removed.
std::string live_conflict(const fs::path& dir, const std::string& share, const fs::path& mine) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(kPrefix, 0) != 0 || e.path() == mine) continue;
    if (name.find(".tmp") != std::string::npos) continue;
    const std::string other = name.size() > kPrefix.size() + 1 ? name.substr(kPrefix.size() + 1) : "";
    if (!conflicts(share, other)) continue;
    const Holder h = read_holder(e.path());
    if (h.read && h.host == host_name() && process_gone(h.pid)) {
      std::printf("sweep: taking over the stale lock %s (PID %ld on %s is gone)\n", e.path().string().c_str(), h.pid,
                  h.host.c_str());
      std::fflush(stdout);
      fs::remove(e.path(), ec);
      continue;
    }
    if (!h.read) {
      // Being written this instant, or not a lock of ours: a second look before refusing.
      ::usleep(200000);
      if (!fs::exists(e.path())) continue;
      const Holder h2 = read_holder(e.path());
      if (!h2.read) return e.path().string() + " (unreadable: remove it if no sweep is running)";
      return e.path().string() + " (PID " + std::to_string(h2.pid) + " on " + h2.host + ")";
    }
    return e.path().string() + " (PID " + std::to_string(h.pid) + " on " + h.host + ")";
  }
  return "";
}

[[noreturn]] void refuse(const fs::path& dir, const std::string& who) {
  throw InputError("sweep: " + dir.string() + " is being written by another sweep: lock " + who +
                   "; wait for it to finish, use another -o, or remove the lock file if that process is gone");
}

}  // namespace

SweepLock::SweepLock(const fs::path& dir, const std::string& share) {
  path_ = dir / (share.empty() ? kPrefix : kPrefix + "." + share);
  std::ostringstream t;
  t << "pid " << ::getpid() << "\nhost " << host_name() << "\nshare " << (share.empty() ? "all" : share) << "\n";
  text_ = t.str();
  for (int attempt = 0;; ++attempt) {
    const std::string who = live_conflict(dir, share, path_);
    if (!who.empty()) refuse(dir, who);
    // The file itself: written whole under a temporary name, then linked to its name, which fails
    // if it exists (O_EXCL's guarantee, also on NFS).
    const fs::path tmp = path_.string() + ".tmp" + std::to_string(::getpid());
    {
      std::ofstream f(tmp);
      f << text_;
      if (!f.flush()) throw OutputError("cannot write " + tmp.string() + ": " + std::strerror(errno));
    }
    const int rc = ::link(tmp.c_str(), path_.c_str());
    const int err = errno;
    std::error_code ec;
    fs::remove(tmp, ec);
    if (rc == 0) break;
    if (err != EEXIST) throw OutputError("cannot write " + path_.string() + ": " + std::strerror(err));
    const Holder h = read_holder(path_);
    if (attempt == 0 && h.read && h.host == host_name() && process_gone(h.pid)) {
      std::printf("sweep: taking over the stale lock %s (PID %ld on %s is gone)\n", path_.string().c_str(), h.pid, h.host.c_str());
      std::fflush(stdout);
      fs::remove(path_, ec);
      continue;
    }
    refuse(dir, path_.string() + (h.read ? " (PID " + std::to_string(h.pid) + " on " + h.host + ")" : ""));
  }
  // Two processes that checked at the same instant: each sees the other's file now; both back out.
  const std::string who = live_conflict(dir, share, path_);
  if (!who.empty()) {
    std::error_code ec;
    fs::remove(path_, ec);
    refuse(dir, who);
  }
}

SweepLock::~SweepLock() {
  std::ifstream f(path_);
  std::stringstream ss;
  ss << f.rdbuf();
  f.close();
  std::error_code ec;
  if (ss.str() == text_) fs::remove(path_, ec);
}

}  // namespace fowt::apps
