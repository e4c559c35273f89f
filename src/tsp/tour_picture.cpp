#include "hnav/tsp/tour_picture.hpp"

#include "hnav/core/error.hpp"
#include "hnav/viz/picture.hpp"

namespace hnav::tsp {

void writeTourPicture(const TspProblem& problem, const std::vector<int>& route, const std::filesystem::path& png,
                      int size_px) {
  const auto& xy = problem.coordinates();
  if (xy.empty()) throw InputError(problem.name(), "the instance has no coordinates to draw");
  std::vector<Eigen::Vector2d> path;
  path.reserve(route.size());
  for (int c : route) path.push_back(xy.at(static_cast<std::size_t>(c)));
  MapPicture picture = MapPicture::fitted(xy, size_px);
  picture.drawPath(path, colors::kBlue, 2.0, problem.kind() == TourKind::kClosed);
  picture.drawPoints(xy, colors::kDarkGrey, 2.5);
  if (!path.empty()) picture.drawPoints(std::span<const Eigen::Vector2d>(path.data(), 1), colors::kVermillion, 5.0);
  if (problem.kind() == TourKind::kFixedEnds && !path.empty()) {
    picture.drawPoints(std::span<const Eigen::Vector2d>(&path.back(), 1), colors::kGreen, 5.0);
  }
  picture.drawLabel(xy.at(static_cast<std::size_t>(route.front())), problem.name());
  picture.savePng(png);
}

}  // namespace hnav::tsp
