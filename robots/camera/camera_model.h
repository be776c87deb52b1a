// The camera model: a pinhole with radial lens distortion (Brown's model, k1 and k2). Pure
// geometry, shared by the renderer (which draws through it) and the robot's vision (which
// projects detections through it); depends on Eigen and robots/ only.
//
// Frames: the camera frame follows the robot convention (x forward along the optical axis,
// y left, z up). Normalised image coordinates are x right, y down: x = -p.y / p.x, y = -p.z / p.x.
// Distortion maps undistorted normalised coordinates to distorted ones,
//   (x_d, y_d) = (x, y) * (1 + k1 r^2 + k2 r^4),  r^2 = x^2 + y^2,
// and pixels are u = cx + f x_d, v = cy + f y_d, continuous, with (0, 0) the top-left corner of
// the image (pixel (i, j) has its centre at (i + 0.5, j + 0.5)).
//
// The diagonal field of view is that of the distorted image (what the lens is sold with): the
// focal length is chosen so that the image corner sees a ray diagonal_fov / 2 off the axis.
#pragma once

#include "robots/model/robot_model.h"

#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace robots {

class CameraModel {
 public:
  /// A camera of `width_px` x `height_px` with the given diagonal field of view (distorted
  /// image) and distortion, principal point at the image centre. Throws config::Error when the
  /// distortion folds over inside the image (the radial map must be increasing).
  CameraModel(int width_px, int height_px, double diagonal_fov_rad, double k1 = 0.0, double k2 = 0.0);
  /// The head camera of a robot description.
  static CameraModel from_params(const CameraParams& params);

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  double focal_px() const { return focal_px_; }
  double cx_px() const { return cx_px_; }
  double cy_px() const { return cy_px_; }
  double k1() const { return k1_; }
  double k2() const { return k2_; }
  /// Largest undistorted radius the model is valid for (where the radial map stops increasing).
  double max_undistorted_radius() const { return max_r_; }

  /// Undistorted normalised coordinates to distorted ones.
  Eigen::Vector2d distort(const Eigen::Vector2d& xy) const;
  /// Inverse of distort() (Newton's method on the radius; exact to ~1e-12).
  Eigen::Vector2d undistort(const Eigen::Vector2d& xy_distorted) const;

  /// Pixel of a point in the camera frame; empty when it is behind the camera or beyond the
  /// lens's valid radius. The pixel may lie outside the image: see in_image().
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_Camera) const;
  /// Unit direction in the camera frame of the ray through pixel `uv_px`.
  Eigen::Vector3d ray(const Eigen::Vector2d& uv_px) const;
  bool in_image(const Eigen::Vector2d& uv_px) const;

 private:
  int width_px_;
  int height_px_;
  double focal_px_;
  double cx_px_;
  double cy_px_;
  double k1_;
  double k2_;
  double max_r_;
};

// The functions below work in any frame F in which the camera's pose X_FCamera is given: the
// field frame for the renderer, the robot frame for the robot's vision.

/// Pixel of a point p_F seen by a camera at X_FCamera.
std::optional<Eigen::Vector2d> project_point(const CameraModel& camera, const Eigen::Isometry3d& X_FCamera,
                                             const Eigen::Vector3d& p_F);

/// A ray in frame F: origin at the camera, unit direction.
struct CameraRay {
  Eigen::Vector3d origin_m;
  Eigen::Vector3d direction;
};
CameraRay pixel_ray(const CameraModel& camera, const Eigen::Isometry3d& X_FCamera, const Eigen::Vector2d& uv_px);
/// Where the ray through a pixel meets the plane z_F = height_m (in front of the camera); empty
/// if it does not.
std::optional<Eigen::Vector3d> pixel_to_plane(const CameraModel& camera, const Eigen::Isometry3d& X_FCamera,
                                              const Eigen::Vector2d& uv_px, double height_m = 0.0);
/// The ground (z_F = 0) the image covers out to `max_range_m` from the camera's foot point: the
/// image border, `samples_per_edge` points per edge, projected onto the ground; border rays that
/// miss it, or meet it farther out, end at that range along their heading. A polygon in the
/// order of the border (clockwise in the image), (x, y) of frame F; empty when the whole border
/// looks away from the ground (upwards).
std::vector<Eigen::Vector2d> ground_footprint(const CameraModel& camera, const Eigen::Isometry3d& X_FCamera,
                                              double max_range_m, int samples_per_edge = 8);
/// Whether `p` lies inside a footprint (even-odd rule; any simple polygon).
bool footprint_contains(const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& p);

}  // namespace robots
