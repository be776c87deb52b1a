#include "agent/motion/gait.h"

#include "agent/motion/leg_kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace agent {
namespace {

constexpr double kPi = std::numbers::pi;

Side support_at(double phase_rad) { return phase_rad < kPi ? Side::right : Side::left; }
double progress_at(double phase_rad) { return std::fmod(phase_rad, kPi) / kPi; }

Eigen::Vector3d rate_limit(const Eigen::Vector3d& current, const Eigen::Vector3d& target, const Eigen::Vector3d& rate,
                           double dt_s) {
  const Eigen::Vector3d step = rate * dt_s;
  return current + (target - current).cwiseMax(-step).cwiseMin(step);
}

}  // namespace

Gait::Gait(const GaitParams& gait, const CaptureStepParams& capture_step, const InWalkKickParams& kick,
           const LegGeometry& legs, const JointLayout& layout)
    : params_(gait), legs_(legs), layout_(layout), planner_(capture_step), kick_(kick) {}

std::vector<double> Gait::standing_pose_rad() const {
  robots::JointRequest request;
  write_joints(gait_pattern(params_, legs_, 0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0), &request);
  return request.position_rad;
}

void Gait::update_mode(const GaitCommand& command, double dt_s) {
  using Mode = GaitState::Mode;
  const double blend_rate = dt_s / params_.blend_time_s;
  switch (mode_) {
    case Mode::standing:
      if (command.walk) {
        mode_ = Mode::starting;
        phase_rad_ = 0.0;
        planner_.reset();
      }
      break;
    case Mode::starting:
      if (!command.walk) {
        mode_ = Mode::stopping;
        break;
      }
      blend_ = std::min(1.0, blend_ + blend_rate);
      if (blend_ >= 1.0) mode_ = Mode::walking;
      break;
    case Mode::walking:
      if (!command.walk && command_.cwiseAbs().maxCoeff() < params_.stop_command_threshold) mode_ = Mode::stopping;
      break;
    case Mode::stopping:
      if (command.walk) {
        mode_ = Mode::starting;
        break;
      }
      blend_ = std::max(0.0, blend_ - blend_rate);
      if (blend_ <= 0.0) {
        mode_ = Mode::standing;
        phase_rad_ = 0.0;
        command_.setZero();
        step_size_.setZero();
        pending_kick_.reset();
        active_kick_.reset();
        planner_.reset();
      }
      break;
  }
}

Eigen::Vector3d Gait::step_size_for(const StepPlan& plan, Side support) const {
  const CaptureStepParams& cs = planner_.params();
  const double swing_sign = -side_sign(support);
  Eigen::Vector3d size;
  size.x() = plan.foot_step.x();
  // lateral: beyond the nominal foot distance the swing foot steps out by twice the trunk's
  // lateral step; a closing step ends at the nominal distance for any step of the closing sign
  const double extra = 0.5 * (std::abs(plan.foot_step.y()) - 2.0 * cs.min_exchange_m);
  const double command_y = command_.y() * (cs.max_exchange_m - cs.min_exchange_m);
  const bool opening_y = command_y * swing_sign > 0.0;
  size.y() = (opening_y || extra > 1e-6) ? swing_sign * std::max(extra, 0.0) : command_y;
  // yaw: an opening turn step turns the feet twice the trunk's yaw step apart
  size.z() = plan.foot_step.z() != 0.0 ? 0.5 * plan.foot_step.z() : 0.5 * command_.z() * cs.max_step_angle_rad;
  return size;
}

Eigen::Vector2d Gait::neutral_foot_m(Side foot) const {
  return {legs_.sole_forward_m, side_sign(foot) * legs_.hip_yaw_y_m};
}

void Gait::handle_kick_request(const KickRequest& kick) {
  if (kick.sequence == last_kick_sequence_) return;
  last_kick_sequence_ = kick.sequence;
  last_kick_rejected_ = true;
  if (mode_ != GaitState::Mode::walking) return;
  const auto foot = kick_.choose_foot(kick, neutral_foot_m(Side::left), neutral_foot_m(Side::right));
  if (!foot) return;
  pending_kick_ = PendingKick{kick, *foot};
  last_kick_rejected_ = false;
}

void Gait::update(const GaitCommand& command, const KickRequest& kick, const BalanceState& balance,
                  robots::TimeUs dt_us, robots::JointRequest* request, GaitState* state) {
  using Mode = GaitState::Mode;
  const double dt = robots::to_seconds(dt_us);
  update_mode(command, dt);
  handle_kick_request(kick);

  if (mode_ == Mode::standing) {
    frequency_hz_ = 0.0;
    plan_ = StepPlan{};
    write_joints(gait_pattern(params_, legs_, 0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), 0.0), request);
    publish(state);
    return;
  }

  const Eigen::Vector3d target = command.walk ? limited_command(params_, command.velocity) : Eigen::Vector3d::Zero();
  command_ = rate_limit(command_, target, params_.command_acceleration_per_s, dt);

  const Side support = support_at(phase_rad_);
  const double progress = progress_at(phase_rad_);
  const bool closed_loop = mode_ == Mode::walking && planner_.params().enabled && balance.valid;
  if (closed_loop) {
    plan_ = planner_.plan(balance, support, progress, command_, dt);
    frequency_hz_ = plan_.step_frequency_hz;
  } else {
    plan_ = planner_.nominal(command_, support, progress);
    frequency_hz_ = params_.step_frequency_hz;
  }
  step_size_ = rate_limit(step_size_, step_size_for(plan_, support), params_.step_size_rate, dt);
  if (active_kick_ && kick_.params().step_frequency_hz > 0.0) {
    // the kick's slow step, unless the lateral CoM would swing out past the exchange location
    // before it ends (a small sway when walking fast and turning): then the step ends when it
    // gets there, or the next step cannot catch it
    frequency_hz_ = kick_.params().step_frequency_hz;
    if (closed_loop)
      if (const auto t_s = planner_.latest_exchange_time_s(command_, support, kick_.params().exchange_margin_m))
        frequency_hz_ = std::clamp((1.0 - progress) / std::max(*t_s, 1e-3), frequency_hz_,
                                   std::max(frequency_hz_, planner_.params().max_step_frequency_hz));
  }

  // advance the phase; a new step may start a pending kick or end the active one
  const double next_phase = phase_rad_ + kPi * frequency_hz_ * dt;
  const bool new_step = std::floor(next_phase / kPi) != std::floor(phase_rad_ / kPi);
  phase_rad_ = std::fmod(next_phase, 2.0 * kPi);
  if (new_step) {
    ++step_count_;
    active_kick_.reset();
    const Side swing = other_side(support_at(phase_rad_));
    if (pending_kick_ && pending_kick_->foot == swing && mode_ == Mode::walking) {
      if (command_.x() >= kick_.params().min_forward_command) {
        const KickRequest& r = pending_kick_->request;
        active_kick_ = kick_.plan(swing, r.direction_rad, r.strength, r.ball_m - neutral_foot_m(swing));
      } else {
        last_kick_rejected_ = true;
      }
      pending_kick_.reset();
    }
  }

  GaitPatternPose pose = gait_pattern(params_, legs_, phase_rad_, step_size_, command_, blend_);
  if (closed_loop && params_.tilt_compensation_gain > 0.0) {
    const double pitch = balance.trunk_pitch_rad;
    const double excess = std::copysign(std::max(std::abs(pitch) - params_.tilt_compensation_deadband_rad, 0.0), pitch);
    for (AbstractLegPose& leg : pose.leg) leg.leg_angle_rad.y() -= params_.tilt_compensation_gain * excess;
  }
  write_joints(pose, request);
  if (active_kick_) {
    // the kick offset is Cartesian: forward kinematics of the CPG leg, offset, inverse kinematics
    const Side foot = active_kick_->foot;
    // the kick phase runs over the single support only (a foot still on the ground would drag) and
    // ends before the touch-down, so that the lagging foot is back under the hip when it lands
    const double start = params_.double_support_fraction;
    const double end = std::max(start + 0.05, kick_.params().end_progress);
    const double kick_phase = std::clamp((progress_at(phase_rad_) - start) / (end - start), 0.0, 1.0);
    const Eigen::Vector2d offset = kick_.offset(*active_kick_, kick_phase);
    Eigen::Isometry3d X_TrunkSole = leg_forward_kinematics(legs_, foot, abstract_to_joints(pose.leg[static_cast<int>(foot)]));
    X_TrunkSole.translation().head<2>() += offset;
    X_TrunkSole.translation().z() += kick_.lift(kick_phase);
    const LegJoints q = clamp_to_limits(legs_, foot, leg_inverse_kinematics(legs_, foot, X_TrunkSole).joints);
    const bool left = foot == Side::left;
    request->position_rad[layout_.index(left ? JointId::l_hip_yaw : JointId::r_hip_yaw)] = q.hip_yaw_rad;
    request->position_rad[layout_.index(left ? JointId::l_hip_roll : JointId::r_hip_roll)] = q.hip_roll_rad;
    request->position_rad[layout_.index(left ? JointId::l_hip_pitch : JointId::r_hip_pitch)] = q.hip_pitch_rad;
    request->position_rad[layout_.index(left ? JointId::l_knee_pitch : JointId::r_knee_pitch)] = q.knee_pitch_rad;
    request->position_rad[layout_.index(left ? JointId::l_ankle_roll : JointId::r_ankle_roll)] = q.ankle_roll_rad;
  }
  publish(state);
}

void Gait::write_joints(const GaitPatternPose& pose, robots::JointRequest* request) const {
  request->position_rad.assign(layout_.size(), 0.0);
  request->stiffness.assign(layout_.size(), params_.stiffness);
  auto set = [&](JointId id, double value) { request->position_rad[layout_.index(id)] = value; };
  for (Side side : {Side::left, Side::right}) {
    const int i = static_cast<int>(side);
    const bool left = side == Side::left;
    const LegJoints q = clamp_to_limits(legs_, side, abstract_to_joints(pose.leg[i]));
    set(left ? JointId::l_hip_yaw : JointId::r_hip_yaw, q.hip_yaw_rad);
    set(left ? JointId::l_hip_roll : JointId::r_hip_roll, q.hip_roll_rad);
    set(left ? JointId::l_hip_pitch : JointId::r_hip_pitch, q.hip_pitch_rad);
    set(left ? JointId::l_knee_pitch : JointId::r_knee_pitch, q.knee_pitch_rad);
    set(left ? JointId::l_ankle_roll : JointId::r_ankle_roll, q.ankle_roll_rad);
    for (JointId id : left ? std::array{JointId::l_hip_yaw, JointId::l_hip_roll, JointId::l_hip_pitch, JointId::l_knee_pitch,
                                        JointId::l_ankle_roll}
                           : std::array{JointId::r_hip_yaw, JointId::r_hip_roll, JointId::r_hip_pitch, JointId::r_knee_pitch,
                                        JointId::r_ankle_roll})
      request->stiffness[layout_.index(id)] = pose.leg_stiffness[i];
    set(left ? JointId::l_shoulder_pitch : JointId::r_shoulder_pitch, pose.shoulder_pitch_rad[i]);
    set(left ? JointId::l_shoulder_roll : JointId::r_shoulder_roll, pose.shoulder_roll_rad[i]);
    set(left ? JointId::l_elbow_pitch : JointId::r_elbow_pitch, pose.elbow_pitch_rad[i]);
  }
  set(JointId::neck_yaw, params_.halt_neck_yaw_rad);
  set(JointId::head_pitch, params_.halt_head_pitch_rad);
}

void Gait::publish(GaitState* state) const {
  state->mode = mode_;
  state->phase_rad = phase_rad_;
  state->step_progress = progress_at(phase_rad_);
  state->support = support_at(phase_rad_);
  state->step_count = step_count_;
  state->step_frequency_hz = frequency_hz_;
  state->filtered_command = command_;
  state->step_size = step_size_;
  state->plan = plan_;
  const double share = left_load_share(phase_rad_, params_.double_support_fraction * kPi);
  state->left_load_share = 0.5 + blend_ * (share - 0.5);
  state->kicking = active_kick_.has_value();
  state->last_kick_sequence = last_kick_sequence_;
  state->last_kick_rejected = last_kick_rejected_;
}

}  // namespace agent
