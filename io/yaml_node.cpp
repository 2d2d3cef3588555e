#include "io/yaml_node.hpp"

#include <yaml-cpp/depthguard.h>
#include "core/format.hpp"

#include <filesystem>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace fowt::io {

std::string yaml_message(const YAML::Exception& e) {
  if (const auto* deep = dynamic_cast<const YAML::DeepRecursion*>(&e))
    return "nested " + std::to_string(deep->depth()) +
           " levels deep, past the YAML reader's limit (flow brackets [ { or indented blocks opened and not closed?)";
  return e.msg;
}

const std::shared_ptr<const std::string>& Node::file_for(const std::string& key) const {
  if (key_files_)
    if (auto it = key_files_->find(key); it != key_files_->end()) return it->second;
  return file_;
}

std::string Node::where(const YAML::Node& n, const std::string& key) const {
  const std::shared_ptr<const std::string>& f = file_for(key);
  if (f == file_) return where(n);
  std::string s = *f;
  if (n && n.Mark().line >= 0) s += ":" + std::to_string(n.Mark().line + 1);
  return s;
}

std::string Node::where(const YAML::Node& n) const {
  std::string s = *file_;
  if (n && n.Mark().line >= 0) s += ":" + std::to_string(n.Mark().line + 1);
  else if (node_ && node_.Mark().line >= 0) s += ":" + std::to_string(node_.Mark().line + 1);
  return s;
}

std::string Node::set_by(const std::string& key_path) const {
  return resolution_ ? resolution_->override_for(key_path) : std::string();
}

void Node::error(const std::string& what) const {
  if (errors_->explained(path_)) return;
  const std::string by = set_by(path_);
  errors_->add((by.empty() ? where(node_) : by) + ": " + (path_.empty() ? "(top level)" : path_) + ": " + what);
}

void Node::error_at(const std::string& key, const std::string& what) const {
  if (errors_->explained(key_path(key))) return;
  errors_->add(location(key) + ": " + key_path(key) + ": " + what);
}

std::string Node::location(const std::string& key) const {
  const std::string by = set_by(key_path(key));
  if (!by.empty()) return by;
  YAML::Node c;
  if (node_.IsMap() && node_[key]) c = node_[key];
  return where(c, key);
}

bool Node::has(const std::string& key) const { return node_.IsMap() && node_[key] && !node_[key].IsNull(); }

Node Node::child(const std::string& key) const {
  if (!has(key)) {
    error_at(key, "missing (required)");
    return Node(YAML::Node(), key_path(key), file_for(key), errors_, resolution_);
  }
  return Node(node_[key], key_path(key), file_for(key), errors_, resolution_);
}

std::optional<Node> Node::optional_child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return Node(node_[key], key_path(key), file_for(key), errors_, resolution_);
}

std::vector<Node> Node::sequence() const {
  std::vector<Node> out;
  if (!node_.IsSequence()) {
    if (node_) error("expected a list");
    return out;
  }
  // An empty list is a value too (its elements record themselves).
  if (node_.size() == 0 && resolution_) resolution_->add(path_, node_, where(node_));
  for (std::size_t i = 0; i < node_.size(); ++i)
    out.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]", file_, errors_, resolution_);
  return out;
}

double Node::to_number(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) {
    error_at(key, "expected a number");
    return std::nan("");
  }
  try {
    const double x = n.as<double>();
    if (!std::isfinite(x)) {
      error_at(key, "expected a finite number, got '" + n.Scalar() + "'");
      return std::nan("");
    }
    return x;
  } catch (const YAML::Exception&) {
    error_at(key, "expected a number, got '" + n.Scalar() + "'");
    return std::nan("");
  }
}

double Node::number(const std::string& key) const {
  if (!has(key)) {
    error_at(key, "missing (required number)");
    return std::nan("");
  }
  note(key);
  return to_number(node_[key], key);
}

double Node::number(const std::string& key, double fallback) const {
  if (has(key)) return number(key);
  note_default(key, yaml_number(fallback));
  return fallback;
}

double Node::positive(const std::string& key) const {
  const double x = number(key);
  if (!std::isnan(x) && !(x > 0.0)) error_at(key, "must be > 0, got " + format_number(x));
  return x;
}

double Node::positive(const std::string& key, double fallback) const {
  if (!has(key)) {
    if (fallback > 0.0) note_default(key, yaml_number(fallback));  // else "not given": not written back
    return fallback;
  }
  const double x = number(key);
  if (!std::isnan(x) && !(x > 0.0)) error_at(key, "must be > 0, got " + format_number(x));
  return x;
}

double Node::non_negative(const std::string& key, double fallback) const {
  if (!has(key)) {
    if (fallback >= 0.0) note_default(key, yaml_number(fallback));
    return fallback;
  }
  const double x = number(key);
  if (!std::isnan(x) && x < 0.0) error_at(key, "must be >= 0, got " + format_number(x));
  return x;
}

namespace {

enum class IntRead { ok, not_integer, out_of_range, inexact };

/// `s` as an integer of type T in [lo, hi]: digits (and a sign) read exactly; another notation
/// (1e3, 20.0) read as a double, whole and at most 2^53 in magnitude (beyond, it is not exact).
template <class T>
IntRead read_integer(std::string s, T lo, T hi, T& v) {
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  const char* b = s.data();
  const char* e = s.data() + s.size();
  T x{};
  const auto [p, ec] = std::from_chars(b, e, x);
  if (ec == std::errc::result_out_of_range && p == e) return IntRead::out_of_range;
  if (ec == std::errc() && p == e) {
    if (x < lo || x > hi) return IntRead::out_of_range;
    v = x;
    return IntRead::ok;
  }
  char* end = nullptr;
  const double d = std::strtod(b, &end);
  if (end != e || s.empty() || !std::isfinite(d) || d != std::floor(d)) return IntRead::not_integer;
  if (std::abs(d) > 9007199254740992.0) return IntRead::inexact;
  if (d < static_cast<double>(lo) || d > static_cast<double>(hi)) return IntRead::out_of_range;
  v = static_cast<T>(d);
  return IntRead::ok;
}

}  // namespace

template <class T>
T Node::to_integer(const std::string& key, T fallback, T lo, T hi) const {
  if (!has(key)) {
    if (fallback >= lo && fallback <= hi) note_default(key, YAML::Node(std::to_string(fallback)));
    return fallback;
  }
  note(key);
  const YAML::Node n = node_[key];
  if (!n.IsScalar()) {
    error_at(key, "expected an integer");
    return fallback;
  }
  T v = fallback;
  switch (read_integer(n.Scalar(), lo, hi, v)) {
    case IntRead::ok:
      return v;
    case IntRead::not_integer:
      error_at(key, "expected an integer, got '" + n.Scalar() + "'");
      break;
    case IntRead::out_of_range:
      error_at(key, "'" + n.Scalar() + "' is out of range: expected an integer in " + std::to_string(lo) + " .. " +
                        std::to_string(hi));
      break;
    case IntRead::inexact:
      error_at(key, "'" + n.Scalar() + "' is past 2^53, where this notation is not exact: write the integer in digits");
      break;
  }
  return fallback;
}

long Node::integer(const std::string& key, long fallback, long lo, long hi) const {
  return to_integer<long>(key, fallback, lo, hi);
}

std::uint64_t Node::unsigned_integer(const std::string& key, std::uint64_t fallback) const {
  return to_integer<std::uint64_t>(key, fallback, 0, std::numeric_limits<std::uint64_t>::max());
}

bool Node::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) {
    note_default(key, YAML::Node(fallback ? "true" : "false"));
    return fallback;
  }
  note(key);
  try {
    return node_[key].as<bool>();
  } catch (const YAML::Exception&) {
    error_at(key, "expected true or false");
    return fallback;
  }
}

std::string Node::text(const std::string& key) const {
  if (!has(key)) {
    error_at(key, "missing (required text)");
    return {};
  }
  if (!node_[key].IsScalar()) {
    error_at(key, "expected a text value");
    return {};
  }
  note(key);
  return node_[key].Scalar();
}

std::string Node::text(const std::string& key, const std::string& fallback) const {
  if (has(key)) return text(key);
  note_default(key, YAML::Node(fallback));
  return fallback;
}

std::string Node::choice(const std::string& key, const std::vector<std::string>& choices,
                         const std::string& fallback) const {
  const std::string v = fallback.empty() ? text(key) : text(key, fallback);
  if (v.empty() && fallback.empty()) return v;
  if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  const std::string near = closest(v, choices);
  error_at(key, "unknown value '" + v + "'; expected one of: " + list + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  // A kind given wrongly: the reader goes on with a fallback kind, whose keys are not the user's.
  if ((key == "type" || key == "model") && !path_.empty()) errors_->explain(path_, true);
  return fallback.empty() ? choices.front() : fallback;
}

std::vector<double> Node::numbers(const std::string& key) const {
  std::vector<double> out;
  if (!has(key)) {
    error_at(key, "missing (required list of numbers)");
    return out;
  }
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) {
    error_at(key, "expected a list of numbers");
    return out;
  }
  note(key);
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(to_number(n[i], key + "[" + std::to_string(i) + "]"));
  return out;
}

std::vector<std::string> Node::texts(const std::string& key) const {
  std::vector<std::string> out;
  if (!has(key)) return out;
  const YAML::Node n = node_[key];
  if (!n.IsSequence()) {
    error_at(key, "expected a list of names");
    return out;
  }
  note(key);
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) error_at(key, "expected a list of names");
    else out.push_back(n[i].Scalar());
  }
  return out;
}

Vec3 Node::vec3(const std::string& key) const {
  const std::vector<double> v = numbers(key);
  if (v.size() != 3) {
    if (has(key)) error_at(key, "expected 3 numbers [x, y, z], got " + std::to_string(v.size()));
    return Vec3::Constant(std::nan(""));
  }
  return {v[0], v[1], v[2]};
}

Vec3 Node::vec3(const std::string& key, const Vec3& fallback) const {
  if (has(key)) return vec3(key);
  if (fallback.allFinite()) {
    YAML::Node v(YAML::NodeType::Sequence);
    for (int i = 0; i < 3; ++i) v.push_back(yaml_number(fallback(i)));
    note_default(key, v);
  }
  return fallback;
}

Mat6 Node::mat6(const std::string& key) const {
  Mat6 m = Mat6::Zero();
  if (!has(key)) {
    error_at(key, "missing (required 6x6 matrix)");
    return m;
  }
  const YAML::Node n = node_[key];
  if (!n.IsSequence() || n.size() != 6) {
    error_at(key, "expected 6 rows of 6 numbers");
    return m;
  }
  note(key);
  for (std::size_t i = 0; i < 6; ++i) {
    if (!n[i].IsSequence() || n[i].size() != 6) {
      error_at(key, "row " + std::to_string(i + 1) + ": expected 6 numbers");
      continue;
    }
    for (std::size_t j = 0; j < 6; ++j)
      m(static_cast<int>(i), static_cast<int>(j)) = to_number(n[i][j], key + "[" + std::to_string(i) + "][" + std::to_string(j) + "]");
  }
  return m;
}

void Node::allow_only(const std::vector<std::string>& known) const {
  if (!node_.IsMap()) {
    if (node_ && !node_.IsNull()) error("expected a mapping of keys");
    return;
  }
  std::set<std::string> seen;
  for (const auto& kv : node_) {
    // A key that is a list or a mapping (`[a, b]: 1`) is no key of ours; as<std::string>() would throw.
    if (!kv.first.IsScalar()) {
      errors_->add(where(kv.first) + ": " + (path_.empty() ? "(top level)" : path_) +
                   ": a key must be a plain name, not a list or a mapping");
      continue;
    }
    const std::string k = kv.first.Scalar();
    // yaml-cpp keeps both entries of a repeated key and lookups see only the first: say so.
    const std::string at = set_by(key_path(k)).empty() ? where(kv.first, k) : set_by(key_path(k));
    if (!seen.insert(k).second) {
      errors_->add(at + ": " + key_path(k) + ": given twice; keep one");
      continue;
    }
    if (std::find(known.begin(), known.end(), k) != known.end()) continue;
    if (errors_->explained(key_path(k))) continue;
    const std::string near = closest(k, known);
    errors_->add(at + ": " + key_path(k) + ": unknown key" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    // The key meant is then not also "missing".
    if (!near.empty() && !has(near)) errors_->explain(key_path(near), false);
  }
}

std::string Node::relative_to_file(const std::string& p) const {
  const std::filesystem::path q(p);
  const std::string r = q.is_absolute() ? p : (std::filesystem::path(*file_).parent_path() / q).string();
  if (resolution_) {
    const std::string at = resolution_->find_text(path_, p);
    if (!at.empty()) resolution_->mark_path(at, std::filesystem::absolute(r).lexically_normal().string());
  }
  return r;
}

void Node::note(const std::string& key) const {
  if (resolution_ && node_.IsMap() && node_[key]) resolution_->add(key_path(key), node_[key], location(key));
}

void Node::note_default(const std::string& key, const YAML::Node& value) const {
  // A fallback that is no value (NaN, an empty text: "not given") is not written back.
  if (!resolution_ || !value || (value.IsScalar() && (value.Scalar().empty() || value.Scalar() == "nan")))
    return;
  resolution_->add(key_path(key), value, "default");
}

YAML::Node yaml_number(double x) {
  if (!std::isfinite(x)) return YAML::Node("nan");
  char b[64];
  const auto [end, ec] = std::to_chars(b, b + sizeof b, x);
  return YAML::Node(std::string(b, ec == std::errc() ? end : b));
}

}  // namespace fowt::io
