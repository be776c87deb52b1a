#include "agent/motion/gait_pattern.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace agent {
namespace {

constexpr double kPi = std::numbers::pi;

double wrap(double phase_rad) {
  double p = std::fmod(phase_rad, 2.0 * kPi);
  return p < 0.0 ? p + 2.0 * kPi : p;
}

}  // namespace

double swing_profile(double leg_phase_rad, double d) {
  const double p = wrap(leg_phase_rad);
  if (p >= d && p < kPi) return -std::cos(kPi * (p - d) / (kPi - d));
  const double since_landing = wrap(p - kPi);
  return 1.0 - 2.0 * since_landing / (kPi + d);
}

double lift_profile(double leg_phase_rad, double d) {
  const double p = wrap(leg_phase_rad);
  if (p >= d && p < kPi) return std::sin(kPi * (p - d) / (kPi - d));
  return 0.0;
}

double left_load_share(double phase_rad, double d) {
  const double p = wrap(phase_rad);
  // the right foot lands at 0 and the left at pi; each takes the weight over the double support
  const double in_step = p < kPi ? p : p - kPi;
  const double to_new = in_step < d ? 0.5 * (1.0 - std::cos(kPi * in_step / d)) : 1.0;
  return p < kPi ? 1.0 - to_new : to_new;
}

Eigen::Vector3d limited_command(const GaitParams& params, const Eigen::Vector3d& velocity) {
  Eigen::Vector3d g = velocity.cwiseMax(-1.0).cwiseMin(1.0);
  if (g.norm() > params.max_command_norm) g *= params.max_command_norm / g.norm();
  const double sum = std::abs(g.x()) + std::abs(g.y()) + params.command_sum_turn_weight * std::abs(g.z());
  if (sum > params.max_command_sum) g *= params.max_command_sum / sum;
  return g;
}

GaitPatternPose gait_pattern(const GaitParams& params, const LegGeometry& legs, double phase_rad,
                             const Eigen::Vector3d& step_size, const Eigen::Vector3d& command, double blend) {
  const double d = params.double_support_fraction * kPi;
  const double b = std::clamp(blend, 0.0, 1.0);
  const double halt_length = leg_length_m(legs, params.halt_extension);
  // lever arms of leg pitch (hip to ankle pitch) and leg roll (hip roll to ankle roll)
  const double pitch_lever = halt_length;
  const double roll_lever = halt_length + legs.hip_roll_to_pitch_m + legs.ankle_pitch_to_roll_m;
  // the feet lift only once the lateral swing has built up
  const double delay = params.lift_blend_delay;
  const double b_lift = delay < 1.0 ? std::clamp((b - delay) / (1.0 - delay), 0.0, 1.0) : 0.0;
  // the lateral swing crosses the middle between the feet in the middle of the double support,
  // so that it is symmetric about the single support
  const double lateral = std::sin(wrap(phase_rad - 0.5 * d));
  const double hip_swing = b * params.hip_swing_rad * lateral;
  const double lean_profile = std::copysign(std::pow(std::abs(lateral), 1.0 / params.support_lean_flatness), lateral);
  const double lean = b * params.support_lean_rad * lean_profile;

  GaitPatternPose pose;
  for (Side side : {Side::left, Side::right}) {
    const int i = static_cast<int>(side);
    const double s = side_sign(side);
    const double leg_phase = side == Side::left ? phase_rad : phase_rad + kPi;
    const double sigma = swing_profile(leg_phase, d);
    const double since_landing = wrap(leg_phase - kPi);
    const double support_bump = since_landing < kPi + d ? std::sin(kPi * since_landing / (kPi + d)) : 0.0;

    const double x = b * 0.5 * step_size.x() * sigma;
    const double y = b * 0.5 * (s * std::abs(step_size.y()) + step_size.y() * sigma);
    const double yaw = b * 0.5 * (s * std::abs(step_size.z()) + step_size.z() * sigma);
    const double lift = b_lift * params.step_height_m * lift_profile(leg_phase, d);
    pose.leg_stiffness[i] =
        params.stiffness + b_lift * (params.swing_stiffness - params.stiffness) * lift_profile(leg_phase, d);

    AbstractLegPose& leg = pose.leg[i];
    // the lean turns the trunk about the middle between the hips: with both feet down, the leg on
    // the lean side shortens and the other lengthens
    const double lean_length = s * legs.hip_yaw_y_m * std::sin(lean);
    leg.extension = extension_for_length(legs, halt_length - lift + lean_length);
    leg.leg_angle_rad.x() = s * params.halt_leg_angle_x_rad + std::asin(std::clamp(y / roll_lever, -1.0, 1.0)) +
                            hip_swing - lean + b * s * params.lateral_push_out_rad * std::abs(command.y()) * support_bump -
                            b * params.lean_lateral_rad * command.y();
    leg.leg_angle_rad.y() = params.halt_leg_angle_y_rad - std::asin(std::clamp(x / pitch_lever, -1.0, 1.0)) +
                            b * params.lean_forward_rad * command.x();
    leg.leg_angle_rad.z() = yaw;
    leg.foot_angle_rad = Eigen::Vector2d(s * params.halt_foot_angle_x_rad - lean, 0.0);

    // each arm swings with the opposite leg
    const double other_sigma = swing_profile(leg_phase + kPi, d);
    pose.shoulder_pitch_rad[i] =
        params.halt_shoulder_pitch_rad - b * params.arm_swing_rad_per_m * 0.5 * step_size.x() * other_sigma;
    pose.shoulder_roll_rad[i] = s * params.halt_shoulder_roll_rad - b * params.arm_roll_swing_rad * lean_profile;
    pose.elbow_pitch_rad[i] = params.halt_elbow_pitch_rad;
  }
  return pose;
}

}  // namespace agent
