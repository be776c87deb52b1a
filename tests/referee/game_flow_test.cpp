// The GameController state machine: states, clocks, halves, kick-offs, penalties, cards,
// extra time and the penalty shoot-out, checked through the referee's packets and records.

#include "scripted_game.h"

namespace referee::testing {
namespace {

// Flow tests keep the ball still for long stretches; the game-stuck rule has its own test.
RefereeConfig no_stuck() {
  RefereeConfig c;
  c.stuck_timeout_s = 3600.0;
  return c;
}

TEST(referee_game_flow, StatesAndClocksOfTheFirstHalf) {
  ScriptedGame g(no_stuck());
  g.tick();  // t = 0
  GameControlData d = g.referee.game_control_data();
  EXPECT_EQ(d.state, GameState::kInitial);
  EXPECT_EQ(d.secs_remaining, 600);
  EXPECT_EQ(d.secondary_time, 2);
  EXPECT_TRUE(d.first_half);
  EXPECT_EQ(d.kick_off_team, 7);
  EXPECT_EQ(d.players_per_team, 2);
  EXPECT_EQ(d.game_type, GameType::kRoundRobin);
  EXPECT_EQ(d.secondary_state, SecondaryState::kNormal);
  ASSERT_EQ(commands_of<PlaceBall>(g.last).size(), 1u);
  EXPECT_TRUE(commands_of<PlaceBall>(g.last)[0].position_m.isApprox(Eigen::Vector3d(0, 0, g.truth.ball.radius_m)));

  g.run_for(1.99);
  EXPECT_TRUE(g.in(GameState::kInitial));
  g.tick();  // t = 2.00
  EXPECT_TRUE(g.in(GameState::kReady));
  d = g.referee.game_control_data();
  EXPECT_EQ(d.secs_remaining, 600);  // the clock does not run in INITIAL
  EXPECT_EQ(d.secondary_time, 45);

  g.run_for(10.0);  // t = 12
  d = g.referee.game_control_data();
  EXPECT_EQ(d.secs_remaining, 590);  // but it runs in READY
  EXPECT_EQ(d.secondary_time, 35);

  g.run_for(34.99);
  EXPECT_TRUE(g.in(GameState::kReady));
  g.tick();  // t = 47.00: 45 s of READY
  EXPECT_TRUE(g.in(GameState::kSet));
  d = g.referee.game_control_data();
  EXPECT_EQ(d.secs_remaining, 555);
  EXPECT_EQ(d.secondary_time, 5);

  g.run_for(4.99);
  EXPECT_TRUE(g.in(GameState::kSet));
  g.tick();  // t = 52.00: PLAYING 5 s after SET
  EXPECT_TRUE(g.in(GameState::kPlaying));
  d = g.referee.game_control_data();
  EXPECT_EQ(d.secs_remaining, 550);  // and in SET
  EXPECT_EQ(d.secondary_time, 10);   // until the ball is in play at the latest
  EXPECT_FALSE(g.referee.ball_in_play());

  // the half ends when 600 s of READY, SET and PLAYING have passed: at t = 602
  g.run_for(549.99);
  EXPECT_TRUE(g.in(GameState::kPlaying));
  EXPECT_EQ(g.referee.game_control_data().secs_remaining, 1);
  g.tick();
  EXPECT_TRUE(g.in(GameState::kFinished));
  EXPECT_EQ(g.referee.period(), Period::kFirstHalf);
  EXPECT_FALSE(g.referee.finished());
  EXPECT_EQ(g.referee.game_control_data().secs_remaining, 0);
}

TEST(referee_game_flow, SecondHalfChangesSidesAndKickOff) {
  ScriptedGame g(no_stuck());
  EXPECT_EQ(g.referee.attack_sign(0), 1);
  EXPECT_EQ(g.referee.attack_sign(1), -1);
  ASSERT_TRUE(g.run_until([&] { return g.in(GameState::kFinished); }, 700.0));
  EXPECT_EQ(g.truth.time_us, robots::from_seconds(602.0));
  EXPECT_EQ(g.referee.game_control_data().secondary_time, 10);  // half-time break
  ASSERT_TRUE(g.run_until([&] { return g.in(GameState::kInitial); }, 20.0));
  EXPECT_EQ(g.truth.time_us, robots::from_seconds(612.0));
  EXPECT_EQ(g.referee.period(), Period::kSecondHalf);
  const GameControlData d = g.referee.game_control_data();
  EXPECT_FALSE(d.first_half);
  EXPECT_EQ(d.kick_off_team, 13);  // the other team kicks off the second half
  EXPECT_EQ(d.secs_remaining, 600);
  EXPECT_EQ(g.referee.attack_sign(0), -1);
  EXPECT_EQ(g.referee.attack_sign(1), 1);
  // the second half runs its full length and the game ends
  ASSERT_TRUE(g.run_until([&] { return g.referee.finished(); }, 700.0));
  EXPECT_EQ(g.truth.time_us, robots::from_seconds(612.0 + 2.0 + 600.0));
  EXPECT_EQ(g.referee.state(), GameState::kFinished);
  EXPECT_FALSE(g.referee.winner().has_value());  // 0:0
  // nothing more happens once the game is over
  g.run_for(5.0);
  EXPECT_TRUE(g.last.empty());
}

TEST(referee_game_flow, GoalScoresAndTheConcedingTeamKicksOff) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(5.0, 0.0);
  // another robot than the kick-off kicker played the ball, so a goal counts
  g.touch(3);
  g.tick();
  g.touch(3, false);
  g.touch(1);
  g.tick();
  g.ball_to(7.3, 0.2, 0.3);
  EXPECT_EQ(g.referee.score(0), 1);
  EXPECT_EQ(g.referee.score(1), 0);
  EXPECT_TRUE(g.in(GameState::kReady));
  const GameControlData d = g.referee.game_control_data();
  EXPECT_EQ(d.teams[0].score, 1);
  EXPECT_EQ(d.kick_off_team, 13);
  EXPECT_EQ(d.secondary_time, 45);
  ASSERT_EQ(g.count(EventKind::kGoal), 1);
  EXPECT_EQ(g.events_of(EventKind::kGoal)[0].team, 0);
  EXPECT_EQ(g.events_of(EventKind::kGoal)[0].robot, 1);  // credited to the last toucher
  EXPECT_EQ(g.record(1).goals, 1);
  ASSERT_EQ(commands_of<PlaceBall>(g.last).size(), 1u);
  EXPECT_NEAR(commands_of<PlaceBall>(g.last)[0].position_m.head<2>().norm(), 0.0, 1e-12);
  // READY, SET, PLAYING again with team 1 kicking off; team 0 now defends the centre circle
  g.truth.ball.position_m.setZero();
  g.touch(1, false);
  g.to_playing();
  EXPECT_EQ(g.referee.game_control_data().kick_off_team, 13);
}

TEST(referee_game_flow, RemovalPenaltyTimerAndReentry) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(2.0, 1.0);  // ball on the +y side: robots re-enter on the -y touch line
  g.truth.robots[1].other_part_on_ground = true;
  EXPECT_TRUE(g.referee.in_play(1));
  ASSERT_TRUE(g.run_until([&] { return g.record(1).penalty != Penalty::kNone; }, 25.0));
  EXPECT_EQ(commands_of<RemoveRobot>(g.last).size(), 1u);
  EXPECT_FALSE(g.referee.in_play(1));
  EXPECT_TRUE(g.referee.in_play(0));
  GameControlData d = g.referee.game_control_data();
  EXPECT_EQ(d.teams[0].players[1].penalty, Penalty::kPickupOrIncapable);
  EXPECT_EQ(d.teams[0].players[1].secs_till_unpenalised, 30);
  g.run_for(15.0);
  d = g.referee.game_control_data();
  EXPECT_EQ(d.teams[0].players[1].secs_till_unpenalised, 15);
  EXPECT_EQ(g.record(1).penalty, Penalty::kPickupOrIncapable);
  g.run_for(14.99);
  EXPECT_EQ(g.record(1).penalty, Penalty::kPickupOrIncapable);
  g.tick();  // 30 s
  EXPECT_EQ(g.record(1).penalty, Penalty::kNone);
  EXPECT_TRUE(g.referee.in_play(1));
  const auto placed = commands_of<PlaceRobot>(g.last);
  ASSERT_EQ(placed.size(), 1u);
  EXPECT_EQ(placed[0].robot_index, 1);
  // own half (team 0 defends -x), at the height of the penalty mark, on the touch line away from the ball
  EXPECT_NEAR(placed[0].x_m, -(7.0 - 2.1), 1e-9);
  EXPECT_NEAR(placed[0].y_m, -(4.5 - 0.025), 1e-9);
  EXPECT_NEAR(placed[0].yaw_rad, M_PI / 2, 1e-9);  // facing into the field
  EXPECT_EQ(g.record(1).penalties, 1);
  EXPECT_EQ(g.record(1).penalised_us, robots::from_seconds(30.0));
  EXPECT_EQ(g.count(EventKind::kUnpenalised), 1);
}

// HL: a fallen robot that does not stand again within 20 s is incapable. Sitting up or crouching
// on its feet is not standing; standing up in time is.
TEST(referee_game_flow, FallenRobotMustStandAgainNotJustSitUp) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(2.0, 1.0);
  const Eigen::Isometry3d standing = g.truth.robots[1].X_FieldTrunk;
  g.truth.robots[1].other_part_on_ground = true;
  g.run_for(5.0);
  g.truth.robots[1].other_part_on_ground = false;  // on its feet, the trunk low: crouching
  g.truth.robots[1].X_FieldTrunk.translation().z() = 0.2;
  ASSERT_TRUE(g.run_until([&] { return g.record(1).penalty != Penalty::kNone; }, 16.0));
  EXPECT_EQ(g.record(1).penalty, Penalty::kPickupOrIncapable);
  EXPECT_EQ(g.count(EventKind::kFallen), 1);

  ScriptedGame h(no_stuck());
  h.to_live_ball(2.0, 1.0);
  h.truth.robots[1].other_part_on_ground = true;
  h.run_for(5.0);
  h.truth.robots[1].other_part_on_ground = false;
  h.run_for(5.0);  // getting up
  h.truth.robots[1].X_FieldTrunk = standing;
  h.run_for(14.0);  // 24 s after the fall, but it stood after 10
  EXPECT_EQ(h.record(1).penalty, Penalty::kNone);
  EXPECT_EQ(h.count(EventKind::kFallen), 0);
}

TEST(referee_game_flow, ReentrySpotsEveryMetreAndAwayFromTheBall) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(2.0, -1.0);  // ball on the -y side: re-entry on the +y touch line
  g.truth.robots[0].other_part_on_ground = true;
  g.truth.robots[1].other_part_on_ground = true;
  ASSERT_TRUE(g.run_until([&] { return g.record(0).penalty != Penalty::kNone; }, 25.0));
  EXPECT_EQ(g.record(1).penalty, Penalty::kPickupOrIncapable);
  // a team-1 robot stands on the first spot's neighbour towards the halfway line
  robots::FieldSpec f;
  ASSERT_TRUE(g.run_until([&] { return !g.last.empty(); }, 31.0));
  const auto placed = commands_of<PlaceRobot>(g.last);
  ASSERT_EQ(placed.size(), 2u);
  EXPECT_NEAR(placed[0].x_m, -4.9, 1e-9);
  EXPECT_NEAR(placed[0].y_m, 4.475, 1e-9);
  EXPECT_NEAR(placed[0].yaw_rad, -M_PI / 2, 1e-9);
  EXPECT_NEAR(placed[1].x_m, -3.9, 1e-9);  // the next spot, 1 m towards the halfway line
  EXPECT_NEAR(placed[1].y_m, 4.475, 1e-9);
}

TEST(referee_game_flow, OccupiedReentrySpotIsSkipped) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(2.0, 1.0);
  g.truth.robots[1].other_part_on_ground = true;
  ASSERT_TRUE(g.run_until([&] { return g.record(1).penalty != Penalty::kNone; }, 25.0));
  // an opponent stands on the spot, another on the next one towards the halfway line
  set_pose(g.truth.robots[3], -4.9, -4.3);
  set_pose(g.truth.robots[2], -3.8, -4.4);
  ASSERT_TRUE(g.run_until([&] { return !commands_of<PlaceRobot>(g.last).empty(); }, 31.0));
  const auto placed = commands_of<PlaceRobot>(g.last);
  EXPECT_NEAR(placed[0].x_m, -5.9, 1e-9);  // then 1 m towards the goal line
  EXPECT_NEAR(placed[0].y_m, -4.475, 1e-9);
}

TEST(referee_game_flow, PenaltyTimersPauseAtHalfTime) {
  RefereeConfig c = no_stuck();
  c.half_duration_s = 45.0;
  c.ready_duration_s = 5.0;
  ScriptedGame g(c);
  g.to_live_ball(1.0, 1.0);  // PLAYING from t = 12, the half ends at t = 47
  g.truth.robots[3].other_part_on_ground = true;
  ASSERT_TRUE(g.run_until([&] { return g.record(3).penalty != Penalty::kNone; }, 25.0));
  ASSERT_TRUE(g.run_until([&] { return g.in(GameState::kFinished); }, 20.0));
  const int left = g.record(3).secs_till_unpenalised;
  EXPECT_EQ(left, 16);  // penalised at 32.04 s: 14.96 s served
  g.run_for(10.0);      // the break
  EXPECT_TRUE(g.in(GameState::kInitial));
  g.run_for(1.99);      // and INITIAL
  EXPECT_EQ(g.record(3).secs_till_unpenalised, left);
  EXPECT_EQ(g.record(3).penalty, Penalty::kPickupOrIncapable);
  g.run_for(1.0);       // READY: the timer runs again
  EXPECT_EQ(g.record(3).secs_till_unpenalised, left - 1);
}

TEST(referee_game_flow, WarningsLeadToYellowAndRedCards) {
  RefereeConfig c = no_stuck();
  c.warnings_per_yellow_card = 1;
  c.yellow_cards_per_red_card = 2;
  ScriptedGame g(c);
  g.to_live_ball(-3.0, 0.0);
  auto charge = [&] {
    // far from the ball, robot 1 runs into robot 3 at 0.5 m/s
    set_pose(g.truth.robots[1], 2.0, 2.0);
    set_pose(g.truth.robots[3], 2.4, 2.0);
    g.truth.robots[1].trunk_velocity_mps = {0.5, 0.0, 0.0};
    g.walk_for(1.0);
    g.truth.robot_contacts = {{1, 3, {2.2, 2.0, 0.5}}};
    g.tick();
    g.truth.robot_contacts.clear();
  };
  charge();
  RobotRecord r = g.record(1);
  EXPECT_EQ(r.warnings, 1);
  EXPECT_EQ(r.yellow_cards, 1);
  EXPECT_EQ(r.red_cards, 0);
  EXPECT_EQ(r.penalty, Penalty::kPhysicalContact);
  EXPECT_EQ(g.referee.game_control_data().teams[0].players[1].yellow_card_count, 1);
  ASSERT_TRUE(g.run_until([&] { return g.record(1).penalty == Penalty::kNone; }, 31.0));
  g.run_for(3.0);  // past the foul immunity
  charge();
  r = g.record(1);
  EXPECT_EQ(r.yellow_cards, 2);
  EXPECT_EQ(r.red_cards, 1);
  EXPECT_TRUE(r.sent_off);
  EXPECT_EQ(g.count(EventKind::kRedCard), 1);
  const GameControlData d = g.referee.game_control_data();
  EXPECT_EQ(d.teams[0].players[1].red_card_count, 1);
  EXPECT_EQ(d.teams[0].players[1].secs_till_unpenalised, 0);
  g.run_for(40.0);
  EXPECT_EQ(g.record(1).penalty, Penalty::kPhysicalContact);  // never returns
}

RefereeConfig knock_out() {
  RefereeConfig c = no_stuck();
  c.knock_out = true;
  c.half_duration_s = 60.0;
  c.extra_half_duration_s = 20.0;
  c.ready_duration_s = 5.0;
  return c;
}

// Runs regulation and extra time without a goal, up to the first shoot-out trial's SET.
void to_shootout(ScriptedGame& g) {
  ASSERT_TRUE(g.run_until([&] { return g.referee.period() == Period::kExtraFirstHalf; }, 300.0));
  EXPECT_EQ(g.referee.game_control_data().game_type, GameType::kPlayoff);
  ASSERT_TRUE(g.run_until([&] { return g.in(GameState::kReady); }, 10.0));
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kOvertime);
  EXPECT_TRUE(g.referee.game_control_data().first_half);
  EXPECT_EQ(g.referee.game_control_data().secs_remaining, 20);
  ASSERT_TRUE(g.run_until([&] { return g.referee.period() == Period::kExtraSecondHalf; }, 60.0));
  EXPECT_FALSE(g.referee.game_control_data().first_half);
  ASSERT_TRUE(g.run_until([&] { return g.referee.period() == Period::kPenaltyShootout; }, 60.0));
}

// One shoot-out trial from its SET: the kicker scores or misses.
void take_kick(ScriptedGame& g, bool score) {
  ASSERT_TRUE(g.in(GameState::kSet));
  ASSERT_TRUE(g.run_until([&] { return g.in(GameState::kPlaying); }, 10.0));
  g.ball_to(5.6, 0.0);
  if (score) {
    g.ball_to(7.3, 0.4, 0.3);
  } else {
    g.ball_to(7.3, 2.0);  // wide of the post
  }
}

TEST(referee_game_flow, KnockOutGoesToExtraTimeThenShootout) {
  ScriptedGame g(knock_out());
  to_shootout(g);
  EXPECT_TRUE(g.in(GameState::kSet));
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kPenaltyShootout);
  GameControlData d = g.referee.game_control_data();
  EXPECT_EQ(d.kick_off_team, 7);  // team 0 kicks first
  EXPECT_EQ(d.secs_remaining, 60);
  // the kicker (team 0 field player) and the opponent goalkeeper are placed; the others wait
  const auto placed = commands_of<PlaceRobot>(g.last);
  ASSERT_EQ(placed.size(), 2u);
  EXPECT_EQ(placed[0].robot_index, 1);
  EXPECT_NEAR(placed[0].x_m, 4.9 - 1.0, 1e-9);
  EXPECT_EQ(placed[1].robot_index, 2);
  EXPECT_NEAR(placed[1].x_m, 6.975, 1e-9);
  const auto removed = commands_of<RemoveRobot>(g.last);
  ASSERT_EQ(removed.size(), 2u);
  EXPECT_EQ(removed[0].robot_index, 0);
  EXPECT_EQ(removed[1].robot_index, 3);
  EXPECT_EQ(d.teams[0].players[0].penalty, Penalty::kSubstitute);
  ASSERT_EQ(commands_of<PlaceBall>(g.last).size(), 1u);
  EXPECT_NEAR(commands_of<PlaceBall>(g.last)[0].position_m.x(), 4.9, 1e-9);

  // team 0 scores three, team 1 misses three: decided after six kicks
  for (int kick = 0; kick < 6; ++kick) {
    take_kick(g, kick % 2 == 0);
    if (kick < 5) {
      ASSERT_FALSE(g.referee.finished()) << kick;
    }
  }
  EXPECT_TRUE(g.referee.finished());
  EXPECT_EQ(g.referee.winner(), 0);
  EXPECT_EQ(g.referee.score(0), 0);
  EXPECT_EQ(g.referee.shootout_score(0), 3);
  d = g.referee.game_control_data();
  EXPECT_EQ(d.teams[0].penalty_shot, 3);
  EXPECT_EQ(d.teams[0].single_shots, 0b111);
  EXPECT_EQ(d.teams[1].penalty_shot, 3);
  EXPECT_EQ(d.teams[1].single_shots, 0);
  EXPECT_EQ(d.teams[0].score, 3);
  EXPECT_EQ(g.count(EventKind::kShootoutGoal), 3);
  EXPECT_EQ(g.count(EventKind::kShootoutMiss), 3);
}

TEST(referee_game_flow, ShootoutGoesToExtendedKicks) {
  ScriptedGame g(knock_out());
  to_shootout(g);
  // 1:1 after five kicks each, then team 0 scores and team 1 misses the sixth
  const std::vector<bool> kicks = {true, true, false, false, false, false, false, false, false, false, true, false};
  for (std::size_t k = 0; k < kicks.size(); ++k) {
    ASSERT_FALSE(g.referee.finished()) << k;
    take_kick(g, kicks[k]);
  }
  EXPECT_TRUE(g.referee.finished());
  EXPECT_EQ(g.referee.winner(), 0);
  EXPECT_EQ(g.referee.shootout_score(0), 2);
  EXPECT_EQ(g.referee.shootout_score(1), 1);
  const GameControlData d = g.referee.game_control_data();
  EXPECT_EQ(d.teams[0].penalty_shot, 6);
  EXPECT_EQ(d.teams[0].single_shots, 0b100001);
  EXPECT_EQ(d.teams[1].single_shots, 0b1);
}

TEST(referee_game_flow, ShootoutTrialTimesOutAndKickersRotate) {
  RefereeConfig c = knock_out();
  c.shootout_kicks = 1;
  c.shootout_extra_rounds_max = 1;
  ScriptedGame g(c);
  to_shootout(g);
  ASSERT_TRUE(g.run_until([&] { return g.in(GameState::kPlaying); }, 10.0));
  g.run_for(59.99);
  EXPECT_EQ(g.count(EventKind::kShootoutMiss), 0);
  g.tick();  // 60 s without a kick
  EXPECT_EQ(g.count(EventKind::kShootoutMiss), 1);
  EXPECT_NE(g.events_of(EventKind::kShootoutMiss)[0].reason.find("ran out"), std::string::npos);
  // team 1's kicker is its field player (robot 3), facing team 0's goalkeeper (robot 0)
  EXPECT_EQ(g.events_of(EventKind::kShootoutTrial).back().robot, 3);
  take_kick(g, false);
  // a kicked ball that comes to rest ends the trial too
  ASSERT_TRUE(g.run_until([&] { return g.in(GameState::kPlaying); }, 10.0));
  g.ball_to(5.5, 0.0);
  g.run_for(1.99);
  EXPECT_EQ(g.count(EventKind::kShootoutMiss), 2);
  g.tick();
  EXPECT_EQ(g.count(EventKind::kShootoutMiss), 3);
  take_kick(g, false);
  // undecided after the extended round limit: a draw
  EXPECT_TRUE(g.referee.finished());
  EXPECT_FALSE(g.referee.winner().has_value());
}

TEST(referee_game_flow, PacketNumberIncrementsAndWraps) {
  ScriptedGame g;
  g.tick();
  for (int i = 1; i <= 300; ++i) {
    const auto bytes = g.referee.next_packet();
    ASSERT_EQ(bytes[6], static_cast<std::uint8_t>(i));
  }
  const auto decoded = decode_game_control_data(g.referee.next_packet());
  ASSERT_TRUE(decoded.ok) << decoded.error;
  EXPECT_EQ(decoded.value.packet_number, static_cast<std::uint8_t>(301));
  EXPECT_EQ(decoded.value.teams[0].team_number, 7);
  EXPECT_EQ(decoded.value.teams[1].team_colour, TeamColour::kRed);
  EXPECT_TRUE(decoded.value.teams[1].players[0].goal_keeper);
  EXPECT_FALSE(decoded.value.teams[1].players[1].goal_keeper);
}

}  // namespace
}  // namespace referee::testing
