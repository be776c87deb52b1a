// The vision's percepts from a network output, without rendering: robots that the segmentation
// shows standing close (FieldObstacleParams).
#include "agent/vision/vision.h"

#include "robots/model/robot_model.h"

#include <gtest/gtest.h>

namespace {

constexpr int kWidth = 80, kHeight = 56;

// a camera 1.1 m up, looking forward and `pitch_rad` down, in the robot's ground frame
Eigen::Isometry3d camera_pose(double pitch_rad = 0.5) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(0.05, 0.0, 1.1);
  X.linear() = Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return X;
}

// no heatmap peaks; turf below row `edge`, background above
agent::NetworkOutput field_view(int edge) {
  agent::NetworkOutput out;
  out.width_cells = kWidth;
  out.height_cells = kHeight;
  for (auto& h : out.heatmaps) h.assign(kWidth * kHeight, 0.0f);
  out.segments = {kWidth, kHeight, std::vector<std::uint8_t>(kWidth * kHeight)};
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      out.segments.class_id[y * kWidth + x] =
          static_cast<std::uint8_t>(y < edge ? agent::SegmentClass::Background : agent::SegmentClass::Field);
  return out;
}

void hide(agent::NetworkOutput& out, int x0, int x1, int y0, int y1) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      out.segments.class_id[y * kWidth + x] = static_cast<std::uint8_t>(agent::SegmentClass::Background);
}

class VisionFieldRobots : public ::testing::Test {
 protected:
  VisionFieldRobots()
      : camera_(robots::CameraModel::from_params(
            robots::RobotModel::load("nimbro_op2x", robots::RobotModel::default_robots_dir()).camera())),
        vision_(agent::VisionParams{}, camera_) {}
  agent::VisionPercepts percepts(agent::NetworkOutput out) {
    return vision_.percepts_from(std::move(out), 0, camera_pose());
  }
  robots::CameraModel camera_;
  agent::Vision vision_;
};

TEST_F(VisionFieldRobots, RobotHidingTheTurfToTheImageBottomIsAnObstacleAhead) {
  agent::NetworkOutput out = field_view(8);
  hide(out, 32, 48, 8, kHeight);  // from the field's edge down to the bottom, in the middle
  const agent::VisionPercepts p = percepts(std::move(out));
  ASSERT_EQ(p.robots.size(), 1u);
  const agent::ObjectPercept& robot = p.robots.front();
  EXPECT_GT(robot.position_m.x(), 0.3);  // ahead, at the image's lower edge or nearer
  EXPECT_LT(robot.position_m.x(), 1.5);
  EXPECT_NEAR(robot.position_m.y(), 0.0, 0.1);
  EXPECT_DOUBLE_EQ(robot.confidence, agent::VisionParams{}.field_obstacles.confidence);
}

TEST_F(VisionFieldRobots, RobotStandingOnTheTurfIsFoundAtItsFeet) {
  agent::NetworkOutput out = field_view(8);
  hide(out, 20, 30, 8, 40);  // hides the turf from the edge down to row 40: feet at row 40
  const agent::VisionPercepts p = percepts(std::move(out));
  ASSERT_EQ(p.robots.size(), 1u);
  const Eigen::Vector2d feet_px = p.robots.front().pixel;
  const auto ground = robots::pixel_to_plane(camera_, camera_pose(), feet_px, 0.0);
  ASSERT_TRUE(ground);
  EXPECT_NEAR(feet_px.y(), 40 * camera_.height_px() / double(kHeight), 1e-9);
  EXPECT_LT((p.robots.front().position_m - ground->head<2>()).norm(), 1e-9);
  EXPECT_GT(p.robots.front().position_m.y(), 0.0);  // left of the image centre: to the left
}

TEST_F(VisionFieldRobots, BallLowObjectsNarrowSpecksAndFarRobotsAreNot) {
  agent::NetworkOutput out = field_view(8);
  hide(out, 60, 64, 44, 48);  // a ball-sized object on the turf near the bottom
  hide(out, 10, 11, 30, 34);  // a speck one cell wide
  hide(out, 40, 44, 8, 12);   // an object at the field's edge, far away
  EXPECT_TRUE(percepts(std::move(out)).robots.empty());
  // looking down at its own feet, what hides the turf at the image's bottom may be the robot itself
  agent::NetworkOutput feet = field_view(0);
  hide(feet, 32, 48, 30, kHeight);
  EXPECT_TRUE(vision_.percepts_from(std::move(feet), 0, camera_pose(0.9)).robots.empty());
  agent::NetworkOutput off = field_view(8);
  hide(off, 32, 48, 8, kHeight);
  agent::VisionParams params;
  params.field_obstacles.enabled = false;
  agent::Vision without(params, camera_);
  EXPECT_TRUE(without.percepts_from(std::move(off), 0, camera_pose()).robots.empty());
}

}  // namespace
