// Every timing and rule constant of the referee, in one plain struct. Defaults are the HL
// AdultSize rules and the virtual-league constants (facts §4); entries marked "simulator
// choice" are ours where the rules leave the value to a human referee.
#pragma once

#include "robots/config/config.h"

#include <string>

namespace referee {

struct RefereeConfig {
  // ---- game flow
  double initial_duration_s = 2.0;       ///< INITIAL before each period's first READY (simulator choice)
  double ready_duration_s = 45.0;        ///< READY in simulation
  double set_duration_s = 5.0;           ///< PLAYING follows SET after this
  double half_duration_s = 600.0;        ///< 2 halves of 10 min; the clock runs in READY, SET and PLAYING
  double half_time_break_s = 10.0;       ///< FINISHED between periods (simulator choice)
  int first_kick_off_team = 0;           ///< team index taking the first kick-off; the second half alternates
  bool knock_out = false;                ///< a tie after regulation goes to extra time, then a shoot-out
  double extra_half_duration_s = 300.0;  ///< 2 halves of extra time of 5 min
  int shootout_kicks = 5;                ///< kicks per team before extended (sudden-death) kicks
  double shootout_trial_s = 60.0;        ///< time for one penalty shoot-out trial
  double shootout_set_s = 5.0;           ///< SET before each trial, while robots are placed (simulator choice)
  int shootout_extra_rounds_max = 10;    ///< sudden-death rounds after which the game ends drawn (simulator choice)
  double shootout_kicker_distance_m = 1.0;  ///< kicker placed this far behind the ball (simulator choice)
  double shootout_ball_rest_s = 2.0;     ///< a trial ends once the kicked ball has rested this long (simulator choice)
  double ball_rest_speed_mps = 0.05;     ///< below this the ball counts as resting (simulator choice)

  // ---- ball in play after a kick-off, dropped ball or set piece
  double ball_in_play_distance_m = 0.05;
  double ball_in_play_timeout_s = 10.0;

  // ---- game interruptions (free kicks, penalty kick, corner kick, goal kick, throw-in)
  double placement_s = 5.0;          ///< phase 0: ball placed, robots stand up / stand still
  double positioning_s = 15.0;       ///< phase 1: robots position
  double removal_s = 1.0;            ///< phase 2: stand still while illegally placed robots are removed (simulator choice)
  double ball_clearance_m = 1.0;     ///< robots closer than this to the placed ball are moved away
  double opponent_distance_m = 1.5;  ///< opponents closer than this to the ball at execution are removed
  /// Goal kick spot: "centre_line" = where the halfway line meets the touch line (facts §4),
  /// "goal_area" = the corner of the goal area on the side where the ball left.
  std::string goal_kick_spot = "centre_line";

  // ---- penalties and cards
  double penalty_duration_s = 30.0;  ///< removal penalty
  double reentry_spacing_m = 1.0;    ///< re-entry (and relocation) spots every this far
  double spot_clearance_m = 0.5;     ///< a spot is free when no robot's trunk is this close (simulator choice)
  int warnings_per_yellow_card = 3;  ///< every n-th foul warning is a yellow card (simulator choice)
  int yellow_cards_per_red_card = 2; ///< every n-th yellow card is a red card (simulator choice)

  // ---- incapable robots, ball holding
  double fallen_timeout_s = 20.0;
  /// A fallen robot is up again only once it stands: on its feet, the trunk this high and tilted
  /// less than this (AdultSize robots are 1-2 m tall; sitting or crouching is not standing).
  double standing_min_trunk_height_m = 0.45;
  double standing_max_tilt_rad = 0.5;
  double off_turf_timeout_s = 20.0;
  double ball_holding_distance_m = 0.75;  ///< vicinity: trunk to ball centre, horizontally
  double ball_holding_timeout_s = 5.0;

  // ---- physical contact (HL decision diagram, virtual-league constants)
  double pushing_contact_s = 1.0;            ///< contact longer than this ...
  double pushing_window_s = 2.0;             ///< ... within this window is pushing
  double pushing_ball_vicinity_m = 2.0;      ///< the offender is this close to the ball
  double pushing_distance_threshold_m = 0.1; ///< and this much farther from the ball than the victim
  double charging_speed_mps = 0.2;           ///< charging: faster than this
  double charging_direction_deg = 30.0;      ///< and moving within this angle of the target
  /// The speeds above are walking speeds: the trunk velocity averaged over this window, about
  /// one gait cycle, as a referee watches a robot walk rather than its trunk sway within a step
  /// (the sway alone reaches 0.2-0.35 m/s; 0: the instantaneous velocity).
  double charging_velocity_window_s = 1.0;
  double foul_ball_distance_m = 1.0;         ///< offender closer to the ball: free kick; farther: removal
  double foul_immunity_s = 2.0;              ///< after a foul, its robots are not called again for this long

  // ---- game stuck
  double stuck_timeout_s = 120.0;   ///< ball moved less than stuck_distance_m for this long: dropped ball
  double stuck_distance_m = 0.05;

  template <class V>
  void visit(V& v) {
    v("initial_duration_s", initial_duration_s, config::Range{0.0, 600.0});
    v("ready_duration_s", ready_duration_s, config::Range{1.0, 600.0});
    v("set_duration_s", set_duration_s, config::Range{0.0, 60.0});
    v("half_duration_s", half_duration_s, config::Range{10.0, 3600.0});
    v("half_time_break_s", half_time_break_s, config::Range{0.0, 3600.0});
    v("first_kick_off_team", first_kick_off_team, config::Range{0, 1});
    v("knock_out", knock_out);
    v("extra_half_duration_s", extra_half_duration_s, config::Range{10.0, 3600.0});
    v("shootout_kicks", shootout_kicks, config::Range{1, 16});
    v("shootout_trial_s", shootout_trial_s, config::Range{5.0, 600.0});
    v("shootout_set_s", shootout_set_s, config::Range{0.0, 60.0});
    v("shootout_extra_rounds_max", shootout_extra_rounds_max, config::Range{0, 100});
    v("shootout_kicker_distance_m", shootout_kicker_distance_m, config::Range{0.3, 3.0});
    v("shootout_ball_rest_s", shootout_ball_rest_s, config::Range{0.1, 60.0});
    v("ball_rest_speed_mps", ball_rest_speed_mps, config::Range{0.001, 1.0});
    v("ball_in_play_distance_m", ball_in_play_distance_m, config::Range{0.001, 1.0});
    v("ball_in_play_timeout_s", ball_in_play_timeout_s, config::Range{0.0, 120.0});
    v("placement_s", placement_s, config::Range{0.0, 60.0});
    v("positioning_s", positioning_s, config::Range{0.0, 120.0});
    v("removal_s", removal_s, config::Range{0.0, 60.0});
    v("ball_clearance_m", ball_clearance_m, config::Range{0.0, 5.0});
    v("opponent_distance_m", opponent_distance_m, config::Range{0.0, 5.0});
    v("goal_kick_spot", goal_kick_spot, config::Choices{{"centre_line", "goal_area"}});
    v("penalty_duration_s", penalty_duration_s, config::Range{1.0, 600.0});
    v("reentry_spacing_m", reentry_spacing_m, config::Range{0.2, 5.0});
    v("spot_clearance_m", spot_clearance_m, config::Range{0.0, 3.0});
    v("warnings_per_yellow_card", warnings_per_yellow_card, config::Range{1, 100});
    v("yellow_cards_per_red_card", yellow_cards_per_red_card, config::Range{1, 100});
    v("fallen_timeout_s", fallen_timeout_s, config::Range{1.0, 600.0});
    v("standing_min_trunk_height_m", standing_min_trunk_height_m, config::Range{0.0, 2.0});
    v("standing_max_tilt_rad", standing_max_tilt_rad, config::Range{0.0, 1.6});
    v("off_turf_timeout_s", off_turf_timeout_s, config::Range{1.0, 600.0});
    v("ball_holding_distance_m", ball_holding_distance_m, config::Range{0.1, 3.0});
    v("ball_holding_timeout_s", ball_holding_timeout_s, config::Range{0.1, 600.0});
    v("pushing_contact_s", pushing_contact_s, config::Range{0.01, 60.0});
    v("pushing_window_s", pushing_window_s, config::Range{0.01, 60.0});
    v("pushing_ball_vicinity_m", pushing_ball_vicinity_m, config::Range{0.0, 20.0});
    v("pushing_distance_threshold_m", pushing_distance_threshold_m, config::Range{0.0, 5.0});
    v("charging_speed_mps", charging_speed_mps, config::Range{0.0, 10.0});
    v("charging_direction_deg", charging_direction_deg, config::Range{0.0, 180.0});
    v("charging_velocity_window_s", charging_velocity_window_s, config::Range{0.0, 10.0});
    v("foul_ball_distance_m", foul_ball_distance_m, config::Range{0.0, 20.0});
    v("foul_immunity_s", foul_immunity_s, config::Range{0.0, 60.0});
    v("stuck_timeout_s", stuck_timeout_s, config::Range{1.0, 3600.0});
    v("stuck_distance_m", stuck_distance_m, config::Range{0.001, 5.0});
  }
};

/// Checks relations between fields that ranges cannot express; throws config::Error naming the
/// key under `path` (e.g. "referee.pushing_contact_s").
void validate(const RefereeConfig& config, const std::string& path = "referee");

}  // namespace referee
