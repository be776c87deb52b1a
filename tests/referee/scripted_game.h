// A scripted stand-in for the match runner: hand-made ground truth, no physics. It steps the
// referee at a fixed tick and applies its commands to the snapshot the way the runner would.
#pragma once

#include "referee/referee.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <utility>
#include <vector>

namespace referee::testing {

inline constexpr robots::TimeUs kTickUs = 10'000;

inline MatchSetup two_vs_two() {
  MatchSetup setup;
  setup.teams[0] = TeamSetup{7, TeamColour::kBlue, 1};
  setup.teams[1] = TeamSetup{13, TeamColour::kRed, 1};
  setup.players_per_team = 2;
  return setup;
}

/// Puts the robot upright at (x, y) heading yaw, with a footprint of link origins around the trunk.
inline void set_pose(world::GroundTruthRobot& r, double x, double y, double yaw = 0.0) {
  const Eigen::Isometry3d X = Eigen::Translation3d(x, y, 0.0) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  r.X_FieldTrunk = X * Eigen::Translation3d(0.0, 0.0, 0.75);
  r.X_FieldLink.clear();
  // feet, knees and hands of a robot standing upright: a footprint about 0.3 m x 0.4 m
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.1, 0.09, 0.05), Eigen::Vector3d(0.1, -0.09, 0.05),
                                   Eigen::Vector3d(-0.05, 0.09, 0.05), Eigen::Vector3d(-0.05, -0.09, 0.05),
                                   Eigen::Vector3d(0.0, 0.09, 0.35), Eigen::Vector3d(0.0, -0.09, 0.35),
                                   Eigen::Vector3d(0.0, 0.2, 0.6), Eigen::Vector3d(0.0, -0.2, 0.6)})
    r.X_FieldLink.push_back(X * Eigen::Translation3d(p));
  r.trunk_velocity_mps.setZero();
  r.left_foot_on_ground = r.right_foot_on_ground = true;
  r.other_part_on_ground = false;
  r.touching_ball = false;
}

inline world::GroundTruthRobot robot(int team, int player, double x, double y) {
  world::GroundTruthRobot r;
  r.team = team;
  r.player = player;
  r.type = "nimbro_op2x";
  set_pose(r, x, y, team == 0 ? 0.0 : M_PI);
  return r;
}

template <class T>
std::vector<T> commands_of(const std::vector<Command>& commands) {
  std::vector<T> out;
  for (const Command& c : commands)
    if (const T* t = std::get_if<T>(&c)) out.push_back(*t);
  return out;
}

class ScriptedGame {
 public:
  /// Robots 0, 1: team 0 players 1 (goalkeeper), 2; robots 2, 3: team 1 players 1 (goalkeeper), 2,
  /// all in legal first-half kick-off positions (team 0 attacks +x).
  explicit ScriptedGame(RefereeConfig config = {}, robots::FieldSpec field = {}, MatchSetup setup = two_vs_two())
      : referee(config, field, setup), field_(field) {
    truth.robots = {robot(0, 1, -6.0, 0.0), robot(0, 2, -0.5, 0.0), robot(1, 1, 6.0, 0.0), robot(1, 2, 2.5, 0.5)};
    truth.ball.position_m = {0.0, 0.0, truth.ball.radius_m};
  }

  /// Judges the snapshot at the next tick (time 0 for the first) and applies the commands.
  std::vector<Command> tick() {
    if (started_) truth.time_us += kTickUs;
    started_ = true;
    last = referee.step(truth);
    apply(last);
    all.insert(all.end(), last.begin(), last.end());
    return last;
  }

  void run_for(double seconds) {
    const auto ticks = static_cast<long>(std::llround(seconds * 1e6 / kTickUs));
    for (long i = 0; i < ticks; ++i) tick();
  }

  /// Runs `seconds` with the robots' trunk velocities as they are set and no contact: the
  /// referee judges walking velocities, averaged over its charging velocity window.
  void walk_for(double seconds) {
    const auto contacts = std::exchange(truth.robot_contacts, {});
    run_for(seconds);
    truth.robot_contacts = contacts;
  }

  /// Ticks until `done` holds (checked after each tick); false if `max_seconds` passed first.
  bool run_until(const std::function<bool()>& done, double max_seconds) {
    const robots::TimeUs end = truth.time_us + robots::from_seconds(max_seconds);
    while (truth.time_us < end) {
      tick();
      if (done()) return true;
    }
    return false;
  }

  bool in(GameState s) const { return referee.state() == s; }

  /// From the start (or any state) to the first tick of PLAYING.
  void to_playing() {
    ASSERT_TRUE(run_until([&] { return in(GameState::kPlaying); }, 120.0));
  }

  /// Moves the ball 0.1 m so that it is in play.
  void nudge_ball() {
    truth.ball.position_m.x() += 0.1;
    tick();
    ASSERT_TRUE(referee.ball_in_play());
  }

  /// To PLAYING with the ball in play, the ball at `x`, `y`.
  void to_live_ball(double x = 0.0, double y = 0.0) {
    to_playing();
    nudge_ball();
    truth.ball.position_m = {x, y, truth.ball.radius_m};
    tick();
  }

  void touch(int robot_index, bool touching = true) { truth.robots[robot_index].touching_ball = touching; }

  /// The ball rolls to (x, y, z) within one tick.
  void ball_to(double x, double y, double z = -1.0) {
    truth.ball.position_m = {x, y, z < 0 ? truth.ball.radius_m : z};
    tick();
  }

  std::vector<Event> events_of(EventKind kind) const {
    std::vector<Event> out;
    for (const Event& e : referee.events())
      if (e.kind == kind) out.push_back(e);
    return out;
  }

  int count(EventKind kind) const { return static_cast<int>(events_of(kind).size()); }

  RobotRecord record(int robot_index) const { return referee.robot_records().at(robot_index); }

  Eigen::Vector2d position(int robot_index) const {
    return truth.robots[robot_index].X_FieldTrunk.translation().head<2>();
  }

  Referee referee;
  world::GroundTruth truth;
  std::vector<Command> last;  ///< commands of the last tick
  std::vector<Command> all;   ///< every command so far

 private:
  void apply(const std::vector<Command>& commands) {
    for (const Command& c : commands) {
      if (const auto* b = std::get_if<PlaceBall>(&c)) {
        truth.ball.position_m = b->position_m;
        truth.ball.velocity_mps.setZero();
      } else if (const auto* r = std::get_if<RemoveRobot>(&c)) {
        // parked well off the turf, out of everyone's way
        set_pose(truth.robots.at(r->robot_index), -7.0 + 1.5 * r->robot_index, field_.half_width_m() + 5.0);
      } else if (const auto* p = std::get_if<PlaceRobot>(&c)) {
        set_pose(truth.robots.at(p->robot_index), p->x_m, p->y_m, p->yaw_rad);
      }
    }
  }

  robots::FieldSpec field_;
  bool started_ = false;
};

}  // namespace referee::testing
