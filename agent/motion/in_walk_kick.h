// Phase-based in-walk kick (seed paper §4.3, facts §8): swing trajectories built from a quartic
// Bezier curve in a kick frame (x along the kick direction, origin at the kicking foot's centre)
// and rotated into the robot frame, so that forward, diagonal and side kicks come from the same
// formulas. The trajectories are offsets added to the kicking foot during its swing step.
//
// Reads: KickRequest (direction, strength, ball position). Provides: KickPlan and foot offsets
// (used by Gait).
//
// The kick phase phi runs from 0 to 1 over the kicking leg's step; every swing starts and ends at
// 0, so the kick joins the walk continuously.
#pragma once

#include "agent/representations/motion.h"
#include "agent/representations/side.h"
#include "robots/config/config.h"

#include <Eigen/Core>

#include <optional>

namespace agent {

namespace kick {

/// Quartic Bezier g(phi, y0, yf, c) = y0 + (yf - y0)(6(1-phi)^2 phi^2 c + 4(1-phi) phi^3 + phi^4):
/// from y0 (phi = 0) to yf (phi = 1) with zero slope at both ends; c shapes the curvature.
double bezier(double phi, double y0, double yf, double c);
/// Swing s(phi, alpha, phi_p, c): rises from 0 to alpha at phi_p, returns to 0 at phi = 1.
double swing(double phi, double alpha, double peak_phase, double c);

}  // namespace kick

struct InWalkKickParams {
  /// alpha_opt: the forward swing (m) at strength 1, and at strength 0.
  double optimal_swing_m = 0.25;
  double min_swing_m = 0.05;
  /// The kicking sole plate (m) and the ball radius: a push leaves along the contact normal, so a
  /// ball goes straight ahead off the toe face, sideways off the side face, and in between only
  /// off a corner, with the ball centre along the kick direction from it.
  double foot_length_m = 0.22;
  double foot_width_m = 0.13;
  double ball_radius_m = 0.1125;
  /// Directions within this of a face normal (rad) are kicked with that face, whose width forgives
  /// a lateral error; the others with a corner.
  double face_tolerance_rad = 0.15;
  /// How far the ball lies beyond the contact at its optimal place (m), for front and side kicks
  /// (an ellipse in between, as in the paper's figure): the swing there meets it at speed.
  double front_lead_m = 0.08;
  double side_lead_m = 0.06;
  /// Back swing (m) that every kick adds before its forward swing, at strength 1: pulling the foot
  /// back and up flexes the knee, whose extension then whips the foot through the ball.
  double backswing_m = 0.0;
  /// Gain of the ball offset in alpha_fw = alpha_x + gain (alpha_opt - alpha_x) (paper: 0.8).
  double ball_gain = 0.8;
  /// Peak phases and curvatures of the forward, backward and adjust swings.
  double forward_peak_phase = 0.65;
  double backward_peak_phase = 0.3;
  double adjust_peak_phase = 0.45;
  double forward_curvature = 0.0;
  double backward_curvature = 0.5;
  double adjust_curvature = 0.5;
  /// Feasible directions relative to the foot's forward axis (rad): outward (away from the
  /// other leg) and inward, where the other leg is in the way.
  double max_outward_rad = 1.5708;
  double max_inward_rad = 0.35;
  /// Extra lift of the kicking foot (m) and where it peaks: the sole plate's front edge meets the
  /// ball near its centre height, so the push is horizontal instead of wedging under the ball.
  double lift_m = 0.06;
  double lift_peak_phase = 0.5;
  double lift_curvature = 0.6;
  /// Bounds of the swings (m).
  double max_forward_swing_m = 0.35;
  double max_adjust_m = 0.06;
  /// Step frequency of the kicking step (Hz; 0 keeps the gait's): a slower step gives the swing
  /// time, so the leg's acceleration stays within the servos' torque. Kick scenario, 10 kicks in
  /// five directions with the 0.25 m swing: 1.9 Hz none fell, 1.7 Hz 3 fell (the longer single
  /// support lets the robot tip over the support foot's edge).
  double step_frequency_hz = 1.9;
  /// How far (m) the lateral CoM may swing out past the support-exchange location before the
  /// kicking step ends, quicker than step_frequency_hz where it must (the Capture Step model's
  /// lateral state, ZMP at its limit). Walking at 0.6 forward and 0.3 turning
  /// (matches/scenarios/kick_walking.yaml), a fixed 1.9 Hz step let 12 of 50 kicks fall: the sway
  /// is small there and the CoM drifted out over the long single support. 0.12 m: none fell there
  /// nor at 0.5 forward with +-0.5 turning, and on the spot the forward kick went 0.78 m instead of
  /// 0.90 m (0.08 m: 0.60 m; 0.16 m: 7 of 100 walking kicks fell).
  double exchange_margin_m = 0.12;
  /// Step progress (0..1) at which the kick swings are back at zero: the swing runs from the lift-off
  /// to here, and the rest of the step lets the lagging servos bring the foot back before touch-down.
  double end_progress = 0.72;
  /// A kick starts only while the walking command's forward part (normalised) is at least this:
  /// swinging a leg forward while the body walks backward tips it over backwards.
  double min_forward_command = 0.0;

  template <class V>
  void visit(V& v) {
    v("optimal_swing_m", optimal_swing_m, config::Range{0.0, 0.5});
    v("min_swing_m", min_swing_m, config::Range{0.0, 0.5});
    v("foot_length_m", foot_length_m, config::Range{0.01, 1.0});
    v("foot_width_m", foot_width_m, config::Range{0.01, 1.0});
    v("ball_radius_m", ball_radius_m, config::Range{0.01, 0.5});
    v("face_tolerance_rad", face_tolerance_rad, config::Range{0.0, 0.78});
    v("front_lead_m", front_lead_m, config::Range{0.0, 0.5});
    v("side_lead_m", side_lead_m, config::Range{0.0, 0.5});
    v("backswing_m", backswing_m, config::Range{0.0, 0.3});
    v("ball_gain", ball_gain, config::Range{0.0, 1.0});
    v("forward_peak_phase", forward_peak_phase, config::Range{0.05, 0.95});
    v("backward_peak_phase", backward_peak_phase, config::Range{0.05, 0.95});
    v("adjust_peak_phase", adjust_peak_phase, config::Range{0.05, 0.95});
    v("forward_curvature", forward_curvature, config::Range{0.0, 1.0});
    v("backward_curvature", backward_curvature, config::Range{0.0, 1.0});
    v("adjust_curvature", adjust_curvature, config::Range{0.0, 1.0});
    v("max_outward_rad", max_outward_rad, config::Range{0.0, 3.15});
    v("max_inward_rad", max_inward_rad, config::Range{0.0, 3.15});
    v("lift_m", lift_m, config::Range{0.0, 0.2});
    v("lift_peak_phase", lift_peak_phase, config::Range{0.05, 0.95});
    v("lift_curvature", lift_curvature, config::Range{0.0, 1.0});
    v("max_forward_swing_m", max_forward_swing_m, config::Range{0.0, 1.0});
    v("max_adjust_m", max_adjust_m, config::Range{0.0, 0.5});
    v("exchange_margin_m", exchange_margin_m, config::Range{0.0, 1.0});
    v("step_frequency_hz", step_frequency_hz, config::Range{0.0, 5.0});
    v("end_progress", end_progress, config::Range{0.1, 1.0});
    v("min_forward_command", min_forward_command, config::Range{-1.0, 1.0});
  }
};

/// One planned kick: amplitudes of the swings in the kick frame.
struct KickPlan {
  Side foot = Side::right;
  double direction_rad = 0.0;  ///< robot frame
  double alpha_opt_m = 0.0;
  double alpha_x_m = 0.0;      ///< the forward swing that would put the foot where the ball is
  double alpha_fw_m = 0.0;
  double alpha_bw_m = 0.0;
  double alpha_y_m = 0.0;      ///< lateral adjustment towards the ball
  double predicted_strength = 0.0;  ///< foot speed at contact relative to a ball at the optimal place, 0..1
};

class InWalkKick {
 public:
  explicit InWalkKick(const InWalkKickParams& params = {});

  /// Whether `foot` can kick towards `direction_rad` (robot frame).
  bool feasible(Side foot, double direction_rad) const;
  /// The ball centre relative to the kicking foot's centre (robot axes, m) when the foot pushes it
  /// towards `direction_rad`: off the face or corner whose contact normal is that direction.
  Eigen::Vector2d contact_ball_position(double direction_rad) const;
  /// The optimal ball position relative to the kicking foot's centre for a direction (robot
  /// axes, m): the contact position plus the lead along the direction.
  Eigen::Vector2d optimal_ball_position(double direction_rad) const;
  /// The foot for a request: the requested one, or for `automatic` the feasible one whose
  /// optimal ball position is nearer to the ball. Empty if no foot can kick that way.
  std::optional<Side> choose_foot(const KickRequest& request, const Eigen::Vector2d& left_foot_m,
                                  const Eigen::Vector2d& right_foot_m) const;
  /// Plans a kick for a ball at `ball_from_foot_m` (robot axes, relative to the foot centre).
  /// Empty if the direction is not feasible for the foot.
  std::optional<KickPlan> plan(Side foot, double direction_rad, double strength,
                               const Eigen::Vector2d& ball_from_foot_m) const;

  /// (s_kick, s_adj) in the kick frame at kick phase phi (m).
  Eigen::Vector2d kick_frame_swing(const KickPlan& plan, double phi) const;
  /// The foot offset in the robot frame at kick phase phi (m).
  Eigen::Vector2d offset(const KickPlan& plan, double phi) const;
  /// The extra lift of the kicking foot at kick phase phi (m).
  double lift(double phi) const;

  const InWalkKickParams& params() const { return params_; }

 private:
  // direction relative to the foot's forward axis, positive outward
  double outward_angle(Side foot, double direction_rad) const;
  // how far the optimal ball place lies beyond the contact along the direction (m)
  double lead_m(double direction_rad) const;
  double predicted_strength(const KickPlan& plan, double contact_swing_m) const;

  InWalkKickParams params_;
};

}  // namespace agent
