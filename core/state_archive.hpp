#pragma once
/// \file The internal states of a run as bytes and back, for checkpoints (io/checkpoint_file.hpp):
/// one archive both saves and restores, so that each class with states lists its members once,
///   void checkpoint(StateArchive& a) { a.section("rotor"); a.io(torque_); a.io(pitch_); ... }
/// and the same function writes them (a.saving()) or reads them back in the same order. Values are
/// stored as their bytes (doubles bit for bit, native byte order): a restored run continues with
/// exactly the numbers it stopped with. A read past the end, a section name that does not match or
/// a size that cannot be is an InputError naming the archive (`source`) and the section.
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

namespace fowt {

namespace detail {
template <class T>
struct is_eigen_fixed : std::false_type {};
template <class S, int R, int C, int O, int MR, int MC>
struct is_eigen_fixed<Eigen::Matrix<S, R, C, O, MR, MC>> : std::bool_constant<R != Eigen::Dynamic && C != Eigen::Dynamic> {};
}  // namespace detail

class StateArchive {
 public:
  /// An archive to save into.
  StateArchive() = default;
  /// An archive to restore from `bytes`; `source` names it in messages (a file name).
  StateArchive(std::vector<unsigned char> bytes, std::string source);

  bool saving() const { return saving_; }
  const std::vector<unsigned char>& bytes() const { return bytes_; }
  /// Restoring: whether every byte was read (a checkpoint must be read to its end).
  bool at_end() const { return pos_ == bytes_.size(); }
  /// Throws unless at_end() (restoring): the archive holds states the model does not have.
  void expect_end() const;

  /// A named marker: saving writes it, restoring checks it (the message names both).
  void section(const std::string& name);

  /// Plain data (arithmetic, enums, trivially copyable structs with no pointer, Eigen fixed-size
  /// matrices), by bytes. A struct holding a vector or an Eigen member lists its members instead.
  template <class T>
  void io(T& x) {
    static_assert(std::is_trivially_copyable_v<T> || detail::is_eigen_fixed<T>::value, "plain data only");
    static_assert(!std::is_pointer_v<T>, "no pointers");
    raw(&x, sizeof(T));
  }
  void io(bool& b);
  void io(std::string& s);
  void io(Eigen::VectorXd& v);
  void io(Eigen::MatrixXd& m);
  void io(std::vector<bool>& v);
  template <class T>
  void io(std::vector<T>& v) {
    std::uint64_t n = v.size();
    raw(&n, sizeof n);
    if (!saving_) v.resize(checked_count(n, 1));
    for (auto& x : v) io(x);
  }
  /// Restoring: n items of at least `min_bytes` each (a count just read) must fit in what is left,
  /// else an InputError; returns n. Saving: n.
  std::size_t checked_size(std::uint64_t n, std::size_t min_bytes) const {
    return saving_ ? static_cast<std::size_t>(n) : checked_count(n, min_bytes);
  }
  /// A size that must equal the model's (`what` names it): restoring checks it.
  void expect_size(std::size_t n, const std::string& what);

 private:
  void raw(void* p, std::size_t n);
  /// n items of at least `min_bytes` each must fit in what is left (a corrupt size is refused
  /// before anything is allocated).
  std::size_t checked_count(std::uint64_t n, std::size_t min_bytes) const;
  [[noreturn]] void fail(const std::string& why) const;

  bool saving_ = true;
  std::vector<unsigned char> bytes_;
  std::size_t pos_ = 0;
  std::string source_, section_;
};

}  // namespace fowt
