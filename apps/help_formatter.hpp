#pragma once
/// \file The layout of `fowtsim --help` and `fowtsim COMMAND --help`: CLI11's, with the
/// descriptions wrapped into their column (CLI11 2.1 leaves them on one line however long).
#include <memory>

#include <CLI/CLI.hpp>

namespace fowt::apps {

/// Descriptions wrapped at word boundaries to lines of `width` characters after the name column.
class HelpFormatter : public CLI::Formatter {
 public:
  explicit HelpFormatter(std::size_t width = 72) : width_(width) {}
  std::string make_option_desc(const CLI::Option* opt) const override;
  std::string make_subcommand(const CLI::App* sub) const override;

 private:
  std::size_t width_;
};

/// `text` with its spaces turned into newlines where a line would pass `width` characters.
std::string wrap_words(const std::string& text, std::size_t width);

}  // namespace fowt::apps
