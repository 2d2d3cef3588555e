#pragma once
// Text edits of copied OpenFAST decks and imported YAML, for the deck tests.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fowt::test {

/// The line of `text` holding `needle` ("" if none).
inline std::string line_with(const std::string& text, const std::string& needle) {
  std::istringstream is(text);
  for (std::string l; std::getline(is, l);)
    if (l.find(needle) != std::string::npos) return l;
  return "";
}

/// Replaces the first line of `file` containing `find` by `repl` (the whole line).
inline void edit_line(const std::filesystem::path& file, const std::string& find, const std::string& repl) {
  std::ifstream in(file);
  std::stringstream out;
  bool done = false;
  for (std::string l; std::getline(in, l);) {
    if (!done && l.find(find) != std::string::npos) {
      out << repl << "\n";
      done = true;
    } else {
      out << l << "\n";
    }
  }
  in.close();
  ASSERT_TRUE(done) << find << " not in " << file;
  std::ofstream(file) << out.str();
}

}  // namespace fowt::test
