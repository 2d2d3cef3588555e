#pragma once
/// \file Channel lookup shared by the post-processing commands (stats, psd, rao, fatigue): the
/// `-c CH1,CH2` lists and a channel found by name as OpenFAST's tools find it.
#include <cstddef>
#include <string>
#include <vector>

#include "io/openfast_out.hpp"

namespace fowt::apps {

/// "a, b,,c" -> {"a", "b", "c"}: comma-separated items, blanks trimmed, empty items dropped.
std::vector<std::string> split_list(const std::string& s);

/// Column of channel `name` in `t`: an exact match, else a unique case-insensitive one (OpenFAST's
/// channel names are case-insensitive). Unknown: InputError "<cmd>: <path> has no channel '<name>'"
/// with the closest names.
std::size_t channel_index(const io::OutTable& t, const std::string& name, const std::string& cmd,
                          const std::string& path);

/// The columns of `names` (every one but Time when empty). InputError as channel_index, or when the
/// file has no channel besides Time.
std::vector<std::size_t> channel_list(const io::OutTable& t, const std::vector<std::string>& names,
                                      const std::string& cmd, const std::string& path);

}  // namespace fowt::apps
