#include "hnav/directions/route_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "hnav/core/io.hpp"
#include "hnav/viz/html_report.hpp"
#include "hnav/viz/picture.hpp"

namespace hnav::directions {
namespace {

constexpr int kMarginPx = 20;
constexpr double kLinePx = 17.0;
constexpr std::size_t kWrap = 110;  // characters per panel line

// Everything a route picture shows, in world metres.
struct Drawing {
  Eigen::AlignedBox2d box;  // the map area
  struct Street {
    const std::vector<Eigen::Vector2d>* polyline;
    double width_px;
  };
  std::vector<Street> streets;
  const Route* route = nullptr;
  std::vector<Eigen::Vector2d> decision_points;
  struct Mark {
    Eigen::Vector2d position;
    std::string name;
    bool label = false, named = false;
  };
  std::vector<Mark> landmarks;
  std::vector<std::pair<Eigen::Vector2d, std::string>> numbers;
  std::vector<std::string> panel;  // text lines below the map
};

std::vector<std::string> wrapPanelText(const std::string& text, std::size_t width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t p = 0;
  while (p < text.size()) {
    std::size_t q = text.find(' ', p);
    if (q == std::string::npos) q = text.size();
    const std::string word = text.substr(p, q - p);
    if (!line.empty() && line.size() + 1 + word.size() > width) lines.push_back(line), line = "    ";
    line += (line.empty() || line == "    " ? "" : " ") + word;
    p = q + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

Drawing makeDrawing(const WalkingMap& map, const Route& route, const std::vector<NumberedInstruction>& numbered,
                    const std::string& title) {
  Drawing d;
  d.route = &route;
  for (const Eigen::Vector2d& p : route.polyline) d.box.extend(p);
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(std::max(80.0, 0.12 * d.box.sizes().maxCoeff()));
  d.box.extend(d.box.min() - margin);
  d.box.extend(d.box.max() + margin);
  for (const StreetEdge& e : map.edges()) {
    bool inside = false;
    for (const Eigen::Vector2d& p : e.polyline) inside = inside || d.box.contains(p);
    if (inside) d.streets.push_back({&e.polyline, 1.0 + 0.8 * static_cast<int>(e.category)});
  }
  for (std::size_t k = 1; k + 1 < route.points.size(); ++k) d.decision_points.push_back(route.points[k].position);
  std::vector<int> named;
  for (const NumberedInstruction& n : numbered) named.insert(named.end(), n.landmarks.begin(), n.landmarks.end());
  const std::vector<int> near = landmarksNearRoute(map, route);
  for (std::size_t k = 0; k < near.size(); ++k) {
    const bool used = std::find(named.begin(), named.end(), near[k]) != named.end();
    d.landmarks.push_back({map.landmarks()[near[k]].position, map.landmarks()[near[k]].name, k < 8 || used, used});
  }
  for (const int l : named) {
    if (std::find(near.begin(), near.end(), l) == near.end()) {
      d.landmarks.push_back({map.landmarks()[l].position, map.landmarks()[l].name, true, true});
    }
  }
  if (!title.empty()) d.panel.push_back(title);
  for (std::size_t k = 0; k < numbered.size(); ++k) {
    const int to = std::clamp(numbered[k].to, 0, static_cast<int>(route.points.size()) - 1);
    d.numbers.emplace_back(route.points[to].position, std::to_string(k + 1));
    for (const std::string& line : wrapPanelText(std::to_string(k + 1) + ". " + numbered[k].text, kWrap)) d.panel.push_back(line);
  }
  return d;
}

// Pixels per metre with the map's longer side at size_px − 2 margins, and the panel's height in metres.
std::pair<double, double> layout(const Drawing& d, int size_px) {
  const double ppm = (size_px - 2.0 * kMarginPx) / std::max(1.0, d.box.sizes().maxCoeff());
  const double panel_px = d.panel.empty() ? 0.0 : kLinePx * static_cast<double>(d.panel.size()) + 12.0;
  return {ppm, panel_px / ppm};
}

void drawPng(const Drawing& d, const std::filesystem::path& png, int size_px) {
  const auto [ppm, panel_m] = layout(d, size_px);
  Eigen::AlignedBox2d box = d.box;
  box.extend(Eigen::Vector2d(d.box.min().x(), d.box.min().y() - panel_m));
  // The longer side of the extended box spans the picture: scale size_px so the map keeps its pixel size.
  const int size = static_cast<int>(std::lround(box.sizes().maxCoeff() * ppm)) + 2 * kMarginPx;
  MapPicture picture = MapPicture::blank(box, size, kMarginPx, Color::fromRgb8(0xF4, 0xF1, 0xEA));
  for (const Drawing::Street& s : d.streets) {
    picture.drawPath(*s.polyline, Color::fromRgb8(0xB8, 0xB0, 0xA4), s.width_px + 1.5);
    picture.drawPath(*s.polyline, colors::kWhite, s.width_px);
  }
  picture.drawPath(d.route->polyline, colors::kBlue.withAlpha(0.85), 5.0);
  picture.drawPoints(d.decision_points, colors::kWhite, 3.5, colors::kBlue);
  std::vector<Eigen::Vector2d> points;
  for (const Drawing::Mark& m : d.landmarks) points.push_back(m.position);
  picture.drawPoints(points, paletteColor(1), 4.0, colors::kBlack);
  for (const Drawing::Mark& m : d.landmarks) {
    if (m.label) picture.drawLabel(m.position, m.name, m.named ? colors::kBlack : Color::fromRgb8(0x55, 0x55, 0x55), m.named ? 13.0 : 11.0);
  }
  picture.drawPoints(std::vector<Eigen::Vector2d>{d.route->start}, paletteColor(2), 7.0, colors::kBlack);
  picture.drawPoints(std::vector<Eigen::Vector2d>{d.route->goal}, paletteColor(1), 7.0, colors::kBlack);
  picture.drawLabel(d.route->start, "start", colors::kBlack, 14.0);
  picture.drawLabel(d.route->goal, "goal", colors::kBlack, 14.0);
  for (const auto& [p, label] : d.numbers) {
    picture.drawPoints(std::vector<Eigen::Vector2d>{p}, colors::kBlue, 9.0, colors::kWhite);
    picture.drawLabel(p, label, colors::kWhite, 12.0, LabelAnchor::kCenter);
  }
  // Panel lines: labels anchor above-right of their point, so place the points one line down each.
  const Eigen::Vector2d top_left = picture.worldToPixel(Eigen::Vector2d(d.box.min().x(), d.box.min().y()));
  for (std::size_t k = 0; k < d.panel.size(); ++k) {
    const Eigen::Vector2d px(top_left.x() - 4.0, top_left.y() + 8.0 + kLinePx * static_cast<double>(k + 1));
    picture.drawLabel(picture.pixelToWorld(px), d.panel[k], colors::kBlack, 12.0);
  }
  const std::vector<LegendEntry> legend = {{"route", colors::kBlue, LegendEntry::Kind::kLine},
                                           {"decision point", colors::kWhite, LegendEntry::Kind::kPoint},
                                           {"landmark", paletteColor(1), LegendEntry::Kind::kPoint}};
  picture.drawLegend(legend);
  picture.drawScaleBar(d.panel.empty() ? Corner::kBottomLeft : Corner::kTopLeft);
  picture.savePng(png);
}

void drawSvg(const Drawing& d, const std::filesystem::path& svg, int size_px) {
  const auto [ppm, panel_m] = layout(d, size_px);
  const double width = d.box.sizes().x() * ppm + 2 * kMarginPx;
  const double map_h = d.box.sizes().y() * ppm + 2 * kMarginPx;
  const double height = map_h + panel_m * ppm;
  auto px = [&](const Eigen::Vector2d& p) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.1f,%.1f", kMarginPx + (p.x() - d.box.min().x()) * ppm,
                  kMarginPx + (d.box.max().y() - p.y()) * ppm);
    return std::string(buf);
  };
  auto coords = [&](const Eigen::Vector2d& p, const char* xa, const char* ya, double dx = 0.0, double dy = 0.0) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s=\"%.1f\" %s=\"%.1f\"", xa, kMarginPx + (p.x() - d.box.min().x()) * ppm + dx, ya,
                  kMarginPx + (d.box.max().y() - p.y()) * ppm + dy);
    return std::string(buf);
  };
  auto polyline = [&](const std::vector<Eigen::Vector2d>& pts, const char* style) {
    std::string s = "<polyline fill=\"none\" style=\"" + std::string(style) + "\" points=\"";
    for (const Eigen::Vector2d& p : pts) s += px(p) + " ";
    return s + "\"/>\n";
  };
  std::string out;
  char head[256];
  std::snprintf(head, sizeof head,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
                "font-family=\"DejaVu Sans, sans-serif\">\n",
                width, height, width, height);
  out += head;
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#F4F1EA\"/>\n<g stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
  for (const Drawing::Street& s : d.streets) {
    const std::string casing = "stroke:#B8B0A4;stroke-width:" + std::to_string(s.width_px + 1.5);
    const std::string fill = "stroke:#FFFFFF;stroke-width:" + std::to_string(s.width_px);
    out += polyline(*s.polyline, casing.c_str());
    out += polyline(*s.polyline, fill.c_str());
  }
  out += polyline(d.route->polyline, "stroke:#0072B2;stroke-opacity:0.85;stroke-width:5");
  out += "</g>\n";
  for (const Eigen::Vector2d& p : d.decision_points) {
    out += "<circle " + coords(p, "cx", "cy") + " r=\"3.5\" fill=\"#FFFFFF\" stroke=\"#0072B2\"/>\n";
  }
  for (const Drawing::Mark& m : d.landmarks) {
    out += "<circle " + coords(m.position, "cx", "cy") + " r=\"4\" fill=\"#D55E00\" stroke=\"#000000\"/>\n";
    if (m.label) {
      out += "<text " + coords(m.position, "x", "y", 5.0, -5.0) + " font-size=\"" + (m.named ? "13" : "11") +
             "\" fill=\"" + (m.named ? "#000000" : "#555555") + "\" stroke=\"#FFFFFF\" stroke-width=\"3\" "
             "paint-order=\"stroke\">" + escapeHtml(m.name) + "</text>\n";
    }
  }
  out += "<circle " + coords(d.route->start, "cx", "cy") + " r=\"7\" fill=\"#009E73\" stroke=\"#000000\"/>\n";
  out += "<circle " + coords(d.route->goal, "cx", "cy") + " r=\"7\" fill=\"#D55E00\" stroke=\"#000000\"/>\n";
  out += "<text " + coords(d.route->start, "x", "y", 6.0, -6.0) + " font-size=\"14\">start</text>\n";
  out += "<text " + coords(d.route->goal, "x", "y", 6.0, -6.0) + " font-size=\"14\">goal</text>\n";
  for (const auto& [p, label] : d.numbers) {
    out += "<circle " + coords(p, "cx", "cy") + " r=\"9\" fill=\"#0072B2\" stroke=\"#FFFFFF\"/>\n";
    out += "<text " + coords(p, "x", "y", 0.0, 4.0) + " font-size=\"11\" fill=\"#FFFFFF\" text-anchor=\"middle\">" +
           escapeHtml(label) + "</text>\n";
  }
  for (std::size_t k = 0; k < d.panel.size(); ++k) {
    char pos[64];
    std::snprintf(pos, sizeof pos, "x=\"%d\" y=\"%.1f\"", kMarginPx, map_h + kLinePx * static_cast<double>(k));
    out += std::string("<text ") + pos + " font-size=\"12\" xml:space=\"preserve\">" + escapeHtml(d.panel[k]) + "</text>\n";
  }
  out += "</svg>\n";
  writeFileAtomic(svg, out);
}

}  // namespace

std::vector<int> landmarksNearRoute(const WalkingMap& map, const Route& route, double radius_m, int limit) {
  std::vector<int> out;
  for (int l = 0; l < static_cast<int>(map.landmarks().size()); ++l) {
    const Eigen::Vector2d& p = map.landmarks()[l].position;
    for (std::size_t k = 1; k < route.polyline.size(); ++k) {
      const Eigen::Vector2d a = route.polyline[k - 1], ab = route.polyline[k] - a;
      const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
      if ((a + t * ab - p).norm() <= radius_m) {
        out.push_back(l);
        break;
      }
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [&](int a, int b) { return map.landmarks()[a].saliency > map.landmarks()[b].saliency; });
  if (static_cast<int>(out.size()) > limit) out.resize(limit);
  return out;
}

std::vector<NumberedInstruction> numberedInstructions(const Description& description) {
  std::vector<NumberedInstruction> out;
  for (std::size_t k = 0; k < description.instructions.size(); ++k) {
    const Instruction& in = description.instructions[k];
    NumberedInstruction n{in.to, k < description.sentences.size() ? description.sentences[k] : "", {}};
    for (const int l : {in.anchor_landmark, in.passing_landmark, in.heading_landmark, in.start_landmark}) {
      if (l >= 0) n.landmarks.push_back(l);
    }
    out.push_back(std::move(n));
  }
  return out;
}

void saveRoutePictures(const WalkingMap& map, const Route& route, const std::vector<NumberedInstruction>& numbered,
                       const std::filesystem::path& png, const std::filesystem::path& svg, int size_px,
                       const std::string& title) {
  const Drawing d = makeDrawing(map, route, numbered, title);
  if (!png.empty()) drawPng(d, png, size_px);
  if (!svg.empty()) drawSvg(d, svg, size_px);
}

void saveRoutePicture(const WalkingMap& map, const Route& route, const std::filesystem::path& png,
                      const Description* description, int size_px) {
  saveRoutePictures(map, route, description != nullptr ? numberedInstructions(*description) : std::vector<NumberedInstruction>{},
                    png, {}, size_px);
}

}  // namespace hnav::directions
