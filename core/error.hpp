#pragma once
/// \file The error types of fowtsim. Exceptions inside; exit codes only at the CLI edge:
/// InputError -> 2 (nothing simulated), NumericalError and OutputError -> 3, others -> 1.
#include <stdexcept>
#include <string>
#include <vector>

namespace fowt {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad input: names the file, line, key path and what was expected.
class InputError : public Error {
 public:
  using Error::Error;
};

/// The numerics failed (no convergence, non-finite state): says when, where and why.
class NumericalError : public Error {
 public:
  using Error::Error;
};

/// An output could not be written (a full disk, an I/O error): names the file and the OS error.
/// Exit status 3, as a numerical failure: the computation ran, its results are not all on disk.
class OutputError : public Error {
 public:
  using Error::Error;
};

/// Collects every input problem before failing, so the user sees them all at once.
class ErrorList {
 public:
  void add(std::string message) { messages_.push_back(std::move(message)); }
  bool empty() const { return messages_.empty(); }
  std::size_t size() const { return messages_.size(); }
  const std::vector<std::string>& messages() const { return messages_; }
  std::string format() const;
  /// Adds "`where`.`key`: `value`; expected `expected`" unless `ok`.
  void check(bool ok, const std::string& where, const char* key, double value, const char* expected);
  /// Throws InputError listing every message, if there is any.
  void throw_if_any() const;

  /// The errors at `key_path` (and, with `subtree`, under it) are explained by a message already
  /// given: a misspelt key's intended name is not reported missing again; a kind (`type:`) given
  /// wrongly does not report the keys that do not go with the kind it fell back to.
  void explain(const std::string& key_path, bool subtree);
  bool explained(const std::string& key_path) const;

 private:
  std::vector<std::string> messages_;
  std::vector<std::string> explained_, explained_trees_;
};

/// Throws NumericalError naming `what` if `x` is not finite.
void check_finite(double x, const char* what);

}  // namespace fowt
