#include "core/error.hpp"

#include <cmath>
#include <sstream>

namespace fowt {

std::string ErrorList::format() const {
  std::string s;
  for (std::size_t i = 0; i < messages_.size(); ++i) {
    if (i) s += '\n';
    s += messages_[i];
  }
  return s;
}

void ErrorList::check(bool ok, const std::string& where, const char* key, double value, const char* expected) {
  if (ok) return;
  std::ostringstream os;
  os << where << "." << key << ": " << value << "; expected " << expected;
  add(os.str());
}

void ErrorList::explain(const std::string& key_path, bool subtree) {
  (subtree ? explained_trees_ : explained_).push_back(key_path);
}

bool ErrorList::explained(const std::string& key_path) const {
  for (const std::string& k : explained_)
    if (k == key_path) return true;
  for (const std::string& t : explained_trees_)
    if (key_path.size() > t.size() && key_path.compare(0, t.size(), t) == 0 &&
        (key_path[t.size()] == '.' || key_path[t.size()] == '['))
      return true;
  return false;
}

void ErrorList::throw_if_any() const {
  if (!empty()) throw InputError(format());
}

void check_finite(double x, const char* what) {
  if (!std::isfinite(x)) throw NumericalError(std::string("non-finite value in ") + what);
}

}  // namespace fowt
