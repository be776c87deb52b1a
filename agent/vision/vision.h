// The vision module: camera image -> network -> percepts on the ground of the robot frame.
//
// Reads: the camera image (robots::CameraImage) and the camera's pose in the robot frame at the
// image's exposure time, X_RobotCamera (from the kinematics and the attitude estimate; the
// caller composes it, this module knows no kinematics). Provides: VisionPercepts.
//
// The robot frame is a ground frame (origin on the ground, z up; see representations/vision.h),
// so every percept is where the pixel's ray meets a horizontal plane: the ball's centre at
// z = ball_radius_m, goalpost feet, robot foot points, line points and the field boundary at
// z = 0. Given X_FieldCamera instead, the same code gives field positions (vision_eval does).
#pragma once

#include "agent/representations/vision.h"
#include "agent/vision/heatmap_peaks.h"
#include "agent/vision/segmentation.h"
#include "agent/vision/vision_network.h"
#include "robots/camera/camera_model.h"
#include "robots/config/config.h"
#include "robots/io/robot_io.h"

#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace agent {

/// Robots from the segmentation, for the near robots that the heatmap misses (it was trained on
/// small crops and marks the ground point between the feet, which a near robot often hides or
/// leaves below the image): every column's lowest run of background cells below the field's edge
/// (segmentation.h, convex_edge) is something standing on the field or hiding it down to the
/// image's bottom; neighbouring columns make one object, and its lowest point, where it meets
/// the ground, becomes a robot percept.
struct FieldObstacleParams {
  bool enabled = true;
  /// Least height of a run (cells).
  int min_run_cells = 2;
  /// The boundary must lie this far below the field's edge for the cells between them to count
  /// (cells): the boundary is noisy by about a cell.
  double min_dip_cells = 2.0;
  /// Width of the object on the ground at its lowest point (m): narrower is noise, wider is a
  /// goal or a wall.
  double min_width_m = 0.16;
  double max_width_m = 1.2;
  /// Least height of its top above the ground (m), at the distance of its lowest point: the
  /// ball is lower.
  double min_height_m = 0.35;
  /// For an object that reaches the image's bottom, the height counts this much farther (m),
  /// and it must cover at least this share of the image's height (the robot's own feet and the
  /// ball at the lower edge do not).
  double hidden_depth_m = 0.3;
  double min_hidden_share = 0.25;
  /// ... and the image's lower edge must lie at least this far from the camera on the ground
  /// (m): nearer, the robot's own feet and arms may be what hides the turf there.
  double own_reach_m = 0.5;
  /// Only this near (m, on the ground from the camera): farther robots are the heatmap's.
  double max_range_m = 3.0;
  /// An object that the heatmap found within this (m, on the ground) adds nothing; nor does one
  /// with the ball or a goalpost in its columns.
  double robot_merge_m = 0.6;
  /// Confidence of a robot percept from the segmentation.
  double confidence = 0.6;

  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("min_run_cells", min_run_cells, config::Range{1, 100});
    v("min_dip_cells", min_dip_cells, config::Range{0.0, 100.0});
    v("min_width_m", min_width_m, config::Range{0.0, 10.0});
    v("max_width_m", max_width_m, config::Range{0.0, 10.0});
    v("min_height_m", min_height_m, config::Range{0.0, 10.0});
    v("hidden_depth_m", hidden_depth_m, config::Range{0.0, 10.0});
    v("min_hidden_share", min_hidden_share, config::Range{0.0, 1.0});
    v("own_reach_m", own_reach_m, config::Range{0.0, 5.0});
    v("max_range_m", max_range_m, config::Range{0.0, 100.0});
    v("robot_merge_m", robot_merge_m, config::Range{0.0, 10.0});
    v("confidence", confidence, config::Range{0.0, 1.0});
  }
};

struct VisionParams {
  VisionNetworkParams network;
  // thresholds tuned on frames with the training ball designs (docs/vision.md); one ball
  // detection per frame, as there is one ball
  PeakParams ball{0.5, 6.0, 1};
  PeakParams goalpost{0.5, 3.0, 8};
  PeakParams robot{0.5, 6.0, 8};
  SegmentationParams segmentation;
  FieldObstacleParams field_obstacles;
  /// The ball's centre lies this high above the ground (m).
  double ball_radius_m = 0.1125;
  /// Percepts farther than this on the ground are dropped (m).
  double max_range_m = 14.0;
  /// The frame's ground footprint (VisionPercepts::view_m) reaches this far (m): about the range
  /// the network finds robots at (docs/vision.md).
  double view_range_m = 6.0;

  template <class V>
  void visit(V& v) {
    v("network", network);
    v("ball", ball);
    v("goalpost", goalpost);
    v("robot", robot);
    v("segmentation", segmentation);
    v("field_obstacles", field_obstacles);
    v("ball_radius_m", ball_radius_m, config::Range{0.01, 1.0});
    v("max_range_m", max_range_m, config::Range{0.5, 100.0});
    v("view_range_m", view_range_m, config::Range{0.1, 100.0});
  }
};

/// A heatmap peak in camera pixels.
struct PixelDetection {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  double confidence = 0.0;
};

/// What one frame produced before projection, for diagnostics and evaluation.
struct VisionDebug {
  NetworkOutput network;
  /// by HeatmapClass; robots include those found in the segmentation (FieldObstacleParams)
  std::array<std::vector<PixelDetection>, kNumHeatmapClasses> detections;
  std::vector<Eigen::Vector2d> boundary_px;
  std::vector<Eigen::Vector2d> line_px;
};

class Vision {
 public:
  /// Loads the network for images of `camera`'s size; throws VisionModelError (see
  /// VisionNetwork) when the model does not fit.
  Vision(const VisionParams& params, const robots::CameraModel& camera);

  /// Processes one frame. X_RobotCamera is the camera's pose in the robot's ground frame at
  /// the image's exposure time.
  VisionPercepts process(const robots::CameraImage& image, const Eigen::Isometry3d& X_RobotCamera);
  /// The second half of process(): percepts from a network output (for timing the halves apart).
  VisionPercepts percepts_from(NetworkOutput output, robots::TimeUs stamp_us, const Eigen::Isometry3d& X_RobotCamera);

  /// The last frame's intermediate results.
  const VisionDebug& debug() const { return debug_; }
  VisionNetwork& network() { return network_; }
  const VisionParams& params() const { return params_; }

 private:
  /// Robot percepts from the segmentation that the heatmap did not give already.
  void add_field_robots(const NetworkOutput& net, const Eigen::Isometry3d& X_RobotCamera, VisionPercepts* percepts);

  VisionParams params_;
  robots::CameraModel camera_;
  VisionNetwork network_;
  VisionDebug debug_;
};

/// Peaks in camera pixels: cell positions scaled by the pixels per cell.
std::vector<PixelDetection> detections_in_pixels(const std::vector<HeatmapPeak>& peaks, double pixels_per_cell_x,
                                                 double pixels_per_cell_y);

}  // namespace agent
