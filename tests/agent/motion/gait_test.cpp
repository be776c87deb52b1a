#include "agent/motion/gait.h"

#include "agent/motion/leg_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

namespace agent {
namespace {

constexpr robots::TimeUs kTickUs = 10'000;

class GaitTest : public ::testing::Test {
 protected:
  GaitTest() : layout(JointLayout::nimbro_op2x()) {}

  Gait make_gait(bool capture_steps = false, const GaitParams& gait = GaitParams{},
                 const InWalkKickParams& kick = InWalkKickParams{}) const {
    CaptureStepParams cs;
    cs.enabled = capture_steps;
    cs.latency_s = 0.0;
    return Gait(gait, cs, kick, legs, layout);
  }

  double q(const robots::JointRequest& r, JointId id) const { return r.position_rad[layout.index(id)]; }

  LegJoints leg(const robots::JointRequest& r, Side side) const {
    const bool left = side == Side::left;
    LegJoints j;
    j.hip_yaw_rad = q(r, left ? JointId::l_hip_yaw : JointId::r_hip_yaw);
    j.hip_roll_rad = q(r, left ? JointId::l_hip_roll : JointId::r_hip_roll);
    j.hip_pitch_rad = q(r, left ? JointId::l_hip_pitch : JointId::r_hip_pitch);
    j.knee_pitch_rad = q(r, left ? JointId::l_knee_pitch : JointId::r_knee_pitch);
    j.ankle_pitch_rad = -(j.hip_pitch_rad + j.knee_pitch_rad);
    j.ankle_roll_rad = q(r, left ? JointId::l_ankle_roll : JointId::r_ankle_roll);
    return j;
  }

  // a perfect estimator of the model's limit cycle at the gait's own phase
  static BalanceState on_the_cycle(const Gait& gait, const GaitState& state) {
    const auto s = gait.planner().cycle_state(state.filtered_command, state.support, state.step_progress);
    BalanceState balance;
    balance.valid = true;
    balance.support = state.support;
    balance.com_m = Eigen::Vector2d(s.sagittal.x_m, s.lateral.x_m);
    balance.com_velocity_mps = Eigen::Vector2d(s.sagittal.v_mps, s.lateral.v_mps);
    return balance;
  }

  JointLayout layout;
  LegGeometry legs;
};

GaitCommand walk(double x, double y, double yaw) { return {true, Eigen::Vector3d(x, y, yaw)}; }

TEST(LimitedCommand, SingleAxesPassAndCombinedCommandsAreScaledByTheirWeightedSum) {
  GaitParams params;
  params.max_command_norm = 0.8;
  params.max_command_sum = 0.8;
  params.command_sum_turn_weight = 0.5;
  EXPECT_TRUE(limited_command(params, Eigen::Vector3d(0.8, 0.0, 0.0)).isApprox(Eigen::Vector3d(0.8, 0.0, 0.0)));
  EXPECT_TRUE(limited_command(params, Eigen::Vector3d(0.0, -0.8, 0.0)).isApprox(Eigen::Vector3d(0.0, -0.8, 0.0)));
  EXPECT_TRUE(limited_command(params, Eigen::Vector3d(0.0, 0.0, 2.0)).isApprox(Eigen::Vector3d(0.0, 0.0, 0.8)))
      << "clamped to 1, then to the norm";
  // forward and sideways at once: within the norm (0.57 each) but beyond the sum
  const Eigen::Vector3d diagonal = limited_command(params, Eigen::Vector3d(0.57, 0.57, 0.0));
  EXPECT_NEAR(diagonal.x(), 0.4, 1e-9);
  EXPECT_NEAR(diagonal.y(), 0.4, 1e-9);
  // a turn counts half: forward 0.6 with turn 0.4 is at the sum and passes
  EXPECT_TRUE(limited_command(params, Eigen::Vector3d(0.6, 0.0, -0.4)).isApprox(Eigen::Vector3d(0.6, 0.0, -0.4)));
  const Eigen::Vector3d wide = limited_command(params, Eigen::Vector3d(0.5, 0.3, 0.4));
  EXPECT_NEAR(std::abs(wide.x()) + std::abs(wide.y()) + 0.5 * std::abs(wide.z()), 0.8, 1e-9);
  EXPECT_NEAR(wide.x() / wide.z(), 0.5 / 0.4, 1e-9) << "the direction is kept";
}

TEST_F(GaitTest, StandingIsTheRobotsStandingPoseAndDoesNotMove) {
  Gait gait = make_gait();
  robots::JointRequest request;
  GaitState state;
  gait.update(GaitCommand{}, KickRequest{}, BalanceState{}, kTickUs, &request, &state);
  const robots::JointRequest first = request;
  for (int i = 0; i < 100; ++i) {
    gait.update(GaitCommand{}, KickRequest{}, BalanceState{}, kTickUs, &request, &state);
    EXPECT_EQ(request.position_rad, first.position_rad);
  }
  EXPECT_EQ(state.mode, GaitState::Mode::standing);
  EXPECT_EQ(request.position_rad, gait.standing_pose_rad());
  // robot.yaml's standing pose
  const auto model = robots::RobotModel::load("nimbro_op2x", robots::RobotModel::default_robots_dir());
  const JointLayout from_model = JointLayout::from_model(model);
  for (int i = 0; i < kJointIdCount; ++i) {
    const auto id = static_cast<JointId>(i);
    EXPECT_NEAR(q(request, id), model.standing_pose_rad()[from_model.index(id)], 1e-4) << joint_name(id);
  }
}

TEST_F(GaitTest, JointTrajectoriesAreContinuousFromStartToStop) {
  Gait gait = make_gait();
  robots::JointRequest request, previous;
  GaitState state;
  gait.update(GaitCommand{}, KickRequest{}, BalanceState{}, kTickUs, &previous, &state);
  double worst_step = 0.0;
  bool lifted = false;
  auto tick = [&](const GaitCommand& command) {
    gait.update(command, KickRequest{}, BalanceState{}, kTickUs, &request, &state);
    for (int j = 0; j < layout.size(); ++j)
      worst_step = std::max(worst_step, std::abs(request.position_rad[j] - previous.position_rad[j]));
    lifted |= std::abs(q(request, JointId::l_knee_pitch) - q(request, JointId::r_knee_pitch)) > 0.2;
    previous = request;
  };
  for (int i = 0; i < 300; ++i) tick(walk(0.8, 0.0, 0.0));
  EXPECT_EQ(state.mode, GaitState::Mode::walking);
  for (int i = 0; i < 300; ++i) tick(walk(0.3, 0.6, -0.6));
  for (int i = 0; i < 300; ++i) tick(walk(-0.5, -0.4, 0.8));
  for (int i = 0; i < 600 && state.mode != GaitState::Mode::standing; ++i) tick(GaitCommand{});
  EXPECT_EQ(state.mode, GaitState::Mode::standing);
  EXPECT_TRUE(lifted);
  EXPECT_LT(worst_step, 0.1);  // below 10 rad/s on every joint
  EXPECT_EQ(request.position_rad, gait.standing_pose_rad());
  // once stopped, nothing moves
  for (int i = 0; i < 50; ++i) {
    gait.update(GaitCommand{}, KickRequest{}, BalanceState{}, kTickUs, &request, &state);
    EXPECT_EQ(request.position_rad, gait.standing_pose_rad());
  }
}

TEST_F(GaitTest, StraightWalkingIsMirrorSymmetricHalfACycleApart) {
  // 2 Hz: a step is a whole number of ticks, so the cycle can be compared half a cycle apart
  GaitParams two_hz;
  two_hz.step_frequency_hz = 2.0;
  Gait gait = make_gait(false, two_hz);
  robots::JointRequest request;
  GaitState state;
  for (int i = 0; i < 400; ++i) gait.update(walk(0.6, 0, 0), KickRequest{}, BalanceState{}, kTickUs, &request, &state);
  std::vector<robots::JointRequest> cycle;
  for (int i = 0; i < 150; ++i) {
    gait.update(walk(0.6, 0, 0), KickRequest{}, BalanceState{}, kTickUs, &request, &state);
    cycle.push_back(request);
  }
  ASSERT_NEAR(state.step_frequency_hz, 2.0, 1e-12);  // 50 ticks a step
  for (int k = 0; k < 100; ++k) {
    const LegJoints l = leg(cycle[k], Side::left);
    const LegJoints r = leg(cycle[k + 50], Side::right);
    EXPECT_NEAR(l.hip_pitch_rad, r.hip_pitch_rad, 1e-9);
    EXPECT_NEAR(l.knee_pitch_rad, r.knee_pitch_rad, 1e-9);
    EXPECT_NEAR(l.hip_roll_rad, -r.hip_roll_rad, 1e-9);
    EXPECT_NEAR(l.ankle_roll_rad, -r.ankle_roll_rad, 1e-9);
    EXPECT_NEAR(l.hip_yaw_rad, -r.hip_yaw_rad, 1e-9);
    EXPECT_NEAR(q(cycle[k], JointId::l_shoulder_pitch), q(cycle[k + 50], JointId::r_shoulder_pitch), 1e-9);
    EXPECT_NEAR(q(cycle[k], JointId::l_shoulder_roll), -q(cycle[k + 50], JointId::r_shoulder_roll), 1e-9);
  }
  // the feet really travel: the sole moves back and forth by about a step
  double x_min = 1, x_max = -1;
  for (int k = 0; k < 100; ++k) {
    const double x = leg_forward_kinematics(legs, Side::left, leg(cycle[k], Side::left)).translation().x();
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
  }
  EXPECT_NEAR(x_max - x_min, state.step_size.x(), 0.02);
  EXPECT_GT(state.step_size.x(), 0.1);
}

TEST_F(GaitTest, ZeroCommandStepsInPlace) {
  Gait gait = make_gait();
  robots::JointRequest request;
  GaitState state;
  double knee_min = 10, knee_max = -10;
  for (int i = 0; i < 300; ++i) {
    gait.update(walk(0, 0, 0), KickRequest{}, BalanceState{}, kTickUs, &request, &state);
    if (i < 100) continue;
    const Eigen::Vector3d sole = leg_forward_kinematics(legs, Side::left, leg(request, Side::left)).translation();
    EXPECT_NEAR(q(request, JointId::l_hip_yaw), 0.0, 1e-12);
    EXPECT_NEAR(sole.x(), legs.sole_forward_m, 0.01);  // no sagittal travel
    knee_min = std::min(knee_min, q(request, JointId::l_knee_pitch));
    knee_max = std::max(knee_max, q(request, JointId::l_knee_pitch));
  }
  EXPECT_GT(knee_max - knee_min, 0.2);  // but the feet lift
}

TEST_F(GaitTest, HipSwingMovesTheTrunkOverTheSupportFoot) {
  // the hip swing alone (no trunk lean, feet not spread)
  GaitParams swing_only;
  swing_only.support_lean_rad = 0.0;
  swing_only.halt_leg_angle_x_rad = 0.0;
  Gait gait = make_gait(false, swing_only);
  robots::JointRequest request;
  GaitState state;
  const double standing_y = leg_forward_kinematics(legs, Side::right, LegJoints{}).translation().y();
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    gait.update(walk(0, 0, 0), KickRequest{}, BalanceState{}, kTickUs, &request, &state);
    if (i < 100 || std::abs(state.step_progress - 0.5) > 0.05) continue;
    // mid-step: the support sole is nearer to below the trunk than when standing
    const Side support = state.support;
    const double y = leg_forward_kinematics(legs, support, leg(request, support)).translation().y();
    EXPECT_LT(std::abs(y), std::abs(standing_y) - 0.01) << (support == Side::left ? "left" : "right");
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST_F(GaitTest, LoadMovesToTheLandedFootOverTheDoubleSupport) {
  const double d = 0.3 * std::numbers::pi;
  EXPECT_NEAR(left_load_share(0.0, d), 1.0, 1e-12);  // the right foot has just landed
  EXPECT_NEAR(left_load_share(0.5 * d, d), 0.5, 1e-12);
  EXPECT_NEAR(left_load_share(d, d), 0.0, 1e-12);
  EXPECT_NEAR(left_load_share(2.0, d), 0.0, 1e-12);  // right single support
  EXPECT_NEAR(left_load_share(std::numbers::pi + 0.5 * d, d), 0.5, 1e-12);
  EXPECT_NEAR(left_load_share(5.0, d), 1.0, 1e-12);  // left single support
  for (double p = 0.0; p < 2.0 * std::numbers::pi; p += 0.01)
    EXPECT_LT(std::abs(left_load_share(p + 0.01, d) - left_load_share(p, d)), 0.06) << p;
}

TEST_F(GaitTest, SupportLeanRollsTheTrunkOverTheSupportFootWithTheFeetLevel) {
  GaitParams params;
  params.support_lean_rad = 0.1;
  params.hip_swing_rad = 0.0;
  params.step_height_m = 0.0;  // the swing foot stays on the ground plane
  const double d = params.double_support_fraction * std::numbers::pi;
  // middle of the right single support: the trunk rolls right (positive roll) by the lean
  const double phase = 0.5 * (std::numbers::pi + d);
  const GaitPatternPose pose = gait_pattern(params, legs, phase, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 1.0);
  for (Side side : {Side::left, Side::right}) {
    const Eigen::Isometry3d X_TrunkSole =
        leg_forward_kinematics(legs, side, abstract_to_joints(pose.leg[static_cast<int>(side)]));
    // a sole rolled by -0.1 in the trunk frame is level under a trunk rolled by +0.1
    const Eigen::Matrix3d R_WorldSole = Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()) * X_TrunkSole.linear();
    EXPECT_NEAR(R_WorldSole(2, 2), 1.0, 1e-9);
  }
  // both soles stay on one level plane: the turned trunk's hips sit at different heights
  Eigen::Isometry3d R_World = Eigen::Isometry3d::Identity();
  R_World.rotate(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()));
  const double z_left =
      (R_World * leg_forward_kinematics(legs, Side::left, abstract_to_joints(pose.leg[0]))).translation().z();
  const double z_right =
      (R_World * leg_forward_kinematics(legs, Side::right, abstract_to_joints(pose.leg[1]))).translation().z();
  EXPECT_NEAR(z_left, z_right, 0.002);
}

TEST_F(GaitTest, FeetLiftOnlyOnceTheLateralSwingIsUnderWay) {
  GaitParams params;
  params.lift_blend_delay = 0.5;
  params.support_lean_rad = 0.0;  // the lean changes the leg lengths from the start
  const double swing_phase = 0.5 * (std::numbers::pi + params.double_support_fraction * std::numbers::pi);
  const double standing = gait_pattern(params, legs, swing_phase, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0)
                              .leg[0]
                              .extension;
  auto lift_at = [&](double blend) {
    return gait_pattern(params, legs, swing_phase, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), blend).leg[0].extension -
           standing;
  };
  EXPECT_NEAR(lift_at(0.4), 0.0, 1e-12);
  EXPECT_GT(lift_at(0.75), 0.0);
  EXPECT_GT(lift_at(1.0), lift_at(0.75));
}

TEST_F(GaitTest, TurningOpensTheFootOnTheTurningSide) {
  Gait gait = make_gait();
  robots::JointRequest request;
  GaitState state;
  double left_max = 0, right_min = 0, left_min = 0;
  for (int i = 0; i < 400; ++i) {
    gait.update(walk(0, 0, 1.0), KickRequest{}, BalanceState{}, kTickUs, &request, &state);
    left_max = std::max(left_max, q(request, JointId::l_hip_yaw));
    left_min = std::min(left_min, q(request, JointId::l_hip_yaw));
    right_min = std::min(right_min, q(request, JointId::r_hip_yaw));
  }
  // both feet turn left relative to the trunk at times, never beyond the V
  EXPECT_GT(left_max, 0.2);
  EXPECT_GE(left_min, -1e-12);
  EXPECT_LT(right_min, 1e-12);
}

TEST_F(GaitTest, CaptureStepsOnTheLimitCycleKeepTheNominalTiming) {
  Gait gait = make_gait(true);
  robots::JointRequest request;
  GaitState state;
  gait.update(walk(0.5, 0, 0), KickRequest{}, BalanceState{}, kTickUs, &request, &state);
  int closed = 0;
  for (int i = 0; i < 400; ++i) {
    gait.update(walk(0.5, 0, 0), KickRequest{}, on_the_cycle(gait, state), kTickUs, &request, &state);
    // once the command has ramped up and a step has passed, the plan is the nominal one
    if (!state.plan.closed_loop || i < 200) continue;
    ++closed;
    const StepPlan nominal = gait.planner().nominal(state.filtered_command, state.support, state.step_progress);
    // (the CPG's phase runs at its own frequency, which the fitted model matches to 0.01 Hz)
    EXPECT_NEAR(state.step_frequency_hz, nominal.step_frequency_hz, 2e-3);
    EXPECT_NEAR(state.plan.foot_step.x(), nominal.foot_step.x(), 1e-4);
  }
  EXPECT_EQ(closed, 200);
  EXPECT_NEAR(state.step_frequency_hz, GaitParams{}.step_frequency_hz, 0.01);
}

TEST_F(GaitTest, KickSwingsTheRightFootTowardsTheBall) {
  const double direction = -0.6;
  // the kick at the gait's own timing, so that it can be compared with the plain gait tick by tick
  InWalkKickParams same_timing;
  same_timing.step_frequency_hz = 0.0;
  auto run = [&](bool kick, double* peak_dx, double* peak_dy, double* left_change) {
    Gait gait = make_gait(false, GaitParams{}, same_timing);
    Gait reference = make_gait(false, GaitParams{}, same_timing);
    robots::JointRequest request, plain;
    GaitState state, plain_state;
    KickRequest request_kick;
    int kicking_ticks = 0;
    double best = 0.0;
    *left_change = 0.0;
    for (int i = 0; i < 400; ++i) {
      if (kick && i == 250) {
        request_kick.sequence = 1;
        request_kick.foot = KickRequest::Foot::right;
        request_kick.direction_rad = direction;
        request_kick.ball_m = Eigen::Vector2d(legs.sole_forward_m, -legs.hip_yaw_y_m) +
                              gait.kick().optimal_ball_position(direction);
      }
      gait.update(walk(0.3, 0, 0), request_kick, BalanceState{}, kTickUs, &request, &state);
      reference.update(walk(0.3, 0, 0), KickRequest{}, BalanceState{}, kTickUs, &plain, &plain_state);
      if (state.kicking) ++kicking_ticks;
      const Eigen::Vector3d d = leg_forward_kinematics(legs, Side::right, leg(request, Side::right)).translation() -
                                leg_forward_kinematics(legs, Side::right, leg(plain, Side::right)).translation();
      if (d.head<2>().norm() > best) {
        best = d.head<2>().norm();
        *peak_dx = d.x();
        *peak_dy = d.y();
      }
      for (JointId id : {JointId::l_hip_pitch, JointId::l_knee_pitch, JointId::l_hip_roll})
        *left_change = std::max(*left_change, std::abs(q(request, id) - q(plain, id)));
    }
    return kicking_ticks;
  };
  double dx = 0, dy = 0, left = 0;
  EXPECT_EQ(run(false, &dx, &dy, &left), 0);
  const int ticks = run(true, &dx, &dy, &left);
  // exactly the right leg's swing step
  EXPECT_NEAR(ticks, 1.0 / (GaitParams{}.step_frequency_hz * robots::to_seconds(kTickUs)), 1.0);
  EXPECT_GT(std::hypot(dx, dy), 0.1);
  EXPECT_NEAR(std::atan2(dy, dx), direction, 0.02);
  EXPECT_EQ(left, 0.0);
}

TEST_F(GaitTest, KickingStepRunsAtTheKicksStepFrequency) {
  Gait gait = make_gait();
  robots::JointRequest request;
  GaitState state;
  KickRequest kick;
  int kicking_ticks = 0;
  for (int i = 0; i < 400; ++i) {
    if (i == 250) {
      kick.sequence = 1;
      kick.foot = KickRequest::Foot::right;
      kick.ball_m = Eigen::Vector2d(legs.sole_forward_m, -legs.hip_yaw_y_m) + gait.kick().optimal_ball_position(0.0);
    }
    gait.update(walk(0.3, 0, 0), kick, BalanceState{}, kTickUs, &request, &state);
    if (state.kicking) {
      // the tick that starts the kicking step still advanced at the walking frequency
      if (kicking_ticks > 0) {
        EXPECT_DOUBLE_EQ(state.step_frequency_hz, InWalkKickParams{}.step_frequency_hz);
      }
      ++kicking_ticks;
    }
  }
  EXPECT_NEAR(kicking_ticks, 1.0 / (InWalkKickParams{}.step_frequency_hz * robots::to_seconds(kTickUs)), 1.0);
}

TEST_F(GaitTest, InfeasibleKickIsRejected) {
  Gait gait = make_gait();
  robots::JointRequest request;
  GaitState state;
  for (int i = 0; i < 100; ++i) gait.update(walk(0.3, 0, 0), KickRequest{}, BalanceState{}, kTickUs, &request, &state);
  KickRequest kick;
  kick.sequence = 7;
  kick.foot = KickRequest::Foot::right;
  kick.direction_rad = 1.2;  // inward across the left leg
  gait.update(walk(0.3, 0, 0), kick, BalanceState{}, kTickUs, &request, &state);
  EXPECT_EQ(state.last_kick_sequence, 7u);
  EXPECT_TRUE(state.last_kick_rejected);
  // the automatic choice takes the left foot for that direction
  kick.sequence = 8;
  kick.foot = KickRequest::Foot::automatic;
  gait.update(walk(0.3, 0, 0), kick, BalanceState{}, kTickUs, &request, &state);
  EXPECT_FALSE(state.last_kick_rejected);
}

TEST_F(GaitTest, NoKickWhileWalkingBackward) {
  // the same request kicks when walking forward and is turned down when walking backward
  auto kicked = [&](double forward) {
    Gait gait = make_gait();
    robots::JointRequest request;
    GaitState state;
    KickRequest kick;
    bool kicking = false;
    for (int i = 0; i < 400; ++i) {
      if (i == 250) {
        kick.sequence = 1;
        kick.foot = KickRequest::Foot::right;
        kick.ball_m = Eigen::Vector2d(legs.sole_forward_m, -legs.hip_yaw_y_m) + gait.kick().optimal_ball_position(0.0);
      }
      gait.update(walk(forward, 0, 0), kick, BalanceState{}, kTickUs, &request, &state);
      kicking = kicking || state.kicking;
    }
    EXPECT_EQ(state.last_kick_sequence, 1u);
    EXPECT_EQ(state.last_kick_rejected, !kicking);
    return kicking;
  };
  EXPECT_TRUE(kicked(0.3));
  EXPECT_TRUE(kicked(0.0));
  EXPECT_FALSE(kicked(-0.3));
}

TEST_F(GaitTest, TrunkPitchBeyondTheDeadbandIsTakenOutOfBothLegs) {
  GaitParams params;
  params.tilt_compensation_gain = 0.5;
  params.tilt_compensation_deadband_rad = 0.06;
  CaptureStepParams cs;
  cs.latency_s = 0.0;
  cs.heel_pitch_rad = 0.0;  // the plan must not see the pitch: only the legs should
  // leg pitch (abstract, positive swings the foot back) of both legs after 300 ticks of walking,
  // the last one with the given trunk pitch
  auto leg_pitch = [&](double last_pitch_rad) {
    Gait gait(params, cs, InWalkKickParams{}, legs, layout);
    robots::JointRequest request;
    GaitState state;
    gait.update(walk(0.3, 0, 0), KickRequest{}, BalanceState{}, kTickUs, &request, &state);
    for (int i = 0; i < 300; ++i) {
      BalanceState balance = on_the_cycle(gait, state);
      balance.trunk_pitch_rad = i == 299 ? last_pitch_rad : 0.0;
      gait.update(walk(0.3, 0, 0), KickRequest{}, balance, kTickUs, &request, &state);
    }
    EXPECT_TRUE(state.plan.closed_loop);
    return Eigen::Vector2d(joints_to_abstract(leg(request, Side::left)).leg_angle_rad.y(),
                           joints_to_abstract(leg(request, Side::right)).leg_angle_rad.y());
  };
  const Eigen::Vector2d upright = leg_pitch(0.0);
  // within the deadband the gait's own lean stays
  EXPECT_NEAR((leg_pitch(-0.05) - upright).norm(), 0.0, 1e-9);
  EXPECT_NEAR((leg_pitch(0.05) - upright).norm(), 0.0, 1e-9);
  // pitched back 0.16 rad: both feet swing back by half of the 0.10 rad beyond it, and forward
  // when pitched forward
  const Eigen::Vector2d back = leg_pitch(-0.16) - upright;
  EXPECT_NEAR(back.x(), 0.05, 1e-6);
  EXPECT_NEAR(back.y(), 0.05, 1e-6);
  const Eigen::Vector2d forward = leg_pitch(0.16) - upright;
  EXPECT_NEAR(forward.x(), -0.05, 1e-6);
  EXPECT_NEAR(forward.y(), -0.05, 1e-6);
}

}  // namespace
}  // namespace agent
