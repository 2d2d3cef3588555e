#include "io/output_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "core/error.hpp"

namespace fowt::io {

namespace fs = std::filesystem;

std::string os_error() {
  const int e = errno;
  return e ? std::strerror(e) : "write failed";
}

std::ofstream open_output(const std::string& path, const std::string& who) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(who + ": cannot write " + path + ": it is a folder");
  errno = 0;
  std::ofstream f(path);
  if (!f) throw InputError(who + ": cannot write " + path + ": " + os_error());
  return f;
}

void require_output_dir(const std::string& dir, const std::string& who) {
  const fs::path d = dir.empty() ? fs::path(".") : fs::path(dir);
  std::error_code ec;
  fs::create_directories(d, ec);
  if (ec) throw InputError(who + ": cannot create output folder " + d.string() + ": " + ec.message());
  if (!fs::is_directory(d, ec)) throw InputError(who + ": output folder " + d.string() + " is not a folder");
  // Writable (access(2): for root, only a read-only mount says no; a file that cannot be created
  // is then found when it is opened).
  errno = 0;
  if (::access(d.c_str(), W_OK | X_OK) != 0)
    throw InputError(who + ": cannot write into output folder " + d.string() + ": " + os_error());
}

void check_written(const std::ostream& f, const std::string& path) {
  if (!f) throw OutputError("cannot write " + path + ": " + os_error());
}

void write_text(const std::string& path, const std::string& text, const std::string& who) {
  if (path.empty()) {
    errno = 0;
    std::cout << text << std::flush;
    if (!std::cout) throw OutputError("cannot write the standard output: " + os_error());
    return;
  }
  const std::filesystem::path p(path);
  if (p.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(p.parent_path(), ec);  // a failure shows at the open, named
  }
  std::ofstream f = open_output(path, who);
  f << text;
  close_output(f, path);
}

void close_output(std::ofstream& f, const std::string& path) {
  if (!f) throw OutputError("cannot write " + path + ": " + os_error());
  errno = 0;
  f.flush();
  if (!f) throw OutputError("cannot write " + path + ": " + os_error());
  f.close();
  if (f.fail()) throw OutputError("cannot write " + path + ": " + os_error());
}

StagedOutput::StagedOutput(const std::string& path, const std::string& who) : path_(path), target_(path), write_(path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);  // follows symbolic links
  if (fs::is_directory(st)) throw InputError(who + ": cannot write " + path + ": it is a folder");
  if (fs::exists(st) && !fs::is_regular_file(st)) return;  // a device or a pipe: written as it is
  if (fs::is_symlink(fs::symlink_status(path, ec))) {
    const fs::path t = fs::canonical(path, ec);
    if (!ec) target_ = t.string();
  }
  write_ = target_ + "." + std::to_string(::getpid()) + ".part";
  staged_ = true;
}

StagedOutput::~StagedOutput() {
  if (staged_ && !done_) ::unlink(write_.c_str());
}

void write_staged(const std::string& path, const std::function<void(std::ostream&)>& body, const std::string& who) {
  StagedOutput staged(path, who);
  std::ofstream f = open_output(staged.write_path(), who);
  body(f);
  close_output(f, path);
  staged.commit();
}

void StagedOutput::commit() {
  if (!staged_ || done_) return;
  errno = 0;
  if (std::rename(write_.c_str(), target_.c_str()) != 0)
    throw OutputError("cannot write " + path_ + ": renaming " + write_ + " to it: " + os_error());
  done_ = true;
}

namespace {

/// The pid written in a lock file, or 0.
long lock_holder(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  return n > 0 ? std::strtol(buf, nullptr, 10) : 0;
}

}  // namespace

OutputLock::OutputLock(const std::string& lock_path, const std::string& what, const std::string& who)
    : path_(lock_path) {
  for (int attempt = 0; attempt < 10; ++attempt) {
    errno = 0;
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) throw InputError(who + ": cannot create the lock file " + lock_path + ": " + os_error());
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      const long pid = lock_holder(fd);
      ::close(fd);
      if (e == EWOULDBLOCK)
        throw InputError(who + ": " + what + " is being written by another fowtsim run" +
                         (pid > 0 ? " (pid " + std::to_string(pid) + ")" : std::string()) + ", which holds " +
                         lock_path + "; wait for it to end or give another -o folder");
      errno = e;
      throw InputError(who + ": cannot lock " + lock_path + ": " + os_error());
    }
    // The holder before us may have removed the file between our open and our lock: then the lock
    // is on a file no one else sees; try again with the one at the path.
    struct stat a {}, b {};
    if (::fstat(fd, &a) != 0 || ::stat(lock_path.c_str(), &b) != 0 || a.st_ino != b.st_ino || a.st_dev != b.st_dev) {
      ::close(fd);
      continue;
    }
    // Ours: this process's id (a lock file of a process that died is simply taken over).
    const std::string text = std::to_string(::getpid()) + "\n";
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size())) {
      const std::string why = os_error();
      ::close(fd);
      throw InputError(who + ": cannot write the lock file " + lock_path + ": " + why);
    }
    fd_ = fd;
    return;
  }
  throw InputError(who + ": cannot lock " + lock_path + ": it keeps being replaced by other runs");
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still locked: a run waiting for it retries on a new file
  ::close(fd_);
}

}  // namespace fowt::io
