// A small document model for the study report: headings, paragraphs, tables and figures, rendered
// both as Markdown (figures linked) and as one self-contained HTML file (figures embedded as base64).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pedroute {

class Report {
 public:
  explicit Report(std::string title) : title_(std::move(title)) {}
  void heading(const std::string& text, int level = 2);
  void paragraph(const std::string& text);  // plain text; **bold** and `code` pass through to Markdown
  void table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  // A figure from a file in the report's directory (path relative to it).
  void figure(const std::string& relative_path, const std::string& caption);
  // A self-contained HTML page from the report's directory (e.g. the players): embedded in the
  // HTML report as an iframe, linked from the Markdown one.
  void page(const std::string& relative_path, const std::string& caption, int height_px);

  std::string markdown() const;
  std::string html(const std::filesystem::path& directory) const;  // reads figures from directory

 private:
  struct Block {
    enum class Kind { Heading, Paragraph, Table, Figure, Page } kind;
    int level = 0;
    std::string text;
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
  };
  std::string title_;
  std::vector<Block> blocks_;
};

}  // namespace pedroute
