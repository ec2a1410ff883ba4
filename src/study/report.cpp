#include "study/report.hpp"

#include <sstream>

#include "common/base64.hpp"
#include "common/files.hpp"
#include "common/html.hpp"

namespace pedroute {
namespace {

// Minimal inline markup for HTML: `code` and **bold**, the two the report uses.
std::string inline_html(const std::string& text) {
  std::string escaped = escape_html(text), out;
  bool code = false, bold = false;
  for (std::size_t i = 0; i < escaped.size(); ++i) {
    if (escaped[i] == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else if (!code && escaped.compare(i, 2, "**") == 0) {
      out += bold ? "</b>" : "<b>";
      bold = !bold;
      ++i;
    } else {
      out += escaped[i];
    }
  }
  return out;
}

}  // namespace

void Report::heading(const std::string& text, int level) { blocks_.push_back({Block::Kind::Heading, level, text, {}, {}}); }
void Report::paragraph(const std::string& text) { blocks_.push_back({Block::Kind::Paragraph, 0, text, {}, {}}); }
void Report::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  blocks_.push_back({Block::Kind::Table, 0, {}, header, rows});
}
void Report::figure(const std::string& relative_path, const std::string& caption) {
  blocks_.push_back({Block::Kind::Figure, 0, caption, {relative_path}, {}});
}

void Report::page(const std::string& relative_path, const std::string& caption, int height_px) {
  blocks_.push_back({Block::Kind::Page, height_px, caption, {relative_path}, {}});
}

std::string Report::markdown() const {
  std::ostringstream out;
  out << "# " << title_ << "\n\n";
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::Heading: out << std::string(static_cast<std::size_t>(b.level), '#') << ' ' << b.text << "\n\n"; break;
      case Block::Kind::Paragraph: out << b.text << "\n\n"; break;
      case Block::Kind::Table: {
        out << '|';
        for (const auto& h : b.header) out << ' ' << h << " |";
        out << "\n|";
        for (std::size_t i = 0; i < b.header.size(); ++i) out << "---|";
        out << '\n';
        for (const auto& row : b.rows) {
          out << '|';
          for (const auto& cell : row) out << ' ' << cell << " |";
          out << '\n';
        }
        out << '\n';
        break;
      }
      case Block::Kind::Figure: out << "![" << b.text << "](" << b.header[0] << ")\n\n*" << b.text << "*\n\n"; break;
      case Block::Kind::Page: out << "[" << b.text << "](" << b.header[0] << ")\n\n"; break;
    }
  }
  return out.str();
}

std::string Report::html(const std::filesystem::path& directory) const {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << escape_html(title_)
      << "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}"
         "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:4px 10px;text-align:right}"
         "th{background:#eee}td:first-child,th:first-child{text-align:left}img{max-width:100%;border:1px solid #ddd}"
         "figure{margin:1.5em 0}figcaption{font-size:90%;color:#555}code{background:#f3f3f3;padding:0 3px}</style>"
         "</head><body>\n<h1>"
      << escape_html(title_) << "</h1>\n";
  for (const Block& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::Heading: out << "<h" << b.level << '>' << inline_html(b.text) << "</h" << b.level << ">\n"; break;
      case Block::Kind::Paragraph: out << "<p>" << inline_html(b.text) << "</p>\n"; break;
      case Block::Kind::Table: {
        out << "<table><tr>";
        for (const auto& h : b.header) out << "<th>" << inline_html(h) << "</th>";
        out << "</tr>\n";
        for (const auto& row : b.rows) {
          out << "<tr>";
          for (const auto& cell : row) out << "<td>" << inline_html(cell) << "</td>";
          out << "</tr>\n";
        }
        out << "</table>\n";
        break;
      }
      case Block::Kind::Figure: {
        const std::string& rel = b.header[0];
        const std::string ext = std::filesystem::path(rel).extension().string();
        const std::string mime = ext == ".svg" ? "image/svg+xml" : "image/png";
        out << "<figure><img alt=\"" << escape_html(b.text) << "\" src=\"data:" << mime << ";base64,"
            << base64_encode(read_file(directory / rel)) << "\"><figcaption>" << inline_html(b.text)
            << "</figcaption></figure>\n";
        break;
      }
      case Block::Kind::Page:
        out << "<figure><iframe title=\"" << escape_html(b.text) << "\" style=\"width:100%;height:" << b.level
            << "px;border:1px solid #ccc\" srcdoc=\"" << escape_html(read_file(directory / b.header[0]))
            << "\"></iframe><figcaption>" << inline_html(b.text) << "</figcaption></figure>\n";
        break;
    }
  }
  out << "</body></html>\n";
  return out.str();
}

}  // namespace pedroute
