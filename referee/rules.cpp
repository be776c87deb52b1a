// The automatic rules, judged on one ground-truth snapshot at a time.

#include "referee/geometry.h"
#include "referee/referee_impl.h"

#include <algorithm>
#include <cmath>

namespace referee {

void Referee::Impl::update_touches() {
  std::vector<int> touching, rising;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    RobotState& r = robots[i];
    const bool touches = r.active() && truth->robots[i].touching_ball;
    if (touches && !r.was_touching) {
      rising.push_back(static_cast<int>(i));
      ++r.record.ball_touches;
    }
    if (touches) touching.push_back(static_cast<int>(i));
    r.was_touching = touches;
  }
  // a touch that begins now is the latest; of several at once the lowest index, so the choice is deterministic
  int last = last_touch_robot;
  if (!rising.empty()) {
    last = rising.front();
  } else if (!touching.empty() && std::find(touching.begin(), touching.end(), last) == touching.end()) {
    last = touching.front();
  }
  if (last >= 0) {
    last_touch_robot = last;
    last_touch_team = team_of(last);
  }
  // a kick-off or indirect free kick may not score directly: the ban lifts once anyone but its first toucher plays the ball
  if (direct_goal_ban_team < 0) return;
  for (int robot : touching) {
    if (first_toucher < 0) first_toucher = robot;
    if (robot != first_toucher || team_of(robot) != direct_goal_ban_team) {
      direct_goal_ban_team = -1;
      return;
    }
  }
}

void Referee::Impl::check_ball() {
  const Eigen::Vector3d b = ball_m();
  const double r = truth->ball.radius_m;
  if (!ball_out(field, b, r)) {
    last_ball_inside_m = b;
    check_restart_positions();
    check_ball_in_play();
    return;
  }
  const BallExit exit = ball_exit(field, last_ball_inside_m, b, r);
  const Eigen::Vector3d& p = exit.point_m;
  const int side = p.x() >= 0 ? 1 : -1;
  drop_in_team = last_touch_team;
  since_drop_in_us = 0;
  const std::string touched =
      last_touch_team < 0 ? "untouched" : "last touched by team " + std::to_string(last_touch_team);
  if (exit.boundary == Boundary::kGoalLine && through_goal_mouth(field, p)) {
    const int scorer = attack_sign(0) == side ? 0 : 1;
    const std::string where = "ball wholly over the goal line at y = " + fixed(p.y()) + " m, " + touched;
    if (direct_goal_ban_team < 0) return score_goal(scorer, where);
    record(EventKind::kGoalDisallowed, scorer, -1, where + ": scored directly from a kick-off or indirect free kick");
    if (direct_goal_ban_team == scorer) {
      award(SecondaryState::kGoalKick, 1 - scorer, goal_kick_spot(p), "goal kick after a disallowed goal");
    } else {
      award(SecondaryState::kCornerKick, scorer, corner_spot(p), "corner kick after a disallowed own goal");
    }
    return;
  }
  if (exit.boundary == Boundary::kGoalLine) {
    const int defender = attack_sign(0) == -side ? 0 : 1;
    if (last_touch_team == defender) {
      award(SecondaryState::kCornerKick, 1 - defender, corner_spot(p), "ball over the goal line, " + touched);
    } else {
      award(SecondaryState::kGoalKick, defender, goal_kick_spot(p), "ball over the goal line, " + touched);
    }
    return;
  }
  // an untouched ball goes to the team defending the half where it left
  const int half_owner = attack_sign(0) == -side ? 0 : 1;
  const int taker = last_touch_team >= 0 ? 1 - last_touch_team : half_owner;
  award(SecondaryState::kThrowIn, taker, throw_in_spot(p),
        "ball over the touch line at x = " + fixed(p.x()) + " m, " + touched);
}

void Referee::Impl::check_ball_in_play() {
  if (restart == Restart::kNone) return;
  const double moved_m = (ball_xy() - restart_spot_m).norm();
  const bool moved = moved_m >= config.ball_in_play_distance_m;
  if (!moved && in_play_left_us > 0) return;
  ball_in_play = true;
  restart = Restart::kNone;
  stuck_reference_m = ball_xy();
  stuck_us = 0;
  record(EventKind::kBallInPlay, -1, -1,
         moved ? "the ball moved " + fixed(config.ball_in_play_distance_m) + " m"
               : fixed(config.ball_in_play_timeout_s, 0) + " s passed");
}

void Referee::Impl::check_restart_positions() {
  if (restart != Restart::kKickOff && restart != Restart::kDroppedBall) return;
  const double radius = 0.5 * field.centre_circle_diameter_m;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const int robot = static_cast<int>(i);
    if (!robots[i].active()) continue;
    const int team = team_of(robot);
    if (restart == Restart::kKickOff && team == kick_off_team) continue;
    const Eigen::Vector2d p = trunk_xy(robot);
    const bool in_circle = p.norm() < radius;
    const bool wrong_half = p.x() * attack_sign(team) > 0;
    if (in_circle || wrong_half)
      penalise(robot, Penalty::kIllegalDefence,
               std::string(in_circle ? "entered the centre circle" : "entered the opponent half") +
                   " before the ball was in play");
  }
}

void Referee::Impl::check_stuck(TimeUs dt) {
  if ((ball_xy() - stuck_reference_m).norm() >= config.stuck_distance_m) {
    stuck_reference_m = ball_xy();
    stuck_us = 0;
    return;
  }
  stuck_us += dt;
  if (stuck_us < dur.stuck) return;
  record(EventKind::kDroppedBall, -1, -1,
         "the ball moved less than " + fixed(config.stuck_distance_m) + " m in " + fixed(config.stuck_timeout_s, 0) +
             " s");
  enter_ready(-1, "dropped ball");
}

void Referee::Impl::check_set_positions() {
  const double radius = 0.5 * field.centre_circle_diameter_m;
  std::vector<Eigen::Vector2d> taken;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const int robot = static_cast<int>(i);
    if (!robots[i].active()) continue;
    const int team = team_of(robot);
    const Eigen::Vector2d p = trunk_xy(robot);
    const bool wrong_half = p.x() * attack_sign(team) > 0;
    const bool in_circle = p.norm() < radius && (kick_off_team < 0 || team != kick_off_team);
    if (!wrong_half && !in_circle) continue;
    const Eigen::Vector2d spot = relocation_spot(robot, taken);
    taken.push_back(spot);
    place_robot(robot, spot, attack_sign(team) > 0 ? 0.0 : M_PI);
    record(EventKind::kIllegalPosition, team, robot,
           std::string(wrong_half ? "on the opponent half" : "inside the centre circle") + " at SET; placed at (" +
               fixed(spot.x()) + ", " + fixed(spot.y()) + ")");
  }
}

void Referee::Impl::check_incapable(TimeUs dt) {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    RobotState& r = robots[i];
    if (!r.active()) continue;
    const int robot = static_cast<int>(i);
    // the clock starts when a part other than a foot touches and runs until the robot stands again
    const world::GroundTruthRobot& t = truth->robots[i];
    const bool standing = !t.other_part_on_ground && t.tilt_rad < config.standing_max_tilt_rad &&
                          t.X_FieldTrunk.translation().z() >= config.standing_min_trunk_height_m;
    r.fallen_us = t.other_part_on_ground || (r.fallen_us > 0 && !standing) ? r.fallen_us + dt : 0;
    r.off_turf_us = field.on_turf(trunk_xy(robot)) ? 0 : r.off_turf_us + dt;
    if (r.fallen_us > dur.fallen) {
      record(EventKind::kFallen, r.record.team, robot,
             "not up again within " + fixed(config.fallen_timeout_s, 0) + " s");
      penalise(robot, Penalty::kPickupOrIncapable, "incapable: fallen");
    } else if (r.off_turf_us > dur.off_turf) {
      record(EventKind::kOffTurf, r.record.team, robot,
             "outside the turf for more than " + fixed(config.off_turf_timeout_s, 0) + " s");
      penalise(robot, Penalty::kPickupOrIncapable, "incapable: off the turf");
    }
  }
}

bool Referee::Impl::encloses_ball(int robot) const {
  const Eigen::Vector2d ball = ball_xy();
  const Eigen::Vector2d trunk = trunk_xy(robot);
  if ((trunk - ball).norm() > config.ball_holding_distance_m) return false;
  std::vector<Eigen::Vector2d> footprint{trunk};
  for (const Eigen::Isometry3d& X : truth->robots[robot].X_FieldLink) footprint.push_back(X.translation().head<2>());
  return inside_convex(convex_hull(std::move(footprint)), ball);
}

void Referee::Impl::check_ball_holding(TimeUs dt) {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    RobotState& r = robots[i];
    if (!r.active()) continue;
    const int robot = static_cast<int>(i);
    const int team = r.record.team;
    // the goalkeeper may hold the ball inside its own penalty area
    if (is_goalkeeper(robot) && in_penalty_area(field, trunk_xy(robot), -attack_sign(team))) {
      r.holding_us = 0;
      continue;
    }
    r.holding_us = encloses_ball(robot) ? r.holding_us + dt : 0;
    if (r.holding_us <= dur.holding) continue;
    record(EventKind::kBallHolding, team, robot,
           "enclosed the ball for more than " + fixed(config.ball_holding_timeout_s, 0) + " s");
    award(SecondaryState::kIndirectFreeKick, 1 - team, clamp_to_field(field, ball_xy()),
          "ball holding by team " + std::to_string(team) + " player " + std::to_string(r.record.player));
    return;
  }
}

void Referee::Impl::check_pushing(TimeUs dt) {
  // pairs of opponents in contact now, with the first contact point of each pair
  std::map<std::pair<int, int>, Eigen::Vector2d> touching;
  for (const world::GroundTruthRobotContact& c : truth->robot_contacts) {
    const int a = std::min(c.robot_a, c.robot_b);
    const int b = std::max(c.robot_a, c.robot_b);
    if (!robots[a].active() || !robots[b].active() || team_of(a) == team_of(b)) continue;
    touching.emplace(std::pair{a, b}, c.point_m.head<2>());
  }
  for (const auto& [key, point] : touching) {
    ContactIntervals& intervals = contacts[key];
    const TimeUs begin = now_us - dt;
    if (!intervals.empty() && intervals.back().second >= begin) {
      intervals.back().second = now_us;
    } else {
      intervals.emplace_back(begin, now_us);
    }
  }
  const TimeUs window_begin = now_us - dur.pushing_window;
  for (auto it = contacts.begin(); it != contacts.end();) {
    ContactIntervals& intervals = it->second;
    while (!intervals.empty() && intervals.front().second <= window_begin) intervals.pop_front();
    it = intervals.empty() ? contacts.erase(it) : std::next(it);
  }
  for (const auto& [key, point] : touching) {
    const auto it = contacts.find(key);
    if (it == contacts.end()) continue;
    TimeUs contact_us = 0;
    for (const auto& [begin, end] : it->second) contact_us += end - std::max(begin, window_begin);
    const auto [a, b] = key;
    if (!robots[a].active() || !robots[b].active()) continue;
    if (check_foul(a, b, point, contact_us)) continue;
    check_foul(b, a, point, contact_us);
  }
}

bool Referee::Impl::moves_towards(int robot, const Eigen::Vector2d& target) const {
  const Eigen::Vector2d v = walking_velocity_xy(robot);
  if (v.norm() <= config.charging_speed_mps) return false;
  return angle_between(v, target - trunk_xy(robot)) <= config.charging_direction_deg * M_PI / 180.0;
}

// The HL decision diagram for physical contact, with `offender` as the robot under suspicion:
// 1. contact with a goalkeeper inside its own goal area is a foul;
// 2. pushing: contact for longer than pushing_contact_s within pushing_window_s, the offender
//    within pushing_ball_vicinity_m of the ball and at least pushing_distance_threshold_m
//    farther from it than the victim (pushing from behind towards the ball);
// 3. otherwise only a charging offender (faster than charging_speed_mps) can foul: near the ball
//    when the victim moves towards the ball (within charging_direction_deg) and the offender does
//    not, or moves to it from at least the distance threshold behind; far from the ball when it is
//    faster than the victim by charging_speed_mps and moves towards the victim.
bool Referee::Impl::check_foul(int offender, int victim, const Eigen::Vector2d& contact, TimeUs contact_us) {
  if (robots[offender].immunity_left_us > 0) return false;
  const Eigen::Vector2d ball = ball_xy();
  const double d_off = (trunk_xy(offender) - ball).norm();
  const double d_vic = (trunk_xy(victim) - ball).norm();
  const double behind_m = d_off - d_vic;
  const bool near_ball = d_off < config.pushing_ball_vicinity_m;
  const bool farther = behind_m >= config.pushing_distance_threshold_m;
  if (is_goalkeeper(victim) && in_goal_area(field, trunk_xy(victim), -attack_sign(team_of(victim)))) {
    call_foul(offender, victim, contact, "contact with the goalkeeper in its own goal area");
    return true;
  }
  if (contact_us > dur.pushing_contact && near_ball && farther) {
    call_foul(offender, victim, contact,
              "pushing: " + fixed(robots::to_seconds(contact_us)) + " s of contact in the last " +
                  fixed(config.pushing_window_s) + " s, " + fixed(behind_m) + " m farther from the ball");
    return true;
  }
  const double v_off = walking_velocity_xy(offender).norm();
  const double v_vic = walking_velocity_xy(victim).norm();
  if (v_off <= config.charging_speed_mps) return false;
  if (near_ball) {
    if (!moves_towards(victim, ball)) return false;
    if (!moves_towards(offender, ball)) {
      call_foul(offender, victim, contact,
                "charging at " + fixed(v_off) + " m/s into an opponent moving to the ball");
      return true;
    }
    if (farther) {
      call_foul(offender, victim, contact,
                "charging from behind at " + fixed(v_off) + " m/s, " + fixed(behind_m) + " m farther from the ball");
      return true;
    }
    return false;
  }
  if (v_off - v_vic > config.charging_speed_mps && moves_towards(offender, trunk_xy(victim))) {
    call_foul(offender, victim, contact,
              "charging at " + fixed(v_off) + " m/s, " + fixed(v_off - v_vic) + " m/s faster than the opponent");
    return true;
  }
  return false;
}

void Referee::Impl::call_foul(int offender, int victim, const Eigen::Vector2d& contact, const std::string& reason) {
  robots[offender].immunity_left_us = dur.foul_immunity;
  robots[victim].immunity_left_us = dur.foul_immunity;
  contacts.erase({std::min(offender, victim), std::max(offender, victim)});
  const int team = team_of(offender);
  const int victim_team = team_of(victim);
  const std::string who = "team " + std::to_string(team) + " player " + std::to_string(robots[offender].record.player);
  record(EventKind::kPushing, team, offender,
         reason + " (against team " + std::to_string(victim_team) + " player " +
             std::to_string(robots[victim].record.player) + ")");
  const bool live = state == GameState::kPlaying && in_regular_period() && !interruption && ball_in_play;
  const double d_off = (trunk_xy(offender) - ball_xy()).norm();
  if (live && d_off <= config.foul_ball_distance_m) {
    warn(offender, Penalty::kPhysicalContact, "physical contact near the ball");
    const int own_goal = -attack_sign(team);
    if (in_penalty_area(field, contact, own_goal)) {
      award(SecondaryState::kPenaltyKick, victim_team, field.penalty_mark_m(own_goal),
            "physical contact by " + who + " inside its own penalty area");
    } else {
      award(SecondaryState::kDirectFreeKick, victim_team, clamp_to_field(field, ball_xy()),
            "physical contact by " + who);
    }
    return;
  }
  penalise(offender, Penalty::kPhysicalContact,
           live ? "physical contact " + fixed(d_off) + " m from the ball" : "physical contact while the ball was not in play");
  warn(offender, Penalty::kPhysicalContact, "physical contact");
}

void Referee::Impl::check_shootout_ball(TimeUs dt) {
  const Eigen::Vector3d b = ball_m();
  const double r = truth->ball.radius_m;
  if (ball_out(field, b, r)) {
    const BallExit exit = ball_exit(field, last_ball_inside_m, b, r);
    const bool goal =
        exit.boundary == Boundary::kGoalLine && exit.point_m.x() > 0 && through_goal_mouth(field, exit.point_m);
    end_trial(goal, goal ? "goal" : "the ball left the field");
    return;
  }
  last_ball_inside_m = b;
  if (!ball_in_play) {
    if ((ball_xy() - restart_spot_m).norm() < config.ball_in_play_distance_m) return;
    ball_in_play = true;
    restart = Restart::kNone;
    record(EventKind::kBallInPlay, -1, -1, "the ball was kicked");
    return;
  }
  Shootout& so = shootout;
  so.ball_rest_us = truth->ball.velocity_mps.norm() < config.ball_rest_speed_mps ? so.ball_rest_us + dt : 0;
  if (so.ball_rest_us >= dur.shootout_ball_rest)
    end_trial(false, "the ball came to rest");
}

}  // namespace referee
