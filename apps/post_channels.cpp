#include "apps/post_channels.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <utility>

#include "core/error.hpp"
#include "core/suggest.hpp"

namespace fowt::apps {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    if (b == std::string::npos) continue;
    out.push_back(item.substr(b, item.find_last_not_of(" \t") - b + 1));
  }
  return out;
}

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

std::size_t channel_index(const io::OutTable& t, const std::string& name, const std::string& cmd,
                          const std::string& path) {
  const int exact = t.index(name);
  if (exact >= 0) return static_cast<std::size_t>(exact);
  std::vector<std::size_t> ci;
  for (std::size_t i = 0; i < t.names.size(); ++i)
    if (lower(t.names[i]) == lower(name)) ci.push_back(i);
  if (ci.size() == 1) return ci[0];
  std::vector<std::pair<std::size_t, std::string>> ranked;
  for (const auto& n : t.names) ranked.emplace_back(edit_distance(lower(name), lower(n)), n);
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::string msg = cmd + ": " + path + " has no channel '" + name + "'";
  const std::string best = closest(name, t.names);
  if (!best.empty()) msg += "; did you mean '" + best + "'?";
  msg += "\n  closest channels:";
  for (std::size_t i = 0; i < std::min<std::size_t>(5, ranked.size()); ++i) msg += " " + ranked[i].second;
  msg += "\n  (" + std::to_string(t.names.size()) + " channels in the file)";
  throw InputError(msg);
}

std::vector<std::size_t> channel_list(const io::OutTable& t, const std::vector<std::string>& names,
                                      const std::string& cmd, const std::string& path) {
  std::vector<std::size_t> out;
  if (names.empty()) {
    for (std::size_t i = 1; i < t.names.size(); ++i) out.push_back(i);
  } else {
    for (const auto& n : names) out.push_back(channel_index(t, n, cmd, path));
  }
  if (out.empty()) throw InputError(cmd + ": " + path + " has no channel besides Time");
  return out;
}


}  // namespace fowt::apps
