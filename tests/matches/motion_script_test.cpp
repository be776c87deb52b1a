#include "matches/motion_script.h"

#include <gtest/gtest.h>

namespace {

using matches::MotionScript;
using matches::ScriptPlayer;
using matches::ScriptStep;

ScriptStep walk_at(double at_s, double forward) {
  ScriptStep s;
  s.at_s = at_s;
  s.velocity = Eigen::Vector3d(forward, 0.0, 0.0);
  return s;
}

ScriptStep kick_at(double at_s, double direction_rad, double strength, const Eigen::Vector2d& ball_m) {
  ScriptStep s = walk_at(at_s, 0.2);
  s.kick = true;
  s.kick_direction_rad = direction_rad;
  s.kick_strength = strength;
  s.kick_ball_m = ball_m;
  return s;
}

TEST(ScriptPlayer, AKickStepRequestsOneKickWhenItIsReached) {
  MotionScript script;
  script.steps = {walk_at(0.0, 0.5), kick_at(1.0, 0.5, 0.7, {0.3, 0.1}), walk_at(2.0, 0.1),
                  kick_at(3.0, -0.4, 1.0, {0.25, -0.05})};
  ScriptPlayer player(script, robots::Random(1, "script"));

  const agent::MotionRequest before = player.at(robots::from_seconds(0.5));
  EXPECT_EQ(before.kick.sequence, 0u);
  EXPECT_DOUBLE_EQ(before.gait.velocity.x(), 0.5);

  const agent::MotionRequest at_kick = player.at(robots::from_seconds(1.0));
  EXPECT_EQ(at_kick.kick.sequence, 1u);
  EXPECT_DOUBLE_EQ(at_kick.kick.direction_rad, 0.5);
  EXPECT_DOUBLE_EQ(at_kick.kick.strength, 0.7);
  EXPECT_TRUE(at_kick.kick.ball_m.isApprox(Eigen::Vector2d(0.3, 0.1)));
  EXPECT_DOUBLE_EQ(at_kick.gait.velocity.x(), 0.2);

  // the request stays in force, with the same sequence, until the next kick step
  EXPECT_EQ(player.at(robots::from_seconds(1.5)).kick.sequence, 1u);
  const agent::MotionRequest walking = player.at(robots::from_seconds(2.5));
  EXPECT_EQ(walking.kick.sequence, 1u);
  EXPECT_DOUBLE_EQ(walking.gait.velocity.x(), 0.1);

  // a tick that jumps past a kick step still requests it
  const agent::MotionRequest second = player.at(robots::from_seconds(10.0));
  EXPECT_EQ(second.kick.sequence, 2u);
  EXPECT_DOUBLE_EQ(second.kick.direction_rad, -0.4);
}

}  // namespace
