#pragma once
/// \file A YAML node that knows its file and key path, reads typed values, and collects every
/// problem (file, line, key path, what was expected) instead of stopping at the first.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/suggest.hpp"
#include "core/types.hpp"
#include "io/case_resolution.hpp"

namespace fowt::io {

class Node {
 public:
  /// `resolution` (may be null): every value read through this node and its children is recorded
  /// there, given or defaulted (io/case_resolution.hpp).
  Node(YAML::Node node, std::string path, std::shared_ptr<const std::string> file, ErrorList* errors,
       Resolution* resolution = nullptr)
      : node_(std::move(node)), path_(std::move(path)), file_(std::move(file)), errors_(errors), resolution_(resolution) {}

  bool has(const std::string& key) const;
  /// Child node (a missing child is an error, reported once, and an empty node is returned).
  Node child(const std::string& key) const;
  std::optional<Node> optional_child(const std::string& key) const;
  std::vector<Node> sequence() const;  ///< elements of a sequence (error if not a sequence)
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_map() const { return node_.IsMap(); }
  bool is_null() const { return !node_ || node_.IsNull(); }

  double number(const std::string& key) const;                       ///< required
  double number(const std::string& key, double fallback) const;      ///< optional
  double positive(const std::string& key) const;                     ///< required, > 0
  double positive(const std::string& key, double fallback) const;    ///< optional, > 0
  double non_negative(const std::string& key, double fallback) const;
  /// An integer in [lo, hi] (default: the range of an int): digits read exactly, or a whole number
  /// in another notation (1e3) up to 2^53. A value that is not a whole number, or out of range, is
  /// an error at the key (and `fallback` is returned).
  long integer(const std::string& key, long fallback, long lo = std::numeric_limits<int>::min(),
               long hi = std::numeric_limits<int>::max()) const;
  /// The same over the whole range of a 64-bit unsigned integer (a random seed).
  std::uint64_t unsigned_integer(const std::string& key, std::uint64_t fallback) const;
  bool boolean(const std::string& key, bool fallback) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  /// One of `choices` (error lists them).
  std::string choice(const std::string& key, const std::vector<std::string>& choices, const std::string& fallback) const;
  Vec3 vec3(const std::string& key) const;
  Vec3 vec3(const std::string& key, const Vec3& fallback) const;
  std::vector<double> numbers(const std::string& key) const;
  std::vector<std::string> texts(const std::string& key) const;
  /// A 6x6 matrix given as 6 rows of 6 numbers.
  Mat6 mat6(const std::string& key) const;

  /// Every key not in `known` is an error, with the closest known key suggested.
  void allow_only(const std::vector<std::string>& known) const;

  /// Report a problem at this node (or at its child `key`).
  void error(const std::string& what) const;
  void error_at(const std::string& key, const std::string& what) const;

  const std::string& path() const { return path_; }
  /// "FILE:LINE" of the child `key` (of this node if it has none), as messages give it.
  std::string location(const std::string& key) const;
  /// The YAML file this node came from, and a path given in it resolved against that file's folder
  /// (the resolved case records it as a data-file path).
  const std::string& file() const { return *file_; }
  std::string relative_to_file(const std::string& p) const;
  /// Records the child `key` as given, whole (for readers that take a value apart themselves).
  void note(const std::string& key) const;
  /// Records `value` as the default the reader used for the absent `key`.
  void note_default(const std::string& key, const YAML::Node& value) const;
  Resolution* resolution() const { return resolution_; }
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const YAML::Node& raw() const { return node_; }
  ErrorList* errors() const { return errors_; }

  /// Keys of this mapping that came from another file than the node's own (a section given as
  /// `{file: X.yaml, key: ...}`: the keys beside `file` come from the case file): their messages
  /// and their children name that file, and their relative paths resolve against it.
  using KeyFiles = std::map<std::string, std::shared_ptr<const std::string>>;
  void set_key_files(KeyFiles k) { key_files_ = std::make_shared<const KeyFiles>(std::move(k)); }

 private:
  std::string where(const YAML::Node& n) const;
  /// "--set TEXT" if an override set `key_path` (or a key above it), else "".
  std::string set_by(const std::string& key_path) const;
  std::string where(const YAML::Node& n, const std::string& key) const;
  const std::shared_ptr<const std::string>& file_for(const std::string& key) const;
  double to_number(const YAML::Node& n, const std::string& key) const;
  template <class T>
  T to_integer(const std::string& key, T fallback, T lo, T hi) const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const std::string> file_;
  ErrorList* errors_;
  Resolution* resolution_ = nullptr;
  std::shared_ptr<const KeyFiles> key_files_;
};

/// A number as a YAML scalar, in the shortest form that reads back to the same double.
YAML::Node yaml_number(double x);

using fowt::closest;  // "did you mean": core/suggest.hpp

/// What a YAML::Exception says, for "FILE:LINE: not valid YAML: ...". yaml-cpp's message for a
/// document nested deeper than its limit is "bad file" (yaml-cpp 0.7, DeepRecursion): said plainly.
std::string yaml_message(const YAML::Exception& e);

}  // namespace fowt::io
