#include "agent/vision/segmentation.h"

#include <algorithm>
#include <cmath>

namespace agent {

std::vector<double> field_boundary_rows(const SegmentMap& map, const SegmentationParams& params) {
  std::vector<double> rows(map.width, map.height);
  const int needed = std::min(params.boundary_run_cells, map.height);
  for (int x = 0; x < map.width; ++x) {
    int run = 0;
    for (int y = 0; y < map.height; ++y) {
      run = map.at(x, y) == SegmentClass::Background ? 0 : run + 1;
      if (run >= needed) {
        rows[x] = y + 1 - run;
        break;
      }
    }
  }
  return rows;
}

std::vector<Eigen::Vector2d> field_boundary_points(const SegmentMap& map, const SegmentationParams& params) {
  const std::vector<double> rows = field_boundary_rows(map, params);
  std::vector<Eigen::Vector2d> points;
  for (int x = 0; x < map.width; ++x)
    if (rows[x] < map.height) points.emplace_back(x + 0.5, rows[x]);
  return points;
}

std::vector<double> convex_edge(const std::vector<Eigen::Vector2d>& points) {
  const std::size_t n = points.size();
  std::vector<double> edge(n);
  for (std::size_t i = 0; i < n; ++i) edge[i] = points[i].y();
  if (n < 3) return edge;
  // the lower hull in y by the monotone chain
  std::vector<std::size_t> hull;
  const auto cross = [&](std::size_t o, std::size_t a, std::size_t b) {
    const Eigen::Vector2d u = points[a] - points[o], v = points[b] - points[o];
    return u.x() * v.y() - u.y() * v.x();
  };
  for (std::size_t i = 0; i < n; ++i) {
    while (hull.size() >= 2 && cross(hull[hull.size() - 2], hull.back(), i) <= 0.0) hull.pop_back();
    hull.push_back(i);
  }
  for (std::size_t h = 0; h + 1 < hull.size(); ++h) {
    const Eigen::Vector2d a = points[hull[h]], b = points[hull[h + 1]];
    for (std::size_t i = hull[h]; i <= hull[h + 1]; ++i) {
      const double t = b.x() > a.x() ? (points[i].x() - a.x()) / (b.x() - a.x()) : 0.0;
      edge[i] = a.y() + t * (b.y() - a.y());
    }
  }
  return edge;
}

std::vector<ColumnRun> lowest_background_runs(const SegmentMap& map, const std::vector<double>& from_row, int min_run) {
  std::vector<ColumnRun> runs(map.width);
  for (int x = 0; x < map.width; ++x) {
    const int start = std::clamp(static_cast<int>(std::floor(from_row[x])), 0, map.height);
    int run_top = -1;
    for (int y = start; y <= map.height; ++y) {
      const bool background = y < map.height && map.at(x, y) == SegmentClass::Background;
      if (background && run_top < 0) run_top = y;
      if (!background && run_top >= 0) {
        if (y - run_top >= min_run) runs[x] = {run_top, y};
        run_top = -1;
      }
    }
  }
  return runs;
}

std::vector<Eigen::Vector2d> line_points(const SegmentMap& map, const SegmentationParams& params) {
  const std::vector<double> rows = field_boundary_rows(map, params);
  std::vector<Eigen::Vector2d> points;
  int count = 0;
  for (int y = 0; y < map.height; ++y)
    for (int x = 0; x < map.width; ++x) {
      if (map.at(x, y) != SegmentClass::Line || y < rows[x]) continue;
      if (count++ % params.line_stride == 0) points.emplace_back(x + 0.5, y + 0.5);
    }
  return points;
}

}  // namespace agent
