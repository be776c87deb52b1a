#include "robots/camera/camera_model.h"

#include "robots/config/config.h"
#include "robots/model/robot_model.h"
#include "robots/random/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using robots::CameraModel;

const robots::CameraParams& op2x_camera() {
  static const robots::RobotModel model =
      robots::RobotModel::load("nimbro_op2x", robots::RobotModel::default_robots_dir());
  return model.camera();
}

CameraModel head_model() { return CameraModel::from_params(op2x_camera()); }

double angle_off_axis(const Eigen::Vector3d& ray) { return std::acos(ray.normalized().x()); }

TEST(CameraModel, CornerSeesHalfTheDiagonalFieldOfView) {
  const CameraModel m = head_model();
  const double half_fov = 0.5 * op2x_camera().diagonal_fov_rad;
  EXPECT_NEAR(angle_off_axis(m.ray({0.0, 0.0})), half_fov, 1e-9);
  EXPECT_NEAR(angle_off_axis(m.ray({320.0, 240.0})), half_fov, 1e-9);
  EXPECT_NEAR(angle_off_axis(m.ray({160.0, 120.0})), 0.0, 1e-12);
  // barrel distortion: the edge midpoints see more than a pinhole of the same focal length would
  EXPECT_GT(angle_off_axis(m.ray({320.0, 120.0})), std::atan(160.0 / m.focal_px()));
}

TEST(CameraModel, PixelRayPixelRoundTrip) {
  const CameraModel m = head_model();
  double worst = 0.0;
  for (double v = 0.0; v <= 240.0; v += 7.5)
    for (double u = 0.0; u <= 320.0; u += 7.5) {
      const Eigen::Vector2d uv(u, v);
      const auto back = m.project(3.7 * m.ray(uv));
      ASSERT_TRUE(back.has_value()) << u << " " << v;
      worst = std::max(worst, (*back - uv).norm());
    }
  EXPECT_LT(worst, 1e-6);
}

TEST(CameraModel, AxesFollowTheRobotConvention) {
  const CameraModel m(320, 240, M_PI / 2);  // pinhole
  const auto centre = m.project({2.0, 0.0, 0.0});
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x(), 160.0, 1e-9);
  EXPECT_NEAR(centre->y(), 120.0, 1e-9);
  const auto left_up = m.project({2.0, 0.5, 0.3});  // left and up in the camera frame
  ASSERT_TRUE(left_up);
  EXPECT_LT(left_up->x(), 160.0);
  EXPECT_LT(left_up->y(), 120.0);
  EXPECT_NEAR(left_up->x(), 160.0 - m.focal_px() * 0.25, 1e-9);
  EXPECT_FALSE(m.project({-1.0, 0.0, 0.0})) << "behind the camera";
}

TEST(CameraModel, DistortionThatFoldsOverIsRejected) {
  EXPECT_THROW(CameraModel(320, 240, M_PI / 2, -0.5, 0.0), config::Error);
  EXPECT_NO_THROW(CameraModel(320, 240, M_PI / 2, -0.12, 0.02));
  // strong barrel distortion folds at r = 1 / sqrt(-3 k1): rays beyond do not project
  const CameraModel m(320, 240, 1.0, -0.3, 0.0);
  EXPECT_NEAR(m.max_undistorted_radius(), 1.0 / std::sqrt(0.9), 1e-12);
  EXPECT_TRUE(m.project({1.0, -1.0, 0.0}));
  EXPECT_FALSE(m.project({1.0, -1.1, 0.0}));
}

TEST(CameraModel, GroundPointRoundTripThroughThePlane) {
  const CameraModel m = head_model();
  Eigen::Isometry3d X_FieldCamera = Eigen::Isometry3d::Identity();
  X_FieldCamera.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();  // looking down
  X_FieldCamera.translation() = Eigen::Vector3d(-2.0, 1.0, 1.2);
  const Eigen::Vector3d p(0.0, 1.5, 0.0);
  const auto uv = robots::project_point(m, X_FieldCamera, p);
  ASSERT_TRUE(uv && m.in_image(*uv));
  const auto back = robots::pixel_to_plane(m, X_FieldCamera, *uv, 0.0);
  ASSERT_TRUE(back);
  EXPECT_LT((*back - p).norm(), 1e-9);
  EXPECT_FALSE(robots::pixel_to_plane(m, X_FieldCamera, {160.0, 0.0}, 0.0)) << "the top row looks above the horizon";
}

// what the robot's vision does: a pixel onto the ground of the robot frame and back, for a
// head pitched down, yawed and a trunk rolled, over the whole lower half of the image
TEST(CameraModel, PixelGroundPixelRoundTripInTheRobotFrame) {
  const CameraModel m = head_model();
  Eigen::Isometry3d X_RobotCamera = Eigen::Isometry3d::Identity();
  X_RobotCamera.linear() = (Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()) *
                            Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()))
                               .toRotationMatrix();
  X_RobotCamera.translation() = Eigen::Vector3d(0.03, 0.0, 1.25);
  double worst_px = 0.0;
  for (double v = 120.5; v < 240.0; v += 9.0)
    for (double u = 0.5; u < 320.0; u += 9.0) {
      const Eigen::Vector2d uv(u, v);
      for (double height_m : {0.0, 0.1125}) {
        const auto p_Robot = robots::pixel_to_plane(m, X_RobotCamera, uv, height_m);
        ASSERT_TRUE(p_Robot) << uv.transpose();
        EXPECT_NEAR(p_Robot->z(), height_m, 1e-12);
        const auto back = robots::project_point(m, X_RobotCamera, *p_Robot);
        ASSERT_TRUE(back);
        worst_px = std::max(worst_px, (*back - uv).norm());
      }
    }
  EXPECT_LT(worst_px, 1e-6);
}

}  // namespace

namespace {

TEST(CameraModel, GroundFootprintHoldsWhatTheImageSeesOnTheGround) {
  const CameraModel m = head_model();
  Eigen::Isometry3d X_RobotCamera = Eigen::Isometry3d::Identity();
  X_RobotCamera.linear() = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *   // looking left of ahead
                            Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY()))    // and down
                               .toRotationMatrix();
  X_RobotCamera.translation() = Eigen::Vector3d(0.0, 0.0, 1.2);
  const double range_m = 6.0;
  const std::vector<Eigen::Vector2d> footprint = robots::ground_footprint(m, X_RobotCamera, range_m);
  ASSERT_EQ(footprint.size(), 32u);
  // every ground point in the image within range is inside; those out of the image are not
  robots::Random random(3, "footprint");
  int inside_in_view = 0, in_view = 0, outside_out_of_view = 0, out_of_view = 0;
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector2d p(random.uniform(-7.0, 7.0), random.uniform(-7.0, 7.0));
    if (p.norm() > range_m - 0.05) continue;
    const auto uv = robots::project_point(m, X_RobotCamera, {p.x(), p.y(), 0.0});
    const bool seen = uv && m.in_image(*uv);
    // a border sampled at 8 points per edge cuts corners of the curved (distorted) outline
    const auto near_border = [&] {
      if (!uv) return false;
      return std::min({uv->x(), m.width_px() - uv->x(), uv->y(), m.height_px() - uv->y()}) < 4.0;
    };
    if (near_border()) continue;
    if (seen) {
      ++in_view;
      inside_in_view += robots::footprint_contains(footprint, p);
    } else {
      ++out_of_view;
      outside_out_of_view += !robots::footprint_contains(footprint, p);
    }
  }
  ASSERT_GT(in_view, 100);
  ASSERT_GT(out_of_view, 500);
  EXPECT_EQ(inside_in_view, in_view);
  EXPECT_EQ(outside_out_of_view, out_of_view);
  // looking up at the sky: no ground at all
  Eigen::Isometry3d up = X_RobotCamera;
  up.linear() = Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_TRUE(robots::ground_footprint(m, up, range_m).empty());
  EXPECT_FALSE(robots::footprint_contains({}, Eigen::Vector2d(1.0, 0.0)));
}

}  // namespace
