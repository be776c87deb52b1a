// Capture Step planner (Missura, Bennewitz, Behnke 2019; facts §8): models the robot as a linear
// inverted pendulum per axis and chooses the timing and the location of the next step so that a
// disturbed CoM returns to the gait's open-loop limit cycle.
//
// Reads: BalanceState, the gait's support leg and step progress, the (filtered) gait command.
// Provides: StepPlan (inside GaitState).
//
// Coordinates: sagittal x relative to the pivot `sagittal_pivot_m` in front of the support sole
// centre; lateral "inward" distance eta = -side_sign(support) * y from the support sole, which is
// positive towards the swing foot. On the limit cycle the lateral CoM comes to rest at the apex
// alpha beside the support foot at mid-stance, and the support changes when it has swung out to
// the support-exchange location SEL; the sagittal CoM passes over the pivot at the
// lateral apex with the apex velocity u = g_x sigma.
#pragma once

#include "agent/motion/lip.h"
#include "agent/representations/estimation.h"
#include "agent/representations/motion.h"
#include "robots/config/config.h"

#include <Eigen/Core>

#include <optional>

namespace agent {

struct CaptureStepParams {
  /// false: open loop, every plan is the nominal step of the command.
  bool enabled = true;
  /// LIP constant C = omega^2 (1/s^2), fitted to CoM data of open-loop walking by
  /// tools/gait/fit_lip.py (facts §8 quote ~4 for the real robot's gait; the fit here gives
  /// g/C = 0.68 m, about the CoM height).
  double c_per_s2 = 14.5;
  /// alpha: lateral distance of the CoM from the support foot at mid-stance (m). With delta and C
  /// it fixes the nominal step time 2 acosh(delta / alpha) / omega; the default gives 0.373 s
  /// (2.68 Hz, GaitParams::step_frequency_hz) for the fitted C. Refit with C.
  double lateral_apex_m = 0.0715;
  /// delta: support-exchange location of a step without lateral command (m); half the nominal
  /// distance of the feet (OP2X hips 0.16 m apart).
  double min_exchange_m = 0.0904;
  /// Omega: support-exchange location of the outward step at full lateral command (m).
  double max_exchange_m = 0.199;
  /// sigma: CoM velocity over the pivot at full forward command (m/s).
  double max_apex_velocity_mps = 0.5;
  /// gamma: yaw of the opening step at full turn command (rad).
  double max_step_angle_rad = 1.125;
  /// ZMP (pivot) offsets the plan may assume (m): the feet's support polygon (facts §8).
  double zmp_limit_x_m = 0.06;
  double zmp_limit_y_m = 0.03;
  /// The sagittal pivot relative to the sole centre (m): the standing CoM is 0.03 m behind it.
  double sagittal_pivot_m = -0.03;
  /// Step frequency bounds of the closed loop (Hz): the CPG frequency is set within them.
  double min_step_frequency_hz = 1.8;
  double max_step_frequency_hz = 3.6;
  /// Foot placement bounds (m): step length, and distance between the feet.
  double min_step_x_m = -0.15;
  double max_step_x_m = 0.30;
  double min_foot_distance_m = 0.14;
  double max_foot_distance_m = 0.36;
  /// Time constant (s) with which the measured state replaces the model state at mid-step; the
  /// blend fades to zero at the support exchange, where the kinematic CoM jumps.
  double measurement_time_constant_s = 0.02;
  /// Age of the balance state (s); it is forwarded by this much.
  double latency_s = 0.01;
  /// Share of the Capture Step correction applied (0..1): the plan's step location and timing are
  /// the nominal step's plus these fractions of the difference to the full correction. The
  /// LIP is a coarse model of the real robot, so its full correction over-reacts to model
  /// error; partial correction keeps the open-loop limit cycle and still catches pushes.
  double sagittal_placement_gain = 0.3;
  double lateral_placement_gain = 0.3;
  double timing_gain = 0.5;
  /// The sagittal share at moderate commands (normalised Euclidean norm up to
  /// `moderate_command_norm`, what the soccer behaviour sends), falling linearly to
  /// `sagittal_placement_gain` at `full_command_norm` (GaitParams::max_command_norm), and back
  /// to it when walking backward (over forward commands 0 to -0.1). At full command more
  /// correction only shortens the steps (forward 0.45 -> 0.39 m/s with 0.5 throughout, and
  /// backward walking fell), while in 1v1 games, where commands change all the time, 0.5 at
  /// moderate commands cut the falls from 2.81 to 1.56 per robot (seeds 1-8: docs/gait.md).
  double moderate_sagittal_gain = 0.5;
  double moderate_command_norm = 0.6;
  double full_command_norm = 0.8;
  /// Trunk pitch (rad, either way) beyond which the sagittal step location gets more of the
  /// correction, all of it at twice this pitch. The parallel legs tilt the feet with the trunk,
  /// so such a robot stands on its heels (or toes), where the LIP's flat-foot ZMP range no
  /// longer holds and only a full catch step brings the feet back under the CoM: with the
  /// partial correction alone, a robot leaning back after a fast forward step kept stepping
  /// forward and fell backwards about every 40 s of random commands (docs/gait.md). 0: off.
  double heel_pitch_rad = 0.05;
  /// Walking speed the robot reaches over the model's speed of the same steps, per direction
  /// (forward, backward, sideways, turning): feet slip and servos lag, so steps achieve less
  /// than their size. Measured with the walk scenarios (docs/gait.md); speed_mps() uses them.
  double forward_efficiency = 1.0;
  double backward_efficiency = 0.68;
  double lateral_efficiency = 1.19;
  double turn_efficiency = 0.765;

  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("c_per_s2", c_per_s2, config::Range{0.1, 100.0});
    v("lateral_apex_m", lateral_apex_m, config::Range{0.001, 0.5});
    v("min_exchange_m", min_exchange_m, config::Range{0.001, 0.5});
    v("max_exchange_m", max_exchange_m, config::Range{0.001, 0.5});
    v("max_apex_velocity_mps", max_apex_velocity_mps, config::Range{0.0, 2.0});
    v("max_step_angle_rad", max_step_angle_rad, config::Range{0.0, 1.5});
    v("zmp_limit_x_m", zmp_limit_x_m, config::Range{0.0, 0.2});
    v("zmp_limit_y_m", zmp_limit_y_m, config::Range{0.0, 0.2});
    v("sagittal_pivot_m", sagittal_pivot_m, config::Range{-0.2, 0.2});
    v("min_step_frequency_hz", min_step_frequency_hz, config::Range{0.2, 10.0});
    v("max_step_frequency_hz", max_step_frequency_hz, config::Range{0.2, 10.0});
    v("min_step_x_m", min_step_x_m, config::Range{-1.0, 0.0});
    v("max_step_x_m", max_step_x_m, config::Range{0.0, 1.0});
    v("min_foot_distance_m", min_foot_distance_m, config::Range{0.0, 1.0});
    v("max_foot_distance_m", max_foot_distance_m, config::Range{0.0, 1.0});
    v("measurement_time_constant_s", measurement_time_constant_s, config::Range{0.0, 10.0});
    v("latency_s", latency_s, config::Range{0.0, 0.5});
    v("sagittal_placement_gain", sagittal_placement_gain, config::Range{0.0, 1.0});
    v("lateral_placement_gain", lateral_placement_gain, config::Range{0.0, 1.0});
    v("timing_gain", timing_gain, config::Range{0.0, 1.0});
    v("moderate_sagittal_gain", moderate_sagittal_gain, config::Range{0.0, 1.0});
    v("moderate_command_norm", moderate_command_norm, config::Range{0.0, 1.8});
    v("full_command_norm", full_command_norm, config::Range{0.01, 1.8});
    v("heel_pitch_rad", heel_pitch_rad, config::Range{0.0, 1.0});
    v("forward_efficiency", forward_efficiency, config::Range{0.01, 2.0});
    v("backward_efficiency", backward_efficiency, config::Range{0.01, 2.0});
    v("lateral_efficiency", lateral_efficiency, config::Range{0.01, 2.0});
    v("turn_efficiency", turn_efficiency, config::Range{0.01, 2.0});
  }
};

class CaptureStepPlanner {
 public:
  /// Throws config::Error for parameters that contradict each other (alpha < delta <= Omega).
  explicit CaptureStepPlanner(const CaptureStepParams& params = {});

  /// CoM state (support-sole coordinates, x and y) on the nominal limit cycle.
  struct CycleState {
    lip::State sagittal;  ///< x relative to the support sole centre
    lip::State lateral;   ///< y relative to the support sole centre
  };

  /// The open-loop step of a command: where the swing foot lands on the limit cycle.
  StepPlan nominal(const Eigen::Vector3d& command, Side support, double step_progress) const;
  /// The limit-cycle CoM state at a step progress (0..1) of a step of `support`.
  CycleState cycle_state(const Eigen::Vector3d& command, Side support, double step_progress) const;
  /// Nominal duration (s) of a step of `support` under `command`.
  double nominal_step_time_s(const Eigen::Vector3d& command, Side support) const;

  /// One planning tick, `dt_s` after the last: blends the measured state into the model, then
  /// plans the step. A change of `support` starts a new step (the model moves to the new foot).
  StepPlan plan(const BalanceState& balance, Side support, double step_progress, const Eigen::Vector3d& command,
                double dt_s);
  /// Forgets the model state (after standing still or a fall).
  void reset();

  /// Longest time (s) the current step of `support` can last before the modelled lateral CoM
  /// swings out `beyond_m` past the support-exchange location, with the lateral ZMP at its limit
  /// towards the swing foot; none without a model of this step, or when the CoM does not get there.
  std::optional<double> latest_exchange_time_s(const Eigen::Vector3d& command, Side support, double beyond_m) const;

  /// Walking velocity (m/s, m/s, rad/s) of a normalised command at the nominal timing, as the
  /// robot achieves it (the model's speed times the efficiencies).
  Eigen::Vector3d speed_mps(const Eigen::Vector3d& command) const;
  /// The normalised command (clamped to [-1, 1]) for a walking velocity (m/s, m/s, rad/s).
  Eigen::Vector3d normalised_command(const Eigen::Vector3d& velocity) const;

  const CaptureStepParams& params() const { return params_; }
  /// Share of the sagittal step-location correction the plan applies for `command` (before the
  /// heel rule): CaptureStepParams::moderate_sagittal_gain at moderate forward, sideways or
  /// turning commands, sagittal_placement_gain at full command and walking backward.
  double sagittal_gain(const Eigen::Vector3d& command) const;

 private:
  double exchange_location(const Eigen::Vector3d& command, Side support) const;
  double omega() const;

  CaptureStepParams params_;
  // model state in planner coordinates (sagittal from the pivot, lateral inward)
  bool have_model_ = false;
  Side model_support_ = Side::left;
  lip::State model_x_, model_eta_;
  StepPlan last_plan_;
};

}  // namespace agent
