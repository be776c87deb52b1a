// Internal: the referee's state and the members that change it. Not part of the public API;
// the implementation is split by topic:
//   referee.cpp    public API, snapshot checks, packets, return packets, records
//   game_flow.cpp  states, periods, clocks, interruptions, penalties, cards, shoot-out
//   rules.cpp      the automatic rules judged on ground truth
//   placement.cpp  spots for the ball and for robots
#pragma once

#include "referee/referee.h"

#include <deque>
#include <utility>

namespace referee {

using robots::TimeUs;

/// The config's durations in integer microseconds.
struct Durations {
  explicit Durations(const RefereeConfig& c);
  TimeUs initial, ready, set, half, half_time_break, extra_half;
  TimeUs shootout_trial, shootout_set, shootout_ball_rest;
  TimeUs in_play_timeout, placement, positioning, removal, penalty;
  TimeUs fallen, off_turf, holding, pushing_contact, pushing_window, foul_immunity, stuck, charging_velocity_window;
};

/// How the ball is waiting to come into play.
enum class Restart { kNone, kKickOff, kDroppedBall, kSetPiece };

struct RobotState {
  RobotRecord record;
  TimeUs penalty_left_us = 0;
  bool benched = false;  ///< removed as a substitute for a shoot-out trial it takes no part in
  TimeUs fallen_us = 0;
  TimeUs off_turf_us = 0;
  TimeUs holding_us = 0;
  TimeUs immunity_left_us = 0;
  bool was_touching = false;
  /// Trunk velocities (m/s, field plane) of the ticks within the charging velocity window.
  std::deque<std::pair<TimeUs, Eigen::Vector2d>> recent_velocities_mps;
  bool active() const { return record.penalty == Penalty::kNone; }
};

/// A game interruption in progress (secondary state and its phase).
struct Interruption {
  SecondaryState kind = SecondaryState::kNormal;
  int team = 0;   ///< team taking it
  int phase = 0;  ///< 0 placement, 1 positioning, 2 removal
  TimeUs phase_left_us = 0;
  Eigen::Vector2d spot_m = Eigen::Vector2d::Zero();
};

/// Contact intervals [begin, end] of one pair of robots, newest last, within the pushing window.
using ContactIntervals = std::deque<std::pair<TimeUs, TimeUs>>;

struct Shootout {
  std::array<int, 2> shots{};
  std::array<int, 2> goals{};
  std::array<std::uint16_t, 2> single_shots{};
  int trial = 0;  ///< trials started so far, minus one
  int kicking_team = 0;
  int kicker = -1;
  int keeper = -1;
  TimeUs ball_rest_us = 0;
};

struct Referee::Impl {
  Impl(RefereeConfig config, robots::FieldSpec field, MatchSetup setup);

  // ---- the fixed description of the game
  RefereeConfig config;
  robots::FieldSpec field;
  MatchSetup setup;
  Durations dur;

  // ---- the changing state
  bool started = false;
  TimeUs now_us = 0;
  const world::GroundTruth* truth = nullptr;  ///< the snapshot being judged, only inside step()
  std::vector<Command> commands;              ///< commands of the current step
  std::vector<RobotState> robots;

  Period period = Period::kFirstHalf;
  Period next_period = Period::kSecondHalf;  ///< what follows the current FINISHED break
  GameState state = GameState::kInitial;
  TimeUs state_left_us = 0;  ///< INITIAL, READY, SET and FINISHED timers
  TimeUs clock_left_us = 0;  ///< game clock of the half; the trial clock in the shoot-out
  int kick_off_team = 0;     ///< team index, -1 for a dropped ball
  std::optional<Interruption> interruption;

  bool ball_in_play = false;
  Restart restart = Restart::kKickOff;
  Eigen::Vector2d restart_spot_m = Eigen::Vector2d::Zero();
  TimeUs in_play_left_us = 0;
  int direct_goal_ban_team = -1;  ///< team whose restart may not score directly, or -1
  int first_toucher = -1;         ///< first robot to touch the ball since that restart
  int last_touch_robot = -1;
  int last_touch_team = -1;
  Eigen::Vector3d last_ball_inside_m = Eigen::Vector3d::Zero();
  Eigen::Vector2d stuck_reference_m = Eigen::Vector2d::Zero();
  TimeUs stuck_us = 0;
  int drop_in_team = -1;
  TimeUs since_drop_in_us = -1;  ///< -1 before the first ball out

  std::array<int, 2> goals{};
  Shootout shootout;
  std::map<std::pair<int, int>, ContactIntervals> contacts;
  std::uint8_t packet_number = 0;
  ReturnPacketCounts returns;
  std::vector<Event> events;

  // ---- referee.cpp
  std::vector<Command> step(const world::GroundTruth& snapshot);
  void check_snapshot(const world::GroundTruth& snapshot);
  GameControlData data() const;
  bool receive(std::span<const std::uint8_t> bytes);
  void record(EventKind kind, int team, int robot, std::string reason);
  int secs_remaining() const;
  int team_of(int robot) const { return robots[robot].record.team; }
  Eigen::Vector2d trunk_xy(int robot) const;
  double trunk_yaw(int robot) const;
  /// The walking velocity: the trunk's, averaged over the charging velocity window.
  Eigen::Vector2d walking_velocity_xy(int robot) const;
  void record_velocities();
  Eigen::Vector3d ball_m() const { return truth->ball.position_m; }
  Eigen::Vector2d ball_xy() const { return truth->ball.position_m.head<2>(); }
  bool is_goalkeeper(int robot) const;

  // ---- game_flow.cpp
  void advance_clocks(TimeUs dt_us);
  void run_timers();
  bool in_regular_period() const;  ///< a half or an extra-time half
  bool rules_apply() const;        ///< READY, SET or PLAYING of a half
  SecondaryState base_secondary() const;
  int period_kick_off_team() const;
  int attack_sign(int team) const;
  void enter_initial();
  void enter_ready(int kick_off, const std::string& reason);
  void enter_set();
  void enter_playing();
  void start_restart(Restart kind, int team, const Eigen::Vector2d& spot_m, bool ban_direct_goal);
  void end_period();
  void start_next_period();
  void game_over(const std::string& reason);
  void award(SecondaryState kind, int team, const Eigen::Vector2d& spot_m, const std::string& reason);
  void advance_interruption();
  void score_goal(int team, const std::string& reason);
  void penalise(int robot, Penalty penalty, const std::string& reason);
  void warn(int robot, Penalty penalty, const std::string& reason);
  void return_robots();
  void enter_shootout();
  void start_trial();
  void end_trial(bool scored, const std::string& reason);
  bool shootout_decided() const;

  // ---- rules.cpp
  void update_touches();
  void check_ball();
  void check_ball_in_play();
  void check_restart_positions();
  void check_stuck(TimeUs dt_us);
  void check_set_positions();
  void check_incapable(TimeUs dt_us);
  void check_ball_holding(TimeUs dt_us);
  bool encloses_ball(int robot) const;
  void check_pushing(TimeUs dt_us);
  bool check_foul(int offender, int victim, const Eigen::Vector2d& contact_m, TimeUs contact_us);
  void call_foul(int offender, int victim, const Eigen::Vector2d& contact_m, const std::string& reason);
  bool moves_towards(int robot, const Eigen::Vector2d& target_m) const;
  void check_shootout_ball(TimeUs dt_us);

  // ---- placement.cpp
  void place_ball(const Eigen::Vector2d& spot_m);
  void place_robot(int robot, const Eigen::Vector2d& p_m, double yaw_rad);
  void remove_robot(int robot);
  bool spot_free(const Eigen::Vector2d& p_m, int ignore, const std::vector<Eigen::Vector2d>& taken) const;
  Eigen::Vector2d reentry_spot(int robot, const std::vector<Eigen::Vector2d>& taken) const;
  Eigen::Vector2d relocation_spot(int robot, const std::vector<Eigen::Vector2d>& taken) const;
  void clear_ball_spot(const Eigen::Vector2d& spot_m);
  Eigen::Vector2d free_spot_around(const Eigen::Vector2d& centre_m, double radius_m, double direction_rad, int robot,
                                   const std::vector<Eigen::Vector2d>& taken) const;
  Eigen::Vector2d throw_in_spot(const Eigen::Vector3d& exit_m) const;
  Eigen::Vector2d goal_kick_spot(const Eigen::Vector3d& exit_m) const;
  Eigen::Vector2d corner_spot(const Eigen::Vector3d& exit_m) const;
};

/// Seconds shown for a time left: rounded up, so a full half shows its length and the last tick 0.
int ceil_seconds(TimeUs t_us);

/// Formats a number with `digits` decimals for event reasons.
std::string fixed(double value, int digits = 2);

}  // namespace referee
