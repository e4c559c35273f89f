#pragma once
/// @file
/// Self-contained HTML reports (the demo page and experiment reports): sections of text, key numbers, tables
/// and pictures embedded as data URIs, so one file opens anywhere without network or side files.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace hnav {

/// One section of an HtmlReport: a heading followed by blocks in the order they were added.
class ReportSection {
 public:
  ReportSection(std::string id, std::string title) : id_(std::move(id)), title_(std::move(title)) {}

  /// A paragraph of plain text (escaped).
  ReportSection& paragraph(const std::string& text);
  /// Key figures shown as name/value tiles.
  ReportSection& metrics(const std::vector<std::pair<std::string, std::string>>& items);
  /// A table with a header row; cells are plain text.
  ReportSection& table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows);
  /// A PNG picture (bytes) with a caption.
  ReportSection& pngFigure(const std::string& png_bytes, const std::string& caption);
  /// An SVG picture (document text) with a caption.
  ReportSection& svgFigure(const std::string& svg_text, const std::string& caption);
  /// A highlighted note, e.g. why part of a section was skipped.
  ReportSection& note(const std::string& text);

  const std::string& id() const noexcept { return id_; }
  const std::string& title() const noexcept { return title_; }
  const std::string& html() const noexcept { return html_; }

 private:
  std::string id_;
  std::string title_;
  std::string html_;
};

/// A report page: title, intro, a table of contents and sections.
class HtmlReport {
 public:
  explicit HtmlReport(std::string title, std::string intro = "");
  /// Appends a section (id must be a simple identifier) and returns it for filling.
  ReportSection& addSection(const std::string& id, const std::string& title);
  /// The whole page as one HTML document.
  std::string render() const;
  /// Writes render() atomically.
  void save(const std::filesystem::path& path) const;

 private:
  std::string title_;
  std::string intro_;
  std::vector<ReportSection> sections_;
};

/// Escapes &, <, >, " and ' for HTML text and attributes.
std::string escapeHtml(const std::string& text);

/// Standard base64 (RFC 4648) with padding.
std::string base64Encode(const std::string& bytes);

}  // namespace hnav
