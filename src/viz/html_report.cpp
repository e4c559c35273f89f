#include "hnav/viz/html_report.hpp"

#include "hnav/core/io.hpp"

namespace hnav {

std::string escapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string base64Encode(const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

ReportSection& ReportSection::paragraph(const std::string& text) {
  html_ += "<p>" + escapeHtml(text) + "</p>\n";
  return *this;
}

ReportSection& ReportSection::metrics(const std::vector<std::pair<std::string, std::string>>& items) {
  html_ += "<div class=\"metrics\">";
  for (const auto& [name, value] : items) {
    html_ += "<div class=\"metric\"><div class=\"value\">" + escapeHtml(value) + "</div><div class=\"name\">" +
             escapeHtml(name) + "</div></div>";
  }
  html_ += "</div>\n";
  return *this;
}

ReportSection& ReportSection::table(const std::vector<std::string>& header,
                                    const std::vector<std::vector<std::string>>& rows) {
  html_ += "<div class=\"table-wrap\"><table><thead><tr>";
  for (const auto& h : header) html_ += "<th>" + escapeHtml(h) + "</th>";
  html_ += "</tr></thead><tbody>";
  for (const auto& row : rows) {
    html_ += "<tr>";
    for (const auto& cell : row) html_ += "<td>" + escapeHtml(cell) + "</td>";
    html_ += "</tr>";
  }
  html_ += "</tbody></table></div>\n";
  return *this;
}

ReportSection& ReportSection::pngFigure(const std::string& png_bytes, const std::string& caption) {
  html_ += "<figure><img alt=\"" + escapeHtml(caption) + "\" src=\"data:image/png;base64," + base64Encode(png_bytes) +
           "\"><figcaption>" + escapeHtml(caption) + "</figcaption></figure>\n";
  return *this;
}

ReportSection& ReportSection::svgFigure(const std::string& svg_text, const std::string& caption) {
  html_ += "<figure><img alt=\"" + escapeHtml(caption) + "\" src=\"data:image/svg+xml;base64," +
           base64Encode(svg_text) + "\"><figcaption>" + escapeHtml(caption) + "</figcaption></figure>\n";
  return *this;
}

ReportSection& ReportSection::note(const std::string& text) {
  html_ += "<p class=\"note\">" + escapeHtml(text) + "</p>\n";
  return *this;
}

HtmlReport::HtmlReport(std::string title, std::string intro) : title_(std::move(title)), intro_(std::move(intro)) {}

ReportSection& HtmlReport::addSection(const std::string& id, const std::string& title) {
  sections_.emplace_back(id, title);
  return sections_.back();
}

std::string HtmlReport::render() const {
  std::string page = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>)" + escapeHtml(title_) + R"(</title>
<style>
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;margin:0;background:#f6f7f9;color:#1d2330;line-height:1.5}
header{background:#1d2a44;color:#fff;padding:24px 32px}header h1{margin:0 0 6px;font-size:26px}header p{margin:0;opacity:.85;max-width:900px}
nav{padding:8px 32px;background:#e9ecf2;font-size:14px}nav a{margin-right:18px;color:#1d2a44}
main{max-width:1100px;margin:0 auto;padding:8px 24px 48px}
section{background:#fff;border-radius:10px;box-shadow:0 1px 3px rgba(0,0,0,.08);padding:18px 26px;margin:22px 0}
h2{margin:4px 0 12px;font-size:21px;border-bottom:2px solid #e2e6ee;padding-bottom:6px}
.metrics{display:flex;flex-wrap:wrap;gap:12px;margin:12px 0}
.metric{background:#f0f3f8;border-radius:8px;padding:10px 14px;min-width:130px}
.metric .value{font-size:20px;font-weight:600;font-variant-numeric:tabular-nums}.metric .name{font-size:13px;color:#566}
figure{margin:14px 0;text-align:center}figure img{max-width:100%;height:auto;border:1px solid #d8dde6;border-radius:4px;background:#fff}
figcaption{font-size:13px;color:#4a5363;margin-top:6px}
.table-wrap{overflow-x:auto}table{border-collapse:collapse;font-size:14px;margin:10px 0;font-variant-numeric:tabular-nums}
th,td{border:1px solid #d8dde6;padding:4px 10px;text-align:right}th{background:#eef1f6}td:first-child,th:first-child{text-align:left}
.note{background:#fff7e0;border-left:4px solid #e0a800;padding:8px 12px;font-size:14px}
footer{text-align:center;font-size:12px;color:#778;padding:20px}
</style></head><body>
<header><h1>)" + escapeHtml(title_) + "</h1><p>" + escapeHtml(intro_) + "</p></header>\n<nav>";
  for (const auto& s : sections_) page += "<a href=\"#" + escapeHtml(s.id()) + "\">" + escapeHtml(s.title()) + "</a>";
  page += "</nav>\n<main>\n";
  for (const auto& s : sections_) {
    page += "<section id=\"" + escapeHtml(s.id()) + "\"><h2>" + escapeHtml(s.title()) + "</h2>\n" + s.html() +
            "</section>\n";
  }
  // '#only-<id>' shows a single section (for screenshots); on load, pictures that failed to decode are outlined
  // in red and counted for scripts/check-report.
  page += "</main><footer>Generated by hnav. Self-contained: every picture is embedded in this file.</footer>\n"
          "<script>(function(){var m=location.hash.match(/^#only-(.+)$/);if(!m)return;"
          "var s=document.querySelectorAll('section');for(var i=0;i<s.length;i++){"
          "if(s[i].id!==m[1])s[i].style.display='none';}})();\n"
          "window.addEventListener('load',function(){var b=0;for(var i=0;i<document.images.length;i++){"
          "var m=document.images[i];if(!m.complete||m.naturalWidth===0){b++;m.style.outline='4px solid red';}}"
          "document.body.setAttribute('data-images',document.images.length);"
          "document.body.setAttribute('data-broken-images',b);});</script>\n"
          "</body></html>\n";
  return page;
}

void HtmlReport::save(const std::filesystem::path& path) const { writeFileAtomic(path, render()); }

}  // namespace hnav
