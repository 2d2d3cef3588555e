#pragma once
/// \file Output files whose every write is checked: a file that cannot be created (a folder in its
/// place, a read-only folder) is an InputError (exit 2, nothing computed yet where callers open
/// first), a write or close that fails (a full disk) an OutputError (exit 3); both name the path
/// and the OS error.
#include <fstream>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace fowt::io {

/// The OS's message for the last failed call (errno), e.g. "No space left on device".
std::string os_error();

/// Throws InputError "`who`: cannot write PATH: <OS error>" if `path` cannot be opened for writing;
/// nothing is created when it is a folder.
std::ofstream open_output(const std::string& path, const std::string& who);

/// Throws InputError "`who`: cannot create output folder DIR: ..." if `dir` cannot be created, is
/// not a folder, or is not writable (a file is created and removed there to find out).
void require_output_dir(const std::string& dir, const std::string& who);

/// Throws OutputError "cannot write PATH: <OS error>" if a write to `f` failed so far.
void check_written(const std::ostream& f, const std::string& path);

/// A whole table (`text`) to the file `path` (its folder created; "" = the standard output),
/// checked: InputError if it cannot be created, OutputError if a write fails.
void write_text(const std::string& path, const std::string& text, const std::string& who);

/// Flushes and closes `f`; throws OutputError naming `path` and the OS error if any write, the flush
/// or the close failed.
void close_output(std::ofstream& f, const std::string& path);

/// An output file written under a temporary name in its own folder and renamed to its name by
/// commit(), so that a reader (or another run) never sees it half written. A name that is not a
/// regular file (a device such as /dev/null or /dev/full, a pipe: a symbolic link to one) is written
/// directly; a symbolic link to a regular file is followed (the file it names is replaced). A folder
/// in its place is an InputError. The destructor removes the temporary file unless committed.
class StagedOutput {
 public:
  StagedOutput(const std::string& path, const std::string& who);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  const std::string& path() const { return path_; }         ///< the name asked for (messages)
  const std::string& write_path() const { return write_; }  ///< where to write until commit()
  /// Renames the temporary file to path() (OutputError if that fails); nothing for a direct write.
  void commit();

 private:
  std::string path_, target_, write_;
  bool staged_ = false, done_ = false;
};

/// A whole file written by `body` under a temporary name and renamed to `path` (StagedOutput): a
/// reader never sees it half written; InputError if it cannot be created, OutputError naming `path`
/// and the OS error if a write fails (the temporary file removed).
void write_staged(const std::string& path, const std::function<void(std::ostream&)>& body, const std::string& who);

/// An exclusive claim on an output name (e.g. DIR/<case>) by a lock file LOCK holding this
/// process's id, locked with flock(2): a second process asking for it while this one lives gets an
/// InputError naming the holder's pid; a lock file left by a process that died holds no lock and is
/// taken over. The destructor removes the file.
class OutputLock {
 public:
  /// `what` names the outputs in the message ("DIR/x.out").
  OutputLock(const std::string& lock_path, const std::string& what, const std::string& who);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace fowt::io
