// What perception provides: the objects and field features one camera frame shows, in the
// robot frame. Two providers fill it: the vision pipeline (rendered or real camera -> CNN ->
// post-processing) and, in the simulator only, oracle perception (ground truth with a noise
// model); no consumer knows which one it has.
#pragma once

#include "robots/io/time.h"

#include <Eigen/Core>

#include <vector>

namespace agent {

/// One detected object. Positions are on the ground in the robot frame: origin on the ground
/// below the trunk, x forward along the trunk's heading, y left, no tilt.
struct ObjectPercept {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  ///< image position (x right, y down); oracle: projected
  double confidence = 0.0;                          ///< 0..1
};

/// Everything one camera frame shows (provided by the vision pipeline or oracle perception).
struct VisionPercepts {
  bool valid = false;             ///< false: no frame processed yet
  robots::TimeUs stamp_us = 0;    ///< exposure time of the frame
  std::vector<ObjectPercept> balls;      ///< best first
  std::vector<ObjectPercept> goalposts;  ///< foot points of the posts
  std::vector<ObjectPercept> robots;     ///< foot points of other robots
  /// Points on the white field lines (incl. the centre circle), robot frame, m.
  std::vector<Eigen::Vector2d> line_points_m;
  /// The field boundary as a polyline of ground points, left to right, robot frame, m.
  std::vector<Eigen::Vector2d> field_boundary_m;
  /// Centres of the penalty marks and the centre mark, when perception detects them.
  std::vector<ObjectPercept> penalty_marks;
  /// The ground the frame looked at, robot frame, m: the image border projected on the ground
  /// out to the range robots are found at (robots/camera: ground_footprint). What lies inside
  /// and was not seen was not there; empty when not known.
  std::vector<Eigen::Vector2d> view_m;
};

/// The percepts by kind, as the vision pipeline (agent/vision) fills them.
using BallPercept = ObjectPercept;
using GoalpostPercept = ObjectPercept;
using RobotPercept = ObjectPercept;

}  // namespace agent
