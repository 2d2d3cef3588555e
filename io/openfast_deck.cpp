#include "io/openfast_deck.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/error.hpp"
#include "io/openfast_text.hpp"

namespace fowt::io {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// Whitespace- and comma-separated tokens; a double-quoted string is one token, without its quotes.
std::vector<std::string> deck_tokens(const std::string& line) {
  std::vector<std::string> t;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (std::isspace(static_cast<unsigned char>(c)) || c == ',') {
      ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      const std::size_t e = line.find(c, i + 1);
      t.push_back(line.substr(i + 1, (e == std::string::npos ? line.size() : e) - i - 1));
      i = e == std::string::npos ? line.size() : e + 1;
      continue;
    }
    std::size_t e = i;
    while (e < line.size() && !std::isspace(static_cast<unsigned char>(line[e])) && line[e] != ',') ++e;
    t.push_back(line.substr(i, e - i));
    i = e;
  }
  return t;
}

}  // namespace

std::string DeckValue::where() const { return file + ":" + std::to_string(line) + " " + key; }

DeckFile DeckFile::read(const std::string& path, const std::string& what) {
  DeckFile f;
  f.path_ = path;
  f.name_ = std::filesystem::path(path).filename().string();
  f.what_ = what;
  if (!std::filesystem::is_regular_file(path)) throw InputError(path + ": cannot open the " + what + " (no such file)");
  f.lines_ = openfast_text::read_lines(path, what);
  return f;
}

int DeckFile::find(const std::string& key) const {
  // OpenFAST's readers: the values first, then the key, then "- description". A key is matched as
  // a whole token after at least one value token (a list of values may come first: "0, 0, 0 NacCenB").
  const std::string k = lower(key);
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (lines_[i].rfind("--", 0) == 0 || lines_[i].rfind("==", 0) == 0) continue;  // a section title
    const std::vector<std::string> t = deck_tokens(lines_[i]);
    const std::size_t lim = std::min<std::size_t>(t.size(), 8);
    for (std::size_t j = 1; j < lim; ++j) {
      if (lower(t[j]) != k) continue;
      // the words before it must be values, not a description (no token of them is "-")
      bool ok = true;
      for (std::size_t q = 0; q < j; ++q)
        if (t[q] == "-" || t[q] == "\xe2\x80\x93") ok = false;
      if (ok) return static_cast<int>(i);
      break;
    }
  }
  return -1;
}

bool DeckFile::has(const std::string& key) const { return find(key) >= 0; }

void DeckFile::fail(int line, const std::string& key, const std::string& msg) const {
  throw InputError(path_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + key + ": " + msg);
}

DeckValue DeckFile::get(const std::string& key) const {
  const int i = find(key);
  if (i < 0) fail(0, key, "not found in the " + what_ + " (expected a line \"VALUE " + key + " - description\")");
  DeckValue v;
  v.file = name_;
  v.key = key;
  v.line = i + 1;
  const std::vector<std::string> t = deck_tokens(lines_[static_cast<std::size_t>(i)]);
  const std::string k = lower(key);
  for (const std::string& s : t) {
    if (lower(s) == k) break;
    v.values.push_back(s);
  }
  return v;
}

double DeckFile::number(const std::string& key) const {
  const DeckValue v = get(key);
  double x = 0.0;
  if (!openfast_text::parse_double(v.values.front(), x))
    fail(v.line, key, "expected a finite number, got '" + v.values.front() + "'");
  return x;
}

double DeckFile::number_or_default(const std::string& key, double fallback) const {
  const DeckValue v = get(key);
  if (lower(v.values.front()) == "default") return fallback;
  return number(key);
}

long DeckFile::integer(const std::string& key) const {
  const DeckValue v = get(key);
  long x = 0;
  if (!openfast_text::parse_integer(v.values.front(), -2147483648L, 2147483647L, x))
    fail(v.line, key, "expected a whole number, got '" + v.values.front() + "'");
  return x;
}

bool DeckFile::flag(const std::string& key) const {
  const DeckValue v = get(key);
  const std::string s = lower(v.values.front());
  if (s == "true" || s == "t") return true;
  if (s == "false" || s == "f") return false;
  fail(v.line, key, "expected True or False, got '" + v.values.front() + "'");
}

std::string DeckFile::text(const std::string& key) const { return get(key).values.front(); }

std::vector<std::pair<int, std::vector<std::string>>> DeckFile::rows(const std::string& key, long n, int skip) const {
  const DeckValue v = get(key);
  std::vector<std::pair<int, std::vector<std::string>>> out;
  std::size_t i = static_cast<std::size_t>(v.line) + static_cast<std::size_t>(skip);  // 0-based index of the first row
  for (; i < lines_.size() && static_cast<long>(out.size()) < n; ++i) {
    std::vector<std::string> t = deck_tokens(lines_[i]);
    if (t.empty()) continue;
    if (lines_[i].rfind("---", 0) == 0 || lines_[i].rfind("===", 0) == 0)
      fail(static_cast<int>(i + 1), key,
           "expected " + std::to_string(n) + " table rows after line " + std::to_string(v.line) + ", found " +
               std::to_string(out.size()) + " before the next section");
    out.emplace_back(static_cast<int>(i + 1), std::move(t));
  }
  if (static_cast<long>(out.size()) < n)
    fail(v.line, key, "expected " + std::to_string(n) + " table rows, the file ends after " + std::to_string(out.size()));
  return out;
}

std::vector<std::pair<int, std::vector<std::string>>> DeckFile::section(const std::string& title, int skip) const {
  const std::string t = lower(title);
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (lines_[i].rfind("--", 0) != 0 || lower(lines_[i]).find(t) == std::string::npos) continue;
    std::vector<std::pair<int, std::vector<std::string>>> out;
    for (std::size_t j = i + 1 + static_cast<std::size_t>(skip); j < lines_.size(); ++j) {
      if (lines_[j].rfind("--", 0) == 0 || lower(lines_[j]).rfind("end", 0) == 0) break;
      std::vector<std::string> tk = deck_tokens(lines_[j]);
      if (!tk.empty()) out.emplace_back(static_cast<int>(j + 1), std::move(tk));
    }
    return out;
  }
  fail(0, title, "section not found in the " + what_ + " (expected a line \"---- " + title + " ----\")");
}

std::vector<std::string> DeckFile::out_list(const std::string& key) const {
  std::vector<std::string> names;
  // The OutList line has no value: its first word is the key.
  int i = -1;
  for (std::size_t q = 0; q < lines_.size() && i < 0; ++q) {
    const std::vector<std::string> t = deck_tokens(lines_[q]);
    if (!t.empty() && lower(t[0]) == lower(key)) i = static_cast<int>(q);
  }
  if (i < 0) return names;
  for (std::size_t j = static_cast<std::size_t>(i) + 1; j < lines_.size(); ++j) {
    if (lower(lines_[j]).rfind("end", 0) == 0 || lines_[j].rfind("---", 0) == 0 || lines_[j].rfind("===", 0) == 0) break;
    const std::string& l = lines_[j];
    // the names are the quoted strings (or, unquoted, the words before a "-" description)
    if (l.find('"') != std::string::npos) {
      std::size_t p = 0;
      while ((p = l.find('"', p)) != std::string::npos) {
        const std::size_t e = l.find('"', p + 1);
        if (e == std::string::npos) break;
        for (const std::string& s : deck_tokens(l.substr(p + 1, e - p - 1))) names.push_back(s);
        p = e + 1;
      }
    } else {
      for (const std::string& s : deck_tokens(l)) {
        if (s == "-") break;
        names.push_back(s);
      }
    }
  }
  return names;
}

bool is_openfast_deck(const std::string& path) {
  return lower(std::filesystem::path(path).extension().string()) == ".fst";
}

}  // namespace fowt::io
