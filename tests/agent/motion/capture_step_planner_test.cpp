#include "agent/motion/capture_step_planner.h"

#include "agent/motion/gait_pattern.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace agent {
namespace {

// the balance state a perfect estimator reports on the limit cycle, `age_s` old
BalanceState on_cycle(const CaptureStepPlanner& planner, const Eigen::Vector3d& command, Side support, double progress,
                      double age_s = 0.0) {
  const double t_step = planner.nominal_step_time_s(command, support);
  const auto s = planner.cycle_state(command, support, progress - age_s / t_step);
  BalanceState b;
  b.valid = true;
  b.support = support;
  b.com_m = Eigen::Vector2d(s.sagittal.x_m, s.lateral.x_m);
  b.com_velocity_mps = Eigen::Vector2d(s.sagittal.v_mps, s.lateral.v_mps);
  return b;
}

// A textbook pendulum (C = 4, a 2 Hz cycle with a clear lateral swing) applying its whole
// correction: the planner's logic is tested on it; the robot's fitted defaults are tested for
// consistency with the gait below.
CaptureStepParams textbook() {
  CaptureStepParams params;
  params.c_per_s2 = 4.0;
  params.lateral_apex_m = 0.0709;
  params.min_exchange_m = 0.08;
  params.max_exchange_m = 0.11;
  params.min_step_frequency_hz = 1.2;
  params.max_step_frequency_hz = 2.4;
  params.sagittal_placement_gain = params.moderate_sagittal_gain = params.lateral_placement_gain = 1.0;
  params.timing_gain = 1.0;
  params.forward_efficiency = params.backward_efficiency = params.lateral_efficiency = params.turn_efficiency = 1.0;
  return params;
}
CaptureStepPlanner full_correction() { return CaptureStepPlanner(textbook()); }

TEST(CaptureStepPlanner, LimitCycleGivesTheNominalStep) {
  const Eigen::Vector3d commands[] = {{0, 0, 0}, {0.5, 0, 0}, {-0.4, 0, 0}, {0.6, 0.5, 0.3}, {0.2, -0.7, -0.5}};
  for (const auto& command : commands) {
    for (Side support : {Side::left, Side::right}) {
      for (double progress : {0.15, 0.5, 0.8}) {
        CaptureStepPlanner planner = full_correction();
        const BalanceState b = on_cycle(planner, command, support, progress, planner.params().latency_s);
        const StepPlan plan = planner.plan(b, support, progress, command, 0.01);
        const StepPlan nominal = planner.nominal(command, support, progress);
        EXPECT_TRUE(plan.closed_loop);
        EXPECT_LT((plan.foot_step - nominal.foot_step).norm(), 1e-9);
        EXPECT_NEAR(plan.remaining_time_s, nominal.remaining_time_s, 1e-9);
        EXPECT_NEAR(plan.step_frequency_hz, nominal.step_frequency_hz, 1e-9);
        EXPECT_LT(plan.zmp_m.norm(), 1e-9);
        EXPECT_LT((plan.end_com_m - nominal.end_com_m).norm(), 1e-9);
      }
    }
  }
}

TEST(CaptureStepPlanner, NominalStepHasTheConfiguredGeometry) {
  const CaptureStepPlanner planner;
  const CaptureStepParams& p = planner.params();
  // in place: the feet 2 delta apart, at the CPG's own step frequency (the fitted model's timing)
  const StepPlan still = planner.nominal(Eigen::Vector3d::Zero(), Side::left, 0.0);
  EXPECT_NEAR(still.foot_step.y(), -2 * p.min_exchange_m, 1e-12);
  EXPECT_NEAR(still.foot_step.x(), 0.0, 1e-12);
  EXPECT_NEAR(still.step_frequency_hz, GaitParams{}.step_frequency_hz, 0.01);
  // turning left opens the left foot (right support) and closes the right
  EXPECT_NEAR(planner.nominal({0, 0, 1}, Side::right, 0.0).foot_step.z(), p.max_step_angle_rad, 1e-12);
  EXPECT_EQ(planner.nominal({0, 0, 1}, Side::left, 0.0).foot_step.z(), 0.0);
  // walking left: the left foot steps out to 2 SEL, the right one closes to 2 delta
  EXPECT_NEAR(planner.nominal({0, 1, 0}, Side::right, 0.0).foot_step.y(), 2 * p.max_exchange_m, 1e-12);
  EXPECT_NEAR(planner.nominal({0, 1, 0}, Side::left, 0.0).foot_step.y(), -2 * p.min_exchange_m, 1e-12);
}

TEST(CaptureStepPlanner, LateralPushTowardsTheSwingSideGivesAnEarlierWiderStep) {
  const Eigen::Vector3d command(0.3, 0, 0);
  CaptureStepPlanner planner = full_correction();
  // left support: the swing foot is to the right; a push to the right
  BalanceState b = on_cycle(planner, command, Side::left, 0.3, planner.params().latency_s);
  b.com_velocity_mps.y() -= 0.15;
  const StepPlan plan = planner.plan(b, Side::left, 0.3, command, 0.01);
  const StepPlan nominal = planner.nominal(command, Side::left, 0.3);
  EXPECT_LT(plan.remaining_time_s, nominal.remaining_time_s - 0.05);
  EXPECT_GT(plan.step_frequency_hz, nominal.step_frequency_hz);
  EXPECT_LT(plan.foot_step.y(), nominal.foot_step.y() - 0.02);  // further to the right
  EXPECT_LT(plan.zmp_m.y(), 0.0);  // the pivot moves to the right edge of the foot: against the push
}

TEST(CaptureStepPlanner, LateralPushTowardsTheSupportSideDelaysTheStep) {
  const Eigen::Vector3d command(0.3, 0, 0);
  CaptureStepPlanner planner = full_correction();
  BalanceState b = on_cycle(planner, command, Side::left, 0.3, planner.params().latency_s);
  b.com_velocity_mps.y() += 0.05;
  const StepPlan plan = planner.plan(b, Side::left, 0.3, command, 0.01);
  const StepPlan nominal = planner.nominal(command, Side::left, 0.3);
  EXPECT_GT(plan.remaining_time_s, nominal.remaining_time_s + 0.03);
  EXPECT_LT(plan.step_frequency_hz, nominal.step_frequency_hz);
}

TEST(CaptureStepPlanner, LatestExchangeTimeBoundsHowLongAStepMayLast) {
  const Eigen::Vector3d command(0.3, 0, 0);
  CaptureStepPlanner planner = full_correction();
  EXPECT_FALSE(planner.latest_exchange_time_s(command, Side::left, 0.0)) << "no model yet";
  const BalanceState b = on_cycle(planner, command, Side::left, 0.3, planner.params().latency_s);
  planner.plan(b, Side::left, 0.3, command, 0.01);
  EXPECT_FALSE(planner.latest_exchange_time_s(command, Side::right, 0.0)) << "a model of the other foot's step";
  const auto on_cycle_s = planner.latest_exchange_time_s(command, Side::left, 0.0);
  ASSERT_TRUE(on_cycle_s);
  // the ZMP held towards the swing foot slows the swing out: later than the nominal exchange
  EXPECT_GT(*on_cycle_s, planner.nominal(command, Side::left, 0.3).remaining_time_s);
  const auto beyond_s = planner.latest_exchange_time_s(command, Side::left, 0.05);
  ASSERT_TRUE(beyond_s);
  EXPECT_GT(*beyond_s, *on_cycle_s);

  // a CoM already swinging out towards the swing foot gets there sooner
  CaptureStepPlanner pushed = full_correction();
  BalanceState fast = b;
  fast.com_velocity_mps.y() -= 0.15;  // left support: the swing foot is to the right
  pushed.plan(fast, Side::left, 0.3, command, 0.01);
  const auto pushed_s = pushed.latest_exchange_time_s(command, Side::left, 0.0);
  ASSERT_TRUE(pushed_s);
  EXPECT_LT(*pushed_s, *on_cycle_s - 0.05);
}

TEST(CaptureStepPlanner, SagittalPushesGiveLargerSteps) {
  const Eigen::Vector3d command(0.3, 0, 0);
  for (double push : {0.3, -0.3}) {
    CaptureStepPlanner planner = full_correction();
    BalanceState b = on_cycle(planner, command, Side::right, 0.4, planner.params().latency_s);
    b.com_velocity_mps.x() += push;
    const StepPlan plan = planner.plan(b, Side::right, 0.4, command, 0.01);
    const StepPlan nominal = planner.nominal(command, Side::right, 0.4);
    EXPECT_GT(push * (plan.foot_step.x() - nominal.foot_step.x()), 0.03) << "push " << push;
    EXPECT_NEAR(std::abs(plan.zmp_m.x()), planner.params().zmp_limit_x_m, 1e-12);  // the pivot at its limit
  }
  // a strong backward push is caught by a backward step
  CaptureStepPlanner planner = full_correction();
  BalanceState b = on_cycle(planner, command, Side::right, 0.4, planner.params().latency_s);
  b.com_velocity_mps.x() -= 0.6;
  EXPECT_LT(planner.plan(b, Side::right, 0.4, command, 0.01).foot_step.x(), -0.05);
}

TEST(CaptureStepPlanner, DisabledPlannerIsOpenLoop) {
  CaptureStepParams params;
  params.enabled = false;
  CaptureStepPlanner planner(params);
  BalanceState b = on_cycle(planner, {0.3, 0, 0}, Side::left, 0.3);
  b.com_velocity_mps += Eigen::Vector2d(0.4, -0.3);
  const StepPlan plan = planner.plan(b, Side::left, 0.3, {0.3, 0, 0}, 0.01);
  EXPECT_FALSE(plan.closed_loop);
  EXPECT_LT((plan.foot_step - planner.nominal({0.3, 0, 0}, Side::left, 0.3).foot_step).norm(), 1e-15);
}

TEST(CaptureStepPlanner, ModelFollowsTheCycleAcrossSupportExchanges) {
  // an estimator that reports the limit cycle exactly and at once, for two whole steps at 100 Hz
  const Eigen::Vector3d command(0.5, 0.2, 0.0);
  CaptureStepParams params = textbook();
  params.latency_s = 0.0;
  CaptureStepPlanner planner(params);
  Side support = Side::right;
  double progress = 0.05;
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    const BalanceState b = on_cycle(planner, command, support, progress);
    const StepPlan plan = planner.plan(b, support, progress, command, 0.01);
    const StepPlan nominal = planner.nominal(command, support, progress);
    worst = std::max(worst, (plan.foot_step - nominal.foot_step).norm());
    progress += plan.step_frequency_hz * 0.01;
    if (progress >= 1.0) {
      progress -= 1.0;
      support = other_side(support);
    }
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(CaptureStepPlanner, GainsApplyThatShareOfTheCorrectionPerAxis) {
  const Eigen::Vector3d command(0.3, 0, 0);
  auto plan_with = [&](double sagittal_gain, double lateral_gain, double timing_gain) {
    CaptureStepParams params = textbook();
    params.max_step_frequency_hz = 10.0;  // unclamped, so that the shares are exact
    params.sagittal_placement_gain = params.moderate_sagittal_gain = sagittal_gain;
    params.lateral_placement_gain = lateral_gain;
    params.timing_gain = timing_gain;
    CaptureStepPlanner planner(params);
    BalanceState b = on_cycle(planner, command, Side::left, 0.3, params.latency_s);
    b.com_m.x() -= 0.05;  // leaning back, and pushed sideways
    b.com_velocity_mps += Eigen::Vector2d(0.0, -0.04);
    return planner.plan(b, Side::left, 0.3, command, 0.01);
  };
  const StepPlan nominal = full_correction().nominal(command, Side::left, 0.3);
  const StepPlan none = plan_with(0.0, 0.0, 0.0);
  EXPECT_LT((none.foot_step - nominal.foot_step).norm(), 1e-12);
  EXPECT_NEAR(none.step_frequency_hz, nominal.step_frequency_hz, 1e-9);
  // placement: at the same timing, each axis lies its own share of the way to the full correction
  const StepPlan kept = plan_with(0.0, 0.0, 1.0), full = plan_with(1.0, 1.0, 1.0);
  EXPECT_GT(std::abs(full.foot_step.x() - kept.foot_step.x()), 0.003);
  EXPECT_GT(std::abs(full.foot_step.y() - kept.foot_step.y()), 0.003);
  const StepPlan mixed = plan_with(0.5, 0.25, 1.0);
  EXPECT_NEAR(mixed.foot_step.x(), kept.foot_step.x() + 0.5 * (full.foot_step.x() - kept.foot_step.x()), 1e-12);
  EXPECT_NEAR(mixed.foot_step.y(), kept.foot_step.y() + 0.25 * (full.foot_step.y() - kept.foot_step.y()), 1e-12);
  // timing: the frequency lies that share of the way from the nominal one
  EXPECT_GT(full.step_frequency_hz, nominal.step_frequency_hz + 0.1);
  EXPECT_NEAR(plan_with(1.0, 1.0, 0.5).step_frequency_hz, 0.5 * (nominal.step_frequency_hz + full.step_frequency_hz),
              1e-9);
}

TEST(CaptureStepPlanner, ARobotOnItsHeelsGetsTheWholeSagittalCorrection) {
  const Eigen::Vector3d command(0.3, 0, 0);
  auto plan_at_pitch = [&](double sagittal_gain, double trunk_pitch_rad) {
    CaptureStepParams params = textbook();
    params.sagittal_placement_gain = params.moderate_sagittal_gain = sagittal_gain;
    params.lateral_placement_gain = 0.3;
    params.heel_pitch_rad = 0.05;
    CaptureStepPlanner planner(params);
    BalanceState b = on_cycle(planner, command, Side::left, 0.3, params.latency_s);
    b.com_m.x() -= 0.05;  // leaning back
    b.trunk_pitch_rad = trunk_pitch_rad;
    return planner.plan(b, Side::left, 0.3, command, 0.01);
  };
  const double kept = plan_at_pitch(0.0, 0.0).foot_step.x(), full = plan_at_pitch(1.0, 0.0).foot_step.x();
  ASSERT_LT(full, kept - 0.01) << "leaning back, the full correction steps shorter";
  // upright: the partial share; beyond the heel pitch more of it, all of it at twice that pitch
  EXPECT_NEAR(plan_at_pitch(0.3, 0.0).foot_step.x(), kept + 0.3 * (full - kept), 1e-12);
  EXPECT_NEAR(plan_at_pitch(0.3, -0.04).foot_step.x(), kept + 0.3 * (full - kept), 1e-12);
  EXPECT_NEAR(plan_at_pitch(0.3, -0.075).foot_step.x(), kept + 0.65 * (full - kept), 1e-12);
  EXPECT_NEAR(plan_at_pitch(0.3, -0.2).foot_step.x(), full, 1e-12);
  EXPECT_NEAR(plan_at_pitch(0.3, 0.2).foot_step.x(), full, 1e-12) << "on its toes likewise";
  // the lateral share stays
  EXPECT_NEAR(plan_at_pitch(0.3, -0.2).foot_step.y(), plan_at_pitch(0.3, 0.0).foot_step.y(), 1e-12);
}

TEST(CaptureStepPlanner, SpeedConversionsInvertEachOther) {
  const CaptureStepPlanner planner;
  const Eigen::Vector3d g(0.5, -0.3, 0.8);
  const Eigen::Vector3d v = planner.speed_mps(g);
  EXPECT_GT(v.x(), 0.0);
  EXPECT_LT(v.y(), 0.0);
  EXPECT_LT((planner.normalised_command(v) - g).norm(), 1e-9);
  // forward speed: one step of 2 (sigma/omega) sinh(omega tau) every 2 tau
  const double step = planner.nominal({1, 0, 0}, Side::left, 0).foot_step.x();
  EXPECT_NEAR(planner.speed_mps({1, 0, 0}).x(), step * planner.nominal({1, 0, 0}, Side::left, 0).step_frequency_hz, 1e-12);
  EXPECT_EQ(planner.normalised_command({10, 0, 0}).x(), 1.0);
}

TEST(CaptureStepPlanner, SpeedsScaleWithTheMeasuredEfficiencies) {
  CaptureStepParams params;
  params.forward_efficiency = params.backward_efficiency = params.lateral_efficiency = params.turn_efficiency = 1.0;
  const CaptureStepPlanner model(params);
  params.forward_efficiency = 0.8;
  params.backward_efficiency = 0.5;
  params.lateral_efficiency = 0.6;
  params.turn_efficiency = 0.4;
  const CaptureStepPlanner planner(params);
  EXPECT_NEAR(planner.speed_mps({1, 0, 0}).x(), 0.8 * model.speed_mps({1, 0, 0}).x(), 1e-12);
  EXPECT_NEAR(planner.speed_mps({-1, 0, 0}).x(), 0.5 * model.speed_mps({-1, 0, 0}).x(), 1e-12);
  EXPECT_NEAR(planner.speed_mps({0, -0.5, 0}).y(), 0.6 * model.speed_mps({0, -0.5, 0}).y(), 1e-12);
  EXPECT_NEAR(planner.speed_mps({0, 0, 0.7}).z(), 0.4 * model.speed_mps({0, 0, 0.7}).z(), 1e-12);
  for (const Eigen::Vector3d& g : {Eigen::Vector3d(-0.6, 0.2, -0.4), Eigen::Vector3d(0.9, -0.7, 0.1)})
    EXPECT_LT((planner.normalised_command(planner.speed_mps(g)) - g).norm(), 1e-9);
}

TEST(CaptureStepPlanner, ModerateCommandsGetMoreOfTheSagittalCorrection) {
  CaptureStepParams params = textbook();
  params.sagittal_placement_gain = 0.3;
  params.moderate_sagittal_gain = 0.5;
  params.moderate_command_norm = 0.6;
  params.full_command_norm = 0.8;
  const CaptureStepPlanner planner(params);
  EXPECT_DOUBLE_EQ(planner.sagittal_gain({0.0, 0.0, 0.0}), 0.5);
  EXPECT_DOUBLE_EQ(planner.sagittal_gain({0.36, 0.48, 0.0}), 0.5);  // norm 0.6
  EXPECT_NEAR(planner.sagittal_gain({0.7, 0.0, 0.0}), 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(planner.sagittal_gain({0.8, 0.0, 0.0}), 0.3);
  EXPECT_DOUBLE_EQ(planner.sagittal_gain({0.0, 0.0, 1.0}), 0.3);
  // walking backward keeps the partial share: more correction there collapsed backward walking
  EXPECT_NEAR(planner.sagittal_gain({-0.05, 0.3, 0.0}), 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(planner.sagittal_gain({-0.4, 0.0, 0.0}), 0.3);

  // the plan applies that share: leaning back at a moderate command it steps shorter than at
  // the same disturbance with the full-command share
  auto step_x = [&](double moderate_gain) {
    CaptureStepParams p = params;
    p.moderate_sagittal_gain = moderate_gain;
    CaptureStepPlanner planner(p);
    const Eigen::Vector3d command(0.3, 0, 0);
    BalanceState b = on_cycle(planner, command, Side::left, 0.3, p.latency_s);
    b.com_m.x() -= 0.05;
    return planner.plan(b, Side::left, 0.3, command, 0.01).foot_step.x();
  };
  EXPECT_LT(step_x(0.5), step_x(0.3) - 0.002);

  params.moderate_command_norm = 0.8;
  EXPECT_THROW(CaptureStepPlanner{params}, config::Error);
}

TEST(CaptureStepPlanner, InconsistentParametersAreRejected) {
  CaptureStepParams params;
  params.lateral_apex_m = params.min_exchange_m + 0.01;  // beyond the exchange location: no lateral swing at all
  EXPECT_THROW(CaptureStepPlanner{params}, config::Error);
}

}  // namespace
}  // namespace agent
