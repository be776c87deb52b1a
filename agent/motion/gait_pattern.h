// The open-loop central pattern generator of the omnidirectional gait (after Missura & Behnke
// 2013, facts §8): motion primitives in NimbRo's abstract leg space, driven by the gait phase.
//
// Reads: the gait phase, the CPG step size, the filtered gait command, the start/stop blend.
// Provides: abstract leg poses and arm joint angles (a pure function, no state).
//
// Phase: one step is pi; the left leg swings in (d, pi) and the right in (pi + d, 2 pi), with the
// double-support length d at the start of each step. The step size is what the trunk travels
// per step: x forward (m), y to the left (m), yaw (rad); the swing foot of an outward step lands
// 2 |y| further out (its closing step brings the feet back together) and an opening turn step
// turns the feet 2 yaw apart.
#pragma once

#include "agent/motion/leg_geometry.h"
#include "agent/motion/leg_kinematics.h"
#include "robots/config/config.h"

#include <Eigen/Core>

#include <array>

namespace agent {

struct GaitParams {
  /// Open-loop step frequency (Hz, steps per second; facts §8: 2 Hz on the real robot; the
  /// simulated one was tuned with tools/gait/tune_gait.py, docs/gait.md).
  double step_frequency_hz = 2.68;
  /// Double support as a fraction of a step (facts §8: ~19%).
  double double_support_fraction = 0.29;
  /// Foot lift at mid-swing (m; facts §8: 0.06).
  double step_height_m = 0.07;
  /// Standing pose in abstract space. 0.0641 is the knee angle 0.72 rad of robot.yaml's pose.
  double halt_extension = 0.0641;
  double halt_leg_angle_x_rad = 0.048;  ///< outward leg roll (positive spreads the feet)
  double halt_leg_angle_y_rad = 0.0;
  double halt_foot_angle_x_rad = 0.0;  ///< outward foot roll
  /// Lateral hip swing: leg roll amplitude that moves the trunk over the support foot (rad).
  double hip_swing_rad = 0.036;
  /// Trunk roll towards the support foot about the support hip, feet kept level (rad): it
  /// brings the upper body over the support hip, whose roll servo cannot hold an upright trunk
  /// with the other leg lifted.
  double support_lean_rad = 0.033;
  /// Flattens the lean's sinusoid (1 = sinusoid): it reaches most of its amplitude before the
  /// foot lifts and keeps it until the foot lands.
  double support_lean_flatness = 1.0;
  /// Outward leg roll during support at full lateral command, to keep the legs apart (rad).
  double lateral_push_out_rad = 0.089;
  /// Leg pitch offsets (rad per unit command) that shift the trunk ahead of the feet when
  /// walking forward, and (roll) towards the lateral walking direction.
  double lean_forward_rad = 0.059;
  double lean_lateral_rad = 0.037;
  /// Arm swing: shoulder pitch amplitude per metre of step length (rad/m).
  double arm_swing_rad_per_m = 1.0;
  /// Lateral arm swing: both arms roll towards the support side with the hip swing (rad); their
  /// weight unloads the support hip.
  double arm_roll_swing_rad = 0.0;
  /// Standing arm and head pose (rad; robot.yaml's standing pose).
  double halt_shoulder_pitch_rad = 0.1;
  double halt_shoulder_roll_rad = 0.12;  ///< outward, mirrored for the right arm
  double halt_elbow_pitch_rad = -0.4;
  double halt_neck_yaw_rad = 0.0;
  double halt_head_pitch_rad = 0.0;
  /// Largest Euclidean norm of the normalised command: a command beyond it (full speed on two
  /// axes at once, say) is scaled down to it, keeping its direction.
  double max_command_norm = 0.8;
  /// Largest weighted sum |g_x| + |g_y| + w |g_z| of the normalised command, w the turn weight:
  /// a combined command beyond it is scaled down, keeping its direction; a single axis up to
  /// max_command_norm passes. Walking forward and sideways at once at the norm limit alone
  /// fell every 40 s of random commands, forward and turning every 400 s (docs/gait.md).
  double max_command_sum = 0.8;
  double command_sum_turn_weight = 0.5;
  /// Acceleration limits of the normalised command (1/s; facts §8: ~0.6).
  Eigen::Vector3d command_acceleration_per_s = Eigen::Vector3d(0.6, 0.6, 0.6);
  /// Rate limits of the CPG step size (m/s, m/s, rad/s): how fast a Capture Step plan, or the
  /// nominal step of a changing command, reaches the swing amplitudes.
  Eigen::Vector3d step_size_rate = Eigen::Vector3d(2.0, 2.0, 8.0);
  /// Time to blend between standing and walking (s).
  double blend_time_s = 0.5;
  /// Fraction of the blend before the feet start to lift (the lateral swing comes first).
  double lift_blend_delay = 0.5;
  /// A stopping gait halts once the filtered command is below this (normalised).
  double stop_command_threshold = 0.05;
  /// Stiffness of all joints while walking (0..1).
  double stiffness = 1.0;
  /// Stiffness of the swing leg at mid-swing (0..1); it returns to `stiffness` for the landing.
  double swing_stiffness = 1.0;
  /// The walking gait takes this share of the trunk pitch beyond `tilt_compensation_deadband_rad`
  /// (either way) out of both legs' pitch: the leg angles are relative to the trunk, so a trunk
  /// pitched back carries the swing foot forward (a backward catch step falls short) and keeps
  /// the support foot ahead of the CoM. Below the deadband the gait's own lean stays.
  double tilt_compensation_gain = 0.5;
  double tilt_compensation_deadband_rad = 0.06;

  template <class V>
  void visit(V& v) {
    v("step_frequency_hz", step_frequency_hz, config::Range{0.2, 5.0});
    v("double_support_fraction", double_support_fraction, config::Range{0.0, 0.6});
    v("step_height_m", step_height_m, config::Range{0.0, 0.2});
    v("halt_extension", halt_extension, config::Range{0.0, 0.8});
    v("halt_leg_angle_x_rad", halt_leg_angle_x_rad, config::Range{-0.3, 0.3});
    v("halt_leg_angle_y_rad", halt_leg_angle_y_rad, config::Range{-0.5, 0.5});
    v("halt_foot_angle_x_rad", halt_foot_angle_x_rad, config::Range{-0.3, 0.3});
    v("hip_swing_rad", hip_swing_rad, config::Range{0.0, 0.3});
    v("support_lean_rad", support_lean_rad, config::Range{0.0, 0.4});
    v("support_lean_flatness", support_lean_flatness, config::Range{1.0, 5.0});
    v("lateral_push_out_rad", lateral_push_out_rad, config::Range{0.0, 0.3});
    v("lean_forward_rad", lean_forward_rad, config::Range{-0.3, 0.3});
    v("lean_lateral_rad", lean_lateral_rad, config::Range{-0.3, 0.3});
    v("arm_swing_rad_per_m", arm_swing_rad_per_m, config::Range{0.0, 10.0});
    v("arm_roll_swing_rad", arm_roll_swing_rad, config::Range{0.0, 1.0});
    v("halt_shoulder_pitch_rad", halt_shoulder_pitch_rad, config::Range{-3.0, 3.0});
    v("halt_shoulder_roll_rad", halt_shoulder_roll_rad, config::Range{-1.6, 1.6});
    v("halt_elbow_pitch_rad", halt_elbow_pitch_rad, config::Range{-2.4, 0.0});
    v("halt_neck_yaw_rad", halt_neck_yaw_rad, config::Range{-3.0, 3.0});
    v("halt_head_pitch_rad", halt_head_pitch_rad, config::Range{-3.0, 3.0});
    v("max_command_norm", max_command_norm, config::Range{0.1, 1.8});
    v("max_command_sum", max_command_sum, config::Range{0.1, 3.0});
    v("command_sum_turn_weight", command_sum_turn_weight, config::Range{0.0, 1.0});
    v("command_acceleration_per_s", command_acceleration_per_s, config::Range{0.01, 100.0});
    v("step_size_rate", step_size_rate, config::Range{0.01, 100.0});
    v("blend_time_s", blend_time_s, config::Range{0.01, 10.0});
    v("lift_blend_delay", lift_blend_delay, config::Range{0.0, 0.99});
    v("stop_command_threshold", stop_command_threshold, config::Range{0.0, 1.0});
    v("stiffness", stiffness, config::Range{0.0, 1.0});
    v("swing_stiffness", swing_stiffness, config::Range{0.0, 1.0});
    v("tilt_compensation_gain", tilt_compensation_gain, config::Range{0.0, 1.0});
    v("tilt_compensation_deadband_rad", tilt_compensation_deadband_rad, config::Range{0.0, 1.0});
  }
};

/// The pattern's output for one instant.
struct GaitPatternPose {
  std::array<AbstractLegPose, 2> leg;  ///< indexed by Side (left = 0)
  std::array<double, 2> leg_stiffness{1.0, 1.0};  ///< servo stiffness of each leg (0..1)
  std::array<double, 2> shoulder_pitch_rad{};
  std::array<double, 2> shoulder_roll_rad{};
  std::array<double, 2> elbow_pitch_rad{};
};

/// The swing profile of a leg at its leg phase (rad, wrapped to [0, 2 pi)): the foot's place in
/// the step, -1 (behind) to +1 (ahead): a sinusoid over the swing (d, pi), then a linear push
/// back over the support (pi, 2 pi + d).
double swing_profile(double leg_phase_rad, double double_support_rad);
/// The lift profile: sin over the swing after the double support, 0 elsewhere.
double lift_profile(double leg_phase_rad, double double_support_rad);

/// The share of the weight on the left foot that the pattern implies at gait phase `phase_rad`:
/// it moves to the foot that has just landed over the double support, smoothly, and stays there
/// for the single support.
double left_load_share(double phase_rad, double double_support_rad);

/// The normalised command the gait walks for `velocity`: each axis clamped to [-1, 1], then
/// scaled down to `max_command_norm` and to `max_command_sum` if beyond them.
Eigen::Vector3d limited_command(const GaitParams& params, const Eigen::Vector3d& velocity);

/// The CPG at gait phase `phase_rad` for step size `step_size` (x m, y m, yaw rad) and filtered
/// normalised command `command`; `blend` in [0, 1] scales every primitive (0 = standing pose).
GaitPatternPose gait_pattern(const GaitParams& params, const LegGeometry& legs, double phase_rad,
                             const Eigen::Vector3d& step_size, const Eigen::Vector3d& command, double blend);

}  // namespace agent
