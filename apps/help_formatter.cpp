#include "apps/help_formatter.hpp"

#include <sstream>
#include <string>

namespace fowt::apps {

std::string wrap_words(const std::string& text, std::size_t width) {
  std::string out;
  std::size_t line = 0;  // characters on the current line
  std::istringstream words(text);
  for (std::string w; words >> w;) {
    if (line > 0 && line + 1 + w.size() > width) {
      out += '\n';
      line = 0;
    } else if (line > 0) {
      out += ' ';
      ++line;
    }
    out += w;
    line += w.size();
  }
  return out;
}

std::string HelpFormatter::make_option_desc(const CLI::Option* opt) const {
  return wrap_words(CLI::Formatter::make_option_desc(opt), width_);
}

std::string HelpFormatter::make_subcommand(const CLI::App* sub) const {
  std::stringstream out;
  CLI::detail::format_help(out, sub->get_display_name(), wrap_words(sub->get_description(), width_), column_width_);
  return out.str();
}

}  // namespace fowt::apps
