#include "agent/motion/capture_step_planner.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace agent {
namespace {

double clamp_abs(double value, double limit) { return std::clamp(value, -limit, limit); }

// the moderate sagittal gain fades out over this much backward command
constexpr double kBackwardBlendCommand = 0.1;

}  // namespace

CaptureStepPlanner::CaptureStepPlanner(const CaptureStepParams& params) : params_(params) {
  if (!(params.lateral_apex_m < params.min_exchange_m && params.min_exchange_m <= params.max_exchange_m))
    throw config::Error("capture step: need lateral_apex_m < min_exchange_m <= max_exchange_m");
  if (params.min_step_frequency_hz > params.max_step_frequency_hz)
    throw config::Error("capture step: min_step_frequency_hz exceeds max_step_frequency_hz");
  if (params.min_foot_distance_m > params.max_foot_distance_m)
    throw config::Error("capture step: min_foot_distance_m exceeds max_foot_distance_m");
  if (!(params.moderate_command_norm < params.full_command_norm))
    throw config::Error("capture step: need moderate_command_norm < full_command_norm");
}

double CaptureStepPlanner::omega() const { return std::sqrt(params_.c_per_s2); }

double CaptureStepPlanner::exchange_location(const Eigen::Vector3d& command, Side support) const {
  // the outward step of lateral walking swings out further; the closing step does not
  const double swing_sign = -side_sign(support);
  const double g_y = std::clamp(command.y(), -1.0, 1.0);
  if (g_y * swing_sign > 0.0)
    return params_.min_exchange_m + std::abs(g_y) * (params_.max_exchange_m - params_.min_exchange_m);
  return params_.min_exchange_m;
}

double CaptureStepPlanner::nominal_step_time_s(const Eigen::Vector3d& command, Side support) const {
  const double c = params_.c_per_s2;
  const double alpha = params_.lateral_apex_m;
  // from the last exchange (the other foot's step) to the apex, then out to this step's exchange
  return lip::time_from_apex(alpha, exchange_location(command, other_side(support)), c) +
         lip::time_from_apex(alpha, exchange_location(command, support), c);
}

CaptureStepPlanner::CycleState CaptureStepPlanner::cycle_state(const Eigen::Vector3d& command, Side support,
                                                               double step_progress) const {
  const double w = omega();
  const double alpha = params_.lateral_apex_m;
  const double tau_in = lip::time_from_apex(alpha, exchange_location(command, other_side(support)), params_.c_per_s2);
  const double t = std::clamp(step_progress, 0.0, 1.0) * nominal_step_time_s(command, support) - tau_in;
  const double u = std::clamp(command.x(), -1.0, 1.0) * params_.max_apex_velocity_mps;
  const double s = -side_sign(support);  // inward distance to y
  CycleState state;
  state.sagittal = {params_.sagittal_pivot_m + u / w * std::sinh(w * t), u * std::cosh(w * t)};
  state.lateral = {s * alpha * std::cosh(w * t), s * alpha * w * std::sinh(w * t)};
  return state;
}

StepPlan CaptureStepPlanner::nominal(const Eigen::Vector3d& command, Side support, double step_progress) const {
  const double w = omega();
  const double c = params_.c_per_s2;
  const double sel = exchange_location(command, support);
  const double tau_out = lip::time_from_apex(params_.lateral_apex_m, sel, c);
  const double u = std::clamp(command.x(), -1.0, 1.0) * params_.max_apex_velocity_mps;
  const double t_step = nominal_step_time_s(command, support);
  const double progress = std::clamp(step_progress, 0.0, 1.0);
  const bool swing_left = support == Side::right;
  const double g_z = std::clamp(command.z(), -1.0, 1.0);

  StepPlan plan;
  plan.closed_loop = false;
  plan.remaining_time_s = (1.0 - progress) * t_step;
  plan.step_frequency_hz = 1.0 / t_step;
  plan.foot_step.x() = std::clamp(2.0 * u / w * std::sinh(w * tau_out), params_.min_step_x_m, params_.max_step_x_m);
  plan.foot_step.y() = -side_sign(support) * 2.0 * sel;
  plan.foot_step.z() = (g_z > 0.0) == swing_left ? g_z * params_.max_step_angle_rad : 0.0;
  const CycleState end = cycle_state(command, support, 1.0);
  plan.end_com_m = Eigen::Vector2d(end.sagittal.x_m, end.lateral.x_m);
  plan.end_com_velocity_mps = Eigen::Vector2d(end.sagittal.v_mps, end.lateral.v_mps);
  return plan;
}

void CaptureStepPlanner::reset() {
  have_model_ = false;
  last_plan_ = StepPlan{};
}

StepPlan CaptureStepPlanner::plan(const BalanceState& balance, Side support, double step_progress,
                                  const Eigen::Vector3d& command, double dt_s) {
  if (!params_.enabled || !balance.valid) {
    reset();
    return nominal(command, support, step_progress);
  }
  const double c = params_.c_per_s2;
  const double w = omega();
  const double alpha = params_.lateral_apex_m;
  const double s = -side_sign(support);
  const double progress = std::clamp(step_progress, 0.0, 1.0);

  // the measurement, in planner coordinates, forwarded over its age with the pivots of the plan;
  // an estimate that still refers to the other foot is not used
  const bool measured = balance.support == support;
  lip::State x_meas{balance.com_m.x() - params_.sagittal_pivot_m, balance.com_velocity_mps.x()};
  lip::State eta_meas{s * balance.com_m.y(), s * balance.com_velocity_mps.y()};
  x_meas = lip::forward(x_meas, last_plan_.zmp_m.x(), c, params_.latency_s);
  eta_meas = lip::forward(eta_meas, s * last_plan_.zmp_m.y(), c, params_.latency_s);

  if (!have_model_) {
    if (!measured) return nominal(command, support, step_progress);
    model_x_ = x_meas;
    model_eta_ = eta_meas;
  } else {
    if (support != model_support_) {
      // support exchange within this tick: forward on the old foot up to it, move the model to
      // the foot that was planned, and forward the rest on the new one
      const double s_old = -side_sign(model_support_);
      const double after_s = std::clamp(progress / std::max(last_plan_.step_frequency_hz, 1e-3), 0.0, dt_s);
      model_x_ = lip::forward(model_x_, last_plan_.zmp_m.x(), c, dt_s - after_s);
      model_eta_ = lip::forward(model_eta_, s_old * last_plan_.zmp_m.y(), c, dt_s - after_s);
      model_x_.x_m -= last_plan_.foot_step.x();
      model_eta_ = {std::abs(last_plan_.foot_step.y()) - model_eta_.x_m, -model_eta_.v_mps};
      model_x_ = lip::forward(model_x_, 0.0, c, after_s);
      model_eta_ = lip::forward(model_eta_, 0.0, c, after_s);
    } else {
      model_x_ = lip::forward(model_x_, last_plan_.zmp_m.x(), c, dt_s);
      model_eta_ = lip::forward(model_eta_, s * last_plan_.zmp_m.y(), c, dt_s);
    }
    if (measured) {
      const double fade = std::sin(std::numbers::pi * progress);
      const double k = params_.measurement_time_constant_s > 0.0
                           ? 1.0 - std::exp(-dt_s * fade / params_.measurement_time_constant_s)
                           : (fade > 0.0 ? 1.0 : 0.0);
      model_x_.x_m += k * (x_meas.x_m - model_x_.x_m);
      model_x_.v_mps += k * (x_meas.v_mps - model_x_.v_mps);
      model_eta_.x_m += k * (eta_meas.x_m - model_eta_.x_m);
      model_eta_.v_mps += k * (eta_meas.v_mps - model_eta_.v_mps);
    }
  }
  have_model_ = true;
  model_support_ = support;

  // 1. exchange location and the nominal time left in this step
  const double sel = exchange_location(command, support);
  const double tau_out = lip::time_from_apex(alpha, sel, c);
  const double nominal_left_s = std::max((1.0 - progress) * nominal_step_time_s(command, support), 1e-3);

  // 2. lateral pivot that reaches the exchange location on time, and the time it then takes
  const double z_eta = clamp_abs(lip::zmp_to_reach(model_eta_, sel, nominal_left_s, c), params_.zmp_limit_y_m);
  double t_left = nominal_left_s;
  // the exchange happens on the way out; a closing step starts beyond SEL on its way in
  if (const auto t = lip::time_to_reach(model_eta_, sel, z_eta, c, +1)) {
    t_left = *t;
  } else if (model_eta_.x_m >= sel && model_eta_.v_mps > 0.0) {
    t_left = 0.0;  // already past the exchange location: step now
  }
  const double phase_left = 1.0 - progress;
  const double nominal_frequency = 1.0 / nominal_step_time_s(command, support);
  double frequency = t_left > 0.0 ? phase_left / t_left : params_.max_step_frequency_hz;
  frequency = nominal_frequency + params_.timing_gain * (frequency - nominal_frequency);
  frequency = std::clamp(frequency, params_.min_step_frequency_hz, params_.max_step_frequency_hz);
  t_left = phase_left / frequency;

  // 3. sagittal pivot towards the nominal state at touchdown; both axes forwarded to it
  const double u = std::clamp(command.x(), -1.0, 1.0) * params_.max_apex_velocity_mps;
  const double x_nominal = u / w * std::sinh(w * tau_out);
  const double z_x = clamp_abs(lip::zmp_to_reach(model_x_, x_nominal, std::max(t_left, 1e-3), c), params_.zmp_limit_x_m);
  const lip::State x_end = lip::forward(model_x_, z_x, c, t_left);
  const lip::State eta_end = lip::forward(model_eta_, z_eta, c, t_left);

  // 4. placement: the next lateral apex again at alpha, the next sagittal pass over the pivot
  // at the next mid-stance
  const double distance = std::clamp(eta_end.x_m + std::sqrt(alpha * alpha + eta_end.v_mps * eta_end.v_mps / c),
                                     params_.min_foot_distance_m, params_.max_foot_distance_m);
  const double tau_next = lip::time_from_apex(alpha, std::max(distance - eta_end.x_m, alpha), c);
  const double step_x =
      std::clamp(x_end.x_m + x_end.v_mps * std::tanh(w * tau_next) / w, params_.min_step_x_m, params_.max_step_x_m);
  const bool swing_left = support == Side::right;
  const double g_z = std::clamp(command.z(), -1.0, 1.0);

  const StepPlan open_loop = nominal(command, support, step_progress);
  // a robot on its heels or toes gets the whole sagittal correction
  double k_x = sagittal_gain(command);
  if (params_.heel_pitch_rad > 0.0) {
    const double beyond = std::clamp(std::abs(balance.trunk_pitch_rad) / params_.heel_pitch_rad - 1.0, 0.0, 1.0);
    k_x += beyond * (1.0 - k_x);
  }
  const double k_y = params_.lateral_placement_gain;
  StepPlan plan;
  plan.closed_loop = true;
  plan.remaining_time_s = t_left;
  plan.step_frequency_hz = frequency;
  plan.foot_step = Eigen::Vector3d(open_loop.foot_step.x() + k_x * (step_x - open_loop.foot_step.x()),
                                   open_loop.foot_step.y() + k_y * (-side_sign(support) * distance - open_loop.foot_step.y()),
                                   (g_z > 0.0) == swing_left ? g_z * params_.max_step_angle_rad : 0.0);
  plan.zmp_m = Eigen::Vector2d(z_x, s * z_eta);
  plan.end_com_m = Eigen::Vector2d(x_end.x_m + params_.sagittal_pivot_m, s * eta_end.x_m);
  plan.end_com_velocity_mps = Eigen::Vector2d(x_end.v_mps, s * eta_end.v_mps);
  last_plan_ = plan;
  return plan;
}

double CaptureStepPlanner::sagittal_gain(const Eigen::Vector3d& command) const {
  const double full = params_.sagittal_placement_gain;
  const double norm = command.cwiseMax(-1.0).cwiseMin(1.0).norm();
  const double moderate = std::clamp((params_.full_command_norm - norm) /
                                         (params_.full_command_norm - params_.moderate_command_norm), 0.0, 1.0) *
                          std::clamp(1.0 + command.x() / kBackwardBlendCommand, 0.0, 1.0);
  return full + moderate * (params_.moderate_sagittal_gain - full);
}

std::optional<double> CaptureStepPlanner::latest_exchange_time_s(const Eigen::Vector3d& command, Side support,
                                                                 double beyond_m) const {
  if (!have_model_ || model_support_ != support) return std::nullopt;
  const double sel = exchange_location(command, support) + beyond_m;
  if (model_eta_.x_m >= sel && model_eta_.v_mps > 0.0) return 0.0;
  return lip::time_to_reach(model_eta_, sel, params_.zmp_limit_y_m, params_.c_per_s2, +1);
}

Eigen::Vector3d CaptureStepPlanner::speed_mps(const Eigen::Vector3d& command) const {
  const Eigen::Vector3d g = command.cwiseMax(-1.0).cwiseMin(1.0);
  const double w = omega();
  const double c = params_.c_per_s2;
  const double alpha = params_.lateral_apex_m;
  const double tau_delta = lip::time_from_apex(alpha, params_.min_exchange_m, c);
  const double sel = params_.min_exchange_m + std::abs(g.y()) * (params_.max_exchange_m - params_.min_exchange_m);
  const double tau_sel = lip::time_from_apex(alpha, sel, c);
  Eigen::Vector3d v;
  v.x() = g.x() * params_.max_apex_velocity_mps * std::sinh(w * tau_delta) / (w * tau_delta);
  // per two steps each foot moves 2 (SEL - delta); the two steps take 2 (tau_delta + tau_sel)
  v.y() = std::copysign(sel - params_.min_exchange_m, g.y()) / (tau_delta + tau_sel);
  v.z() = g.z() * params_.max_step_angle_rad / (4.0 * tau_delta);
  v.x() *= g.x() >= 0.0 ? params_.forward_efficiency : params_.backward_efficiency;
  v.y() *= params_.lateral_efficiency;
  v.z() *= params_.turn_efficiency;
  return v;
}

Eigen::Vector3d CaptureStepPlanner::normalised_command(const Eigen::Vector3d& velocity) const {
  const Eigen::Vector3d unit = speed_mps(Eigen::Vector3d::Ones());
  const double unit_backward = -speed_mps(Eigen::Vector3d(-1.0, 0.0, 0.0)).x();
  Eigen::Vector3d g;
  const double unit_x = velocity.x() >= 0.0 ? unit.x() : unit_backward;
  g.x() = unit_x > 0.0 ? std::clamp(velocity.x() / unit_x, -1.0, 1.0) : 0.0;
  g.z() = unit.z() > 0.0 ? std::clamp(velocity.z() / unit.z(), -1.0, 1.0) : 0.0;
  // lateral speed grows monotonically but not linearly with |g_y|: bisection
  const double target = std::abs(velocity.y());
  double lo = 0.0, hi = 1.0;
  if (target >= unit.y()) {
    lo = 1.0;
  } else {
    for (int i = 0; i < 50; ++i) {
      const double mid = 0.5 * (lo + hi);
      (speed_mps(Eigen::Vector3d(0.0, mid, 0.0)).y() < target ? lo : hi) = mid;
    }
  }
  g.y() = std::copysign(lo, velocity.y());
  return g;
}

}  // namespace agent
