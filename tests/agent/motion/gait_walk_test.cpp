// The gait with its default parameters on the simulated robot (the Bullet world): it steps and
// walks without falling and makes headway. A scenario-style test, a few seconds of physics each.
#include "agent/motion/keyframe_player.h"
#include "agent/motion/motion_control.h"
#include "world/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace agent {
namespace {

struct WalkResult {
  bool fell = false;
  Eigen::Vector2d mean_velocity_mps = Eigen::Vector2d::Zero();  // robot frame
  double mean_yaw_rate_radps = 0.0;
  double swing_clearance_m = 0.0;  // mean height of the swing sole at mid-swing
};

WalkResult walk(const MotionControlParams& params, const Eigen::Vector3d& command, double duration_s,
                double measure_from_s) {
  const auto model = std::make_shared<const robots::RobotModel>(
      robots::RobotModel::load("nimbro_op2x", robots::RobotModel::default_robots_dir()));
  world::World world(world::WorldSpec{}, 7);
  world.add_robot(model, 0, 1, {0.0, 0.0, 0.0, 0.0});
  world.place_ball({6.0, 4.0, 0.1125});
  MotionControlParams p = params;
  p.getup_enabled = false;
  MotionControl motion(*model, p, default_motions_dir());
  MotionRequest request;
  request.gait.velocity = command;
  const int left_foot = model->link_index("l_foot"), right_foot = model->link_index("r_foot");
  const double sole_below_m = 0.055;  // sole below the ankle roll axis

  WalkResult result;
  Eigen::Vector2d last_xy = Eigen::Vector2d::Zero();
  double turned = 0.0, last_yaw = 0.0, clearance = 0.0;
  Eigen::Vector2d travelled = Eigen::Vector2d::Zero();
  int clearance_samples = 0;
  bool measuring = false;
  while (world.time_us() < robots::from_seconds(duration_s)) {
    const robots::TimeUs now = world.time_us();
    if (now % 10'000 == 0) {
      request.gait.walk = now >= 500'000;
      world.command(0, motion.update(now, world.joint_sensors(0), world.imu(0), request));
      const world::GroundTruthRobot r = world.ground_truth().robots[0];
      if (r.tilt_rad > 1.0 || r.other_part_on_ground) {
        result.fell = true;
        return result;
      }
      const Eigen::Vector2d xy = r.X_FieldTrunk.translation().head<2>();
      const double yaw = std::atan2(r.X_FieldTrunk.linear()(1, 0), r.X_FieldTrunk.linear()(0, 0));
      if (now >= robots::from_seconds(measure_from_s)) {
        if (!measuring) {
          measuring = true;
        } else {
          const double mid_yaw = last_yaw + 0.5 * std::remainder(yaw - last_yaw, 2.0 * M_PI);
          travelled += Eigen::Rotation2Dd(-mid_yaw) * (xy - last_xy);
          turned += std::remainder(yaw - last_yaw, 2.0 * M_PI);
        }
        const GaitState& g = motion.gait_state();
        if (g.mode == GaitState::Mode::walking && std::abs(g.step_progress - 0.5) < 0.1) {
          const int swing = g.support == Side::left ? right_foot : left_foot;
          clearance += r.X_FieldLink[swing].translation().z() - sole_below_m;
          ++clearance_samples;
        }
      }
      last_xy = xy;
      last_yaw = yaw;
    }
    world.step();
  }
  const double t = duration_s - measure_from_s;
  result.mean_velocity_mps = travelled / t;
  result.mean_yaw_rate_radps = turned / t;
  result.swing_clearance_m = clearance_samples > 0 ? clearance / clearance_samples : 0.0;
  return result;
}

TEST(GaitWalk, StepsInPlaceLiftingTheFeet) {
  const WalkResult r = walk(MotionControlParams{}, Eigen::Vector3d::Zero(), 12.0, 4.0);
  ASSERT_FALSE(r.fell);
  EXPECT_GT(r.swing_clearance_m, 0.015);
  // over 4-12 s the sagittal gain of moderate commands (0.5) drifts 0.10 m/s forward here;
  // walk_forward.yaml at zero command measures 0.05 m/s over 6-20 s (0.04 with the gain 0.3)
  EXPECT_LT(r.mean_velocity_mps.norm(), 0.12) << r.mean_velocity_mps.transpose();
}

TEST(GaitWalk, WalksForward) {
  const WalkResult r = walk(MotionControlParams{}, Eigen::Vector3d(1.0, 0.0, 0.0), 12.0, 6.0);
  ASSERT_FALSE(r.fell);
  EXPECT_GT(r.mean_velocity_mps.x(), 0.2);
  EXPECT_LT(std::abs(r.mean_velocity_mps.y()), 0.1);
}

}  // namespace
}  // namespace agent
