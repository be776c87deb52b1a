#include "agent/vision/vision.h"

#include <algorithm>
#include <optional>
#include <utility>

namespace agent {

namespace {

Eigen::Vector2d to_pixels(const Eigen::Vector2d& cells, double sx, double sy) {
  return Eigen::Vector2d(cells.x() * sx, cells.y() * sy);
}

// where a pixel's ray meets the plane z = height_m, on the ground (x, y)
std::optional<Eigen::Vector2d> on_plane(const robots::CameraModel& camera, const Eigen::Isometry3d& X_RobotCamera,
                                        const Eigen::Vector2d& uv, double height_m) {
  const auto p = robots::pixel_to_plane(camera, X_RobotCamera, uv, height_m);
  if (!p) return std::nullopt;
  return p->head<2>().eval();
}

}  // namespace

std::vector<PixelDetection> detections_in_pixels(const std::vector<HeatmapPeak>& peaks, double pixels_per_cell_x,
                                                 double pixels_per_cell_y) {
  std::vector<PixelDetection> out;
  out.reserve(peaks.size());
  for (const HeatmapPeak& p : peaks)
    out.push_back({to_pixels(p.position_cells, pixels_per_cell_x, pixels_per_cell_y), p.confidence});
  return out;
}

Vision::Vision(const VisionParams& params, const robots::CameraModel& camera)
    : params_(params), camera_(camera), network_(params.network, camera.width_px(), camera.height_px()) {}

VisionPercepts Vision::process(const robots::CameraImage& image, const Eigen::Isometry3d& X_RobotCamera) {
  return percepts_from(network_.infer(image), image.stamp_us, X_RobotCamera);
}

VisionPercepts Vision::percepts_from(NetworkOutput output, robots::TimeUs stamp_us,
                                     const Eigen::Isometry3d& X_RobotCamera) {
  debug_.network = std::move(output);
  const NetworkOutput& net = debug_.network;
  const double sx = network_.pixels_per_cell_x(), sy = network_.pixels_per_cell_y();

  VisionPercepts percepts;
  percepts.valid = true;
  percepts.stamp_us = stamp_us;
  percepts.view_m = robots::ground_footprint(camera_, X_RobotCamera, params_.view_range_m);
  const std::array<const PeakParams*, kNumHeatmapClasses> peak_params{&params_.ball, &params_.goalpost,
                                                                      &params_.robot};
  const std::array<std::vector<ObjectPercept>*, kNumHeatmapClasses> targets{&percepts.balls, &percepts.goalposts,
                                                                            &percepts.robots};
  const auto on_ground = [&](const Eigen::Vector2d& uv, double height_m) -> std::optional<Eigen::Vector2d> {
    const auto ground = on_plane(camera_, X_RobotCamera, uv, height_m);
    if (!ground || (*ground - X_RobotCamera.translation().head<2>()).norm() > params_.max_range_m) return std::nullopt;
    return ground;
  };
  for (int c = 0; c < kNumHeatmapClasses; ++c) {
    const std::vector<HeatmapPeak> peaks =
        find_peaks(net.heatmaps[c].data(), net.width_cells, net.height_cells, *peak_params[c]);
    debug_.detections[c] = detections_in_pixels(peaks, sx, sy);
    const double height_m = c == static_cast<int>(HeatmapClass::Ball) ? params_.ball_radius_m : 0.0;
    for (const PixelDetection& d : debug_.detections[c])
      if (const auto ground = on_ground(d.pixel, height_m)) targets[c]->push_back({*ground, d.pixel, d.confidence});
  }

  debug_.boundary_px.clear();
  for (const Eigen::Vector2d& cell : field_boundary_points(net.segments, params_.segmentation)) {
    const Eigen::Vector2d uv = to_pixels(cell, sx, sy);
    debug_.boundary_px.push_back(uv);
    if (const auto ground = on_ground(uv, 0.0)) percepts.field_boundary_m.push_back(*ground);
  }
  if (params_.field_obstacles.enabled) add_field_robots(net, X_RobotCamera, &percepts);
  debug_.line_px.clear();
  for (const Eigen::Vector2d& cell : line_points(net.segments, params_.segmentation)) {
    const Eigen::Vector2d uv = to_pixels(cell, sx, sy);
    debug_.line_px.push_back(uv);
    if (const auto ground = on_ground(uv, 0.0)) percepts.line_points_m.push_back(*ground);
  }
  return percepts;
}

void Vision::add_field_robots(const NetworkOutput& net, const Eigen::Isometry3d& X_RobotCamera,
                              VisionPercepts* percepts) {
  const FieldObstacleParams& p = params_.field_obstacles;
  const double sx = network_.pixels_per_cell_x(), sy = network_.pixels_per_cell_y();
  const double f = camera_.focal_px();
  const Eigen::Vector2d centre_px(camera_.cx_px(), camera_.cy_px());
  // the field's edge: the boundary undistorted, its convex minorant, distorted back; a column
  // without field between columns with field is hidden down to the image's bottom
  const std::vector<double> rows = field_boundary_rows(net.segments, params_.segmentation);
  int first = -1, last = -1;
  for (int x = 0; x < net.width_cells; ++x)
    if (rows[x] < net.height_cells) {
      if (first < 0) first = x;
      last = x;
    }
  std::vector<double> edge_rows(net.width_cells, net.height_cells);
  if (first < 0) return;
  std::vector<Eigen::Vector2d> undistorted_px;
  for (int x = first; x <= last; ++x) {
    const Eigen::Vector2d uv = to_pixels(Eigen::Vector2d(x + 0.5, rows[x]), sx, sy);
    undistorted_px.push_back(f * camera_.undistort((uv - centre_px) / f));
  }
  const std::vector<double> edge_y = convex_edge(undistorted_px);
  for (int x = first; x <= last; ++x) {
    const Eigen::Vector2d u(undistorted_px[x - first].x(), edge_y[x - first]);
    const double edge_row = (centre_px.y() + f * camera_.distort(u / f).y()) / sy;
    // where the boundary lies near the edge, the sky between them is not an object
    edge_rows[x] = rows[x] - edge_row >= p.min_dip_cells ? edge_row : rows[x];
  }
  const std::vector<ColumnRun> runs = lowest_background_runs(net.segments, edge_rows, p.min_run_cells);

  const Eigen::Vector3d camera_m = X_RobotCamera.translation();
  const auto on_ground = [&](const Eigen::Vector2d& uv) { return on_plane(camera_, X_RobotCamera, uv, 0.0); };
  // how high a pixel's ray is at a horizontal distance from the camera (m)
  const auto height_at = [&](const Eigen::Vector2d& uv, double distance_m) {
    const robots::CameraRay ray = robots::pixel_ray(camera_, X_RobotCamera, uv);
    const double horizontal = ray.direction.head<2>().norm();
    return horizontal > 1e-9 ? ray.origin_m.z() + distance_m / horizontal * ray.direction.z() : camera_m.z();
  };
  for (int x = 0; x < net.width_cells;) {
    if (runs[x].top < 0) {
      ++x;
      continue;
    }
    // one object: neighbouring columns with runs; its lowest point, the middle of the columns
    // that reach it
    int end = x, lowest = x, lowest_last = x, top = runs[x].top;
    for (; end < net.width_cells && runs[end].top >= 0; ++end) {
      top = std::min(top, runs[end].top);
      if (runs[end].bottom > runs[lowest].bottom) lowest = lowest_last = end;
      else if (runs[end].bottom == runs[lowest].bottom) lowest_last = end;
    }
    const int first_col = x, last_col = end - 1;
    x = end;
    const double bottom_row = runs[lowest].bottom;
    const Eigen::Vector2d bottom_px = to_pixels(Eigen::Vector2d(0.5 * (lowest + lowest_last + 1), bottom_row), sx, sy);
    const auto ground = on_ground(bottom_px);
    const auto left = on_ground(to_pixels(Eigen::Vector2d(first_col, bottom_row), sx, sy));
    const auto right = on_ground(to_pixels(Eigen::Vector2d(last_col + 1, bottom_row), sx, sy));
    if (!ground || !left || !right) continue;
    const double range_m = (*ground - camera_m.head<2>()).norm();
    const double width_m = (*left - *right).norm();
    if (range_m > p.max_range_m || width_m < p.min_width_m || width_m > p.max_width_m) continue;
    // an object hidden below the image's bottom stands nearer than that edge shows, and its top
    // may be up to a ball's depth farther than its nearest point (for the ball and the robot's own
    // feet not to count)
    const bool below_image = bottom_row >= net.height_cells;
    if (below_image && (bottom_row - top < p.min_hidden_share * net.height_cells || range_m < p.own_reach_m))
      continue;
    const double top_distance_m = range_m + (below_image ? p.hidden_depth_m : 0.0);
    if (height_at(to_pixels(Eigen::Vector2d(0.5 * (lowest + lowest_last + 1), top), sx, sy), top_distance_m) <
        p.min_height_m)
      continue;
    const double left_px = first_col * sx, right_px = (last_col + 1) * sx;
    const auto in_columns = [&](const std::vector<ObjectPercept>& objects) {
      return std::any_of(objects.begin(), objects.end(),
                         [&](const ObjectPercept& o) { return o.pixel.x() >= left_px && o.pixel.x() <= right_px; });
    };
    const bool found = std::any_of(percepts->robots.begin(), percepts->robots.end(), [&](const ObjectPercept& r) {
      return (r.position_m - *ground).norm() < p.robot_merge_m;
    });
    if (found || in_columns(percepts->balls) || in_columns(percepts->goalposts)) continue;
    const PixelDetection detection{bottom_px, p.confidence};
    debug_.detections[static_cast<int>(HeatmapClass::Robot)].push_back(detection);
    percepts->robots.push_back({*ground, bottom_px, p.confidence});
  }
}

}  // namespace agent
