#include "robots/camera/camera_model.h"

#include "robots/config/config.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace robots {

namespace {

// beyond this undistorted radius (89.4 degrees off the axis) no lens is modelled
constexpr double kMaxRadius = 100.0;

double radial_scale(double k1, double k2, double r2) { return 1.0 + k1 * r2 + k2 * r2 * r2; }

// smallest radius where d/dr [r (1 + k1 r^2 + k2 r^4)] = 1 + 3 k1 r^2 + 5 k2 r^4 reaches zero
double fold_radius(double k1, double k2) {
  double s = std::numeric_limits<double>::infinity();
  if (k2 == 0.0) {
    if (k1 < 0.0) s = -1.0 / (3.0 * k1);
  } else {
    const double disc = 9.0 * k1 * k1 - 20.0 * k2;
    if (disc >= 0.0) {
      const double q = std::sqrt(disc);
      for (double root : {(-3.0 * k1 - q) / (10.0 * k2), (-3.0 * k1 + q) / (10.0 * k2)})
        if (root > 0.0) s = std::min(s, root);
    }
  }
  return std::min(kMaxRadius, std::sqrt(s));
}

}  // namespace

CameraModel::CameraModel(int width_px, int height_px, double diagonal_fov_rad, double k1, double k2)
    : width_px_(width_px), height_px_(height_px), cx_px_(0.5 * width_px), cy_px_(0.5 * height_px), k1_(k1), k2_(k2) {
  if (width_px < 1 || height_px < 1) throw config::Error("camera: image size must be positive");
  if (!(diagonal_fov_rad > 0.0 && diagonal_fov_rad < M_PI))
    throw config::Error("camera: diagonal_fov_rad must be in (0, pi)");
  max_r_ = fold_radius(k1, k2);
  const double t = std::tan(0.5 * diagonal_fov_rad);
  if (t >= max_r_)
    throw config::Error("camera: the distortion (k1 " + std::to_string(k1) + ", k2 " + std::to_string(k2) +
                        ") folds over inside the field of view; the radial map must increase up to the corner");
  const double half_diagonal_px = 0.5 * std::hypot(width_px, height_px);
  focal_px_ = half_diagonal_px / (t * radial_scale(k1, k2, t * t));
}

CameraModel CameraModel::from_params(const CameraParams& p) {
  return CameraModel(p.width_px, p.height_px, p.diagonal_fov_rad, p.radial_k1, p.radial_k2);
}

Eigen::Vector2d CameraModel::distort(const Eigen::Vector2d& xy) const {
  return xy * radial_scale(k1_, k2_, xy.squaredNorm());
}

Eigen::Vector2d CameraModel::undistort(const Eigen::Vector2d& xy_distorted) const {
  const double rd = xy_distorted.norm();
  if (rd == 0.0) return xy_distorted;
  const double rd_max = max_r_ * radial_scale(k1_, k2_, max_r_ * max_r_);
  double r = std::min(rd, max_r_);
  if (rd >= rd_max) {
    r = max_r_;
  } else {
    for (int i = 0; i < 30; ++i) {
      const double r2 = r * r;
      const double f = r * radial_scale(k1_, k2_, r2) - rd;
      const double df = 1.0 + 3.0 * k1_ * r2 + 5.0 * k2_ * r2 * r2;
      const double step = f / df;
      r = std::clamp(r - step, 0.0, max_r_);
      if (std::abs(step) < 1e-15) break;
    }
  }
  return xy_distorted * (r / rd);
}

std::optional<Eigen::Vector2d> CameraModel::project(const Eigen::Vector3d& p_Camera) const {
  if (!(p_Camera.x() > 1e-9)) return std::nullopt;
  const Eigen::Vector2d xy(-p_Camera.y() / p_Camera.x(), -p_Camera.z() / p_Camera.x());
  if (xy.norm() > max_r_) return std::nullopt;
  const Eigen::Vector2d d = distort(xy);
  return Eigen::Vector2d(cx_px_ + focal_px_ * d.x(), cy_px_ + focal_px_ * d.y());
}

Eigen::Vector3d CameraModel::ray(const Eigen::Vector2d& uv_px) const {
  const Eigen::Vector2d xy =
      undistort(Eigen::Vector2d((uv_px.x() - cx_px_) / focal_px_, (uv_px.y() - cy_px_) / focal_px_));
  return Eigen::Vector3d(1.0, -xy.x(), -xy.y()).normalized();
}

bool CameraModel::in_image(const Eigen::Vector2d& uv_px) const {
  return uv_px.x() >= 0.0 && uv_px.y() >= 0.0 && uv_px.x() < width_px_ && uv_px.y() < height_px_;
}

std::optional<Eigen::Vector2d> project_point(const CameraModel& camera, const Eigen::Isometry3d& X_FCamera,
                                             const Eigen::Vector3d& p_F) {
  return camera.project(X_FCamera.inverse() * p_F);
}

CameraRay pixel_ray(const CameraModel& camera, const Eigen::Isometry3d& X_FCamera, const Eigen::Vector2d& uv_px) {
  return {X_FCamera.translation(), X_FCamera.linear() * camera.ray(uv_px)};
}

std::optional<Eigen::Vector3d> pixel_to_plane(const CameraModel& camera, const Eigen::Isometry3d& X_FCamera,
                                              const Eigen::Vector2d& uv_px, double height_m) {
  const CameraRay ray = pixel_ray(camera, X_FCamera, uv_px);
  if (std::abs(ray.direction.z()) < 1e-12) return std::nullopt;
  const double t = (height_m - ray.origin_m.z()) / ray.direction.z();
  if (t <= 0.0) return std::nullopt;
  return ray.origin_m + t * ray.direction;
}

std::vector<Eigen::Vector2d> ground_footprint(const CameraModel& camera, const Eigen::Isometry3d& X_FCamera,
                                              double max_range_m, int samples_per_edge) {
  const double w = camera.width_px(), h = camera.height_px();
  const Eigen::Vector2d corners[] = {{0.0, 0.0}, {w, 0.0}, {w, h}, {0.0, h}};
  const Eigen::Vector2d foot_m = X_FCamera.translation().head<2>();
  std::vector<Eigen::Vector2d> polygon;
  bool sees_ground = false;
  for (int edge = 0; edge < 4; ++edge)
    for (int k = 0; k < samples_per_edge; ++k) {
      const Eigen::Vector2d uv =
          corners[edge] + (corners[(edge + 1) % 4] - corners[edge]) * (static_cast<double>(k) / samples_per_edge);
      const CameraRay ray = pixel_ray(camera, X_FCamera, uv);
      const Eigen::Vector2d heading = ray.direction.head<2>();
      if (ray.direction.z() < 0.0) {
        sees_ground = true;
        const Eigen::Vector3d ground_m = ray.origin_m + (-ray.origin_m.z() / ray.direction.z()) * ray.direction;
        if ((ground_m.head<2>() - foot_m).norm() <= max_range_m) {
          polygon.push_back(ground_m.head<2>());
          continue;
        }
      }
      // straight down or up leaves no heading: such a ray adds no point
      if (heading.norm() > 1e-9) polygon.push_back(foot_m + max_range_m * heading.normalized());
    }
  if (!sees_ground) polygon.clear();
  return polygon;
}

bool footprint_contains(const std::vector<Eigen::Vector2d>& footprint, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = footprint.size() - 1; i < footprint.size(); j = i++) {
    const Eigen::Vector2d& a = footprint[i];
    const Eigen::Vector2d& b = footprint[j];
    // an edge the horizontal line through p crosses, to the right of p
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
  }
  return inside;
}

}  // namespace robots
