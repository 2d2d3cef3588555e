#include "core/state_archive.hpp"

#include "core/error.hpp"

namespace fowt {

StateArchive::StateArchive(std::vector<unsigned char> bytes, std::string source)
    : saving_(false), bytes_(std::move(bytes)), source_(std::move(source)) {}

void StateArchive::fail(const std::string& why) const {
  throw InputError(source_ + ": checkpoint: " + why + (section_.empty() ? "" : " (in section '" + section_ + "')") +
                   ": the file is corrupt or not from this case");
}

void StateArchive::raw(void* p, std::size_t n) {
  if (saving_) {
    const auto* b = static_cast<const unsigned char*>(p);
    bytes_.insert(bytes_.end(), b, b + n);
    return;
  }
  if (n > bytes_.size() - pos_)
    fail("truncated at byte " + std::to_string(pos_) + " of " + std::to_string(bytes_.size()) + " (" +
         std::to_string(n) + " more expected)");
  std::memcpy(p, bytes_.data() + pos_, n);
  pos_ += n;
}

std::size_t StateArchive::checked_count(std::uint64_t n, std::size_t min_bytes) const {
  if (n > (bytes_.size() - pos_) / (min_bytes == 0 ? 1 : min_bytes))
    fail("a size of " + std::to_string(n) + " at byte " + std::to_string(pos_) + " exceeds what is left");
  return static_cast<std::size_t>(n);
}

void StateArchive::expect_end() const {
  if (!saving_ && !at_end())
    fail(std::to_string(bytes_.size() - pos_) + " bytes left over after the last state");
}

void StateArchive::section(const std::string& name) {
  std::string s = name;
  io(s);
  if (!saving_ && s != name) fail("section '" + s + "' where '" + name + "' was expected");
  section_ = name;
}

void StateArchive::io(bool& b) {
  unsigned char c = b ? 1 : 0;
  raw(&c, 1);
  if (!saving_) {
    if (c > 1) fail("a flag of value " + std::to_string(c));
    b = c == 1;
  }
}

void StateArchive::io(std::string& s) {
  std::uint64_t n = s.size();
  raw(&n, sizeof n);
  if (!saving_) s.resize(checked_count(n, 1));
  if (!s.empty()) raw(s.data(), s.size());
}

void StateArchive::io(Eigen::VectorXd& v) {
  std::uint64_t n = static_cast<std::uint64_t>(v.size());
  raw(&n, sizeof n);
  if (!saving_) v.resize(static_cast<Eigen::Index>(checked_count(n, sizeof(double))));
  if (v.size() > 0) raw(v.data(), sizeof(double) * static_cast<std::size_t>(v.size()));
}

void StateArchive::io(Eigen::MatrixXd& m) {
  std::uint64_t r = static_cast<std::uint64_t>(m.rows()), c = static_cast<std::uint64_t>(m.cols());
  raw(&r, sizeof r);
  raw(&c, sizeof c);
  if (!saving_) {
    const std::size_t nr = checked_count(r, 1), nc = checked_count(c, 1);
    if (nr > 0) checked_count(static_cast<std::uint64_t>(nc), sizeof(double) * nr);
    m.resize(static_cast<Eigen::Index>(nr), static_cast<Eigen::Index>(nc));
  }
  if (m.size() > 0) raw(m.data(), sizeof(double) * static_cast<std::size_t>(m.size()));
}

void StateArchive::io(std::vector<bool>& v) {
  std::uint64_t n = v.size();
  raw(&n, sizeof n);
  if (!saving_) v.resize(checked_count(n, 1));
  for (std::size_t i = 0; i < v.size(); ++i) {
    bool b = v[i];
    io(b);
    v[i] = b;
  }
}

void StateArchive::expect_size(std::size_t n, const std::string& what) {
  std::uint64_t k = n;
  raw(&k, sizeof k);
  if (!saving_ && k != n)
    fail(what + ": " + std::to_string(k) + " in the checkpoint, " + std::to_string(n) + " in the model");
}

}  // namespace fowt
