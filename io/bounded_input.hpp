#pragma once
/// \file Reading a user's file with a bound: a device in its place (`/dev/zero`), or a file far
/// larger than any input of its kind, is refused with a message instead of read without end (a
/// pipe or `/dev/stdin` holding a real input still reads).
#include <cstddef>
#include <istream>
#include <string>

namespace fowt::io {

/// 64 MiB: more than any case, section or study file (the largest shipped is under 100 kB).
inline constexpr std::size_t kMaxTextInputBytes = std::size_t{64} << 20;
/// 16 MiB: more than any line of a table fowtsim reads (a 10 000-channel .out row is 150 kB).
inline constexpr std::size_t kMaxLineBytes = std::size_t{16} << 20;

/// The whole of `in` (opened from `path`), at most `limit` bytes; InputError "PATH: ... not a WHAT"
/// past it.
std::string read_bounded(std::istream& in, const std::string& path, const std::string& what,
                         std::size_t limit = kMaxTextInputBytes);

/// std::getline with a bound: one line of `in` into `line` without its '\n' (false at the end),
/// at most `limit` characters; InputError "PATH: a line longer than ..." past it.
bool bounded_getline(std::istream& in, std::string& line, const std::string& path, std::size_t limit = kMaxLineBytes);

}  // namespace fowt::io
