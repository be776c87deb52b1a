// The automatic rules, one scripted situation each: the decision, where the ball or robot is
// placed, and when.

#include "scripted_game.h"

namespace referee::testing {
namespace {

constexpr double kLine = 0.025;  // half the line width

RefereeConfig no_stuck() {
  RefereeConfig c;
  c.stuck_timeout_s = 3600.0;
  return c;
}

// Lifts the kick-off's no-direct-goal rule: an opponent and then `robot` play the ball.
void open_play(ScriptedGame& g, int robot) {
  const int other = g.truth.robots[robot].team == 0 ? 3 : 1;
  g.touch(other);
  g.tick();
  g.touch(other, false);
  g.touch(robot);
  g.tick();
  g.touch(robot, false);
}

Eigen::Vector2d placed_ball(const std::vector<Command>& commands) {
  const auto balls = commands_of<PlaceBall>(commands);
  EXPECT_EQ(balls.size(), 1u);
  return balls.empty() ? Eigen::Vector2d::Constant(1e9) : Eigen::Vector2d(balls[0].position_m.head<2>());
}

// ---- goals ------------------------------------------------------------------------------

TEST(referee_rules, GoalNeedsTheWholeBallOverTheLine) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(6.5, 0.0);
  open_play(g, 1);
  const double r = g.truth.ball.radius_m;
  g.ball_to(7.0 + r - 0.005, 0.5);  // centre behind the line's outer edge, but not by a full radius
  EXPECT_EQ(g.referee.score(0), 0);
  EXPECT_TRUE(g.in(GameState::kPlaying));
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kNormal);
  g.ball_to(7.0 + r + 0.005, 0.5);
  EXPECT_EQ(g.referee.score(0), 1);
  EXPECT_TRUE(g.in(GameState::kReady));
}

TEST(referee_rules, OverTheCrossbarOrWideIsNoGoal) {
  for (const auto& [y, z] : {std::pair{0.0, 1.9}, std::pair{1.35, 0.2}, std::pair{-1.35, 0.2}}) {
    ScriptedGame g(no_stuck());
    g.to_live_ball(6.5, y);
    open_play(g, 1);
    g.ball_to(6.9, y, z);
    g.ball_to(7.3, y, z);
    EXPECT_EQ(g.referee.score(0), 0) << y << " " << z;
    // team 0 attacked and touched last: goal kick for team 1
    EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kGoalKick);
  }
}

TEST(referee_rules, GoalBetweenThePostsUnderTheBar) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(6.5, 1.2);
  open_play(g, 1);
  g.ball_to(7.3, 1.25, 1.6);
  EXPECT_EQ(g.referee.score(0), 1);
}

TEST(referee_rules, OwnGoalCountsForTheOpponent) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(-6.5, 0.0);
  open_play(g, 0);
  g.ball_to(-7.3, 0.0);
  EXPECT_EQ(g.referee.score(1), 1);
  EXPECT_EQ(g.referee.game_control_data().kick_off_team, 7);
  EXPECT_NE(g.events_of(EventKind::kGoal)[0].reason.find("own goal"), std::string::npos);
  EXPECT_EQ(g.record(0).goals, 0);
}

TEST(referee_rules, GoalDirectlyFromKickOffIsAGoalKick) {
  ScriptedGame g(no_stuck());
  g.to_playing();
  // only the kick-off kicker plays the ball, all the way into the goal
  g.touch(1);
  g.ball_to(0.3, 0.0);
  g.touch(1, false);
  g.ball_to(6.5, 0.5);
  g.ball_to(7.3, 0.5);
  EXPECT_EQ(g.referee.score(0), 0);
  EXPECT_EQ(g.count(EventKind::kGoalDisallowed), 1);
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kGoalKick);
  EXPECT_EQ(g.referee.game_control_data().secondary_state_info[0], 13);
  EXPECT_TRUE(placed_ball(g.last).isApprox(Eigen::Vector2d(0.0, 4.5 - kLine)));
}

TEST(referee_rules, KickOffGoalCountsAfterASecondRobotPlayedIt) {
  ScriptedGame g(no_stuck());
  g.to_playing();
  g.touch(1);
  g.ball_to(0.3, 0.0);
  g.touch(1, false);
  g.touch(0);  // a teammate plays it on
  g.ball_to(6.5, 0.5);
  g.touch(0, false);
  g.ball_to(7.3, 0.5);
  EXPECT_EQ(g.referee.score(0), 1);
}

TEST(referee_rules, GoalDirectlyFromIndirectFreeKickIsDisallowed) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(3.0, 1.0);
  // robot 3 holds the ball: indirect free kick for team 0
  auto& holder = g.truth.robots[3];
  set_pose(holder, 3.2, 1.0);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(2.6, 0.7, 0.1), Eigen::Vector3d(2.6, 1.3, 0.1),
                                  Eigen::Vector3d(3.5, 0.7, 0.1), Eigen::Vector3d(3.5, 1.3, 0.1)})
    holder.X_FieldLink.push_back(Eigen::Isometry3d(Eigen::Translation3d(p)));
  ASSERT_TRUE(g.run_until([&] { return g.referee.secondary_state() == SecondaryState::kIndirectFreeKick; }, 6.0));
  set_pose(holder, 3.2, -3.0);
  ASSERT_TRUE(g.run_until([&] { return g.referee.secondary_state() == SecondaryState::kNormal; }, 22.0));
  g.touch(1);
  g.ball_to(4.0, 1.0);
  g.touch(1, false);
  g.ball_to(7.3, 0.8);
  EXPECT_EQ(g.referee.score(0), 0);
  EXPECT_EQ(g.count(EventKind::kGoalDisallowed), 1);
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kGoalKick);
}

// ---- ball out ---------------------------------------------------------------------------

TEST(referee_rules, ThrowInForTheOtherTeamWhereTheBallLeft) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(2.0, 4.0);
  g.touch(3);  // team 1 plays it out
  g.tick();
  g.touch(3, false);
  g.ball_to(2.0, 4.7);
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kThrowIn);
  GameControlData d = g.referee.game_control_data();
  EXPECT_EQ(d.secondary_state_info[0], 7);  // team 0 throws in
  EXPECT_EQ(d.secondary_state_info[1], 0);
  EXPECT_EQ(d.secondary_time, 5);
  EXPECT_EQ(d.drop_in_team, 13);
  EXPECT_EQ(d.drop_in_time, 0);
  EXPECT_TRUE(placed_ball(g.last).isApprox(Eigen::Vector2d(2.0, 4.5 - kLine)));
  EXPECT_FALSE(g.referee.ball_in_play());
  // phases: 5 s placement, 15 s positioning, 1 s removal, then play resumes
  g.run_for(4.99);
  EXPECT_EQ(g.referee.game_control_data().secondary_state_info[1], 0);
  g.tick();
  d = g.referee.game_control_data();
  EXPECT_EQ(d.secondary_state_info[1], 1);
  EXPECT_EQ(d.secondary_time, 15);
  g.run_for(14.99);
  EXPECT_EQ(g.referee.game_control_data().secondary_state_info[1], 1);
  g.tick();
  EXPECT_EQ(g.referee.game_control_data().secondary_state_info[1], 2);
  g.run_for(0.99);
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kThrowIn);
  g.tick();
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kNormal);
  EXPECT_EQ(g.referee.game_control_data().secondary_time, 10);
  EXPECT_FALSE(g.referee.ball_in_play());
  // the ball is in play once it moved 0.05 m
  g.ball_to(2.0, 4.475 - 0.04);
  EXPECT_FALSE(g.referee.ball_in_play());
  g.ball_to(2.0, 4.475 - 0.06);
  EXPECT_TRUE(g.referee.ball_in_play());
  EXPECT_EQ(g.referee.game_control_data().drop_in_time, 21);
}

TEST(referee_rules, ThrowInPlacementFollowsTheCrossingPoint) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(-3.0, -4.2);
  g.touch(1);  // team 0 plays it out, diagonally
  g.tick();
  g.touch(1, false);
  g.ball_to(-2.0, -5.2);  // wholly out at y = -4.6125, i.e. 40 % of the way
  EXPECT_EQ(g.referee.game_control_data().secondary_state_info[0], 13);
  EXPECT_TRUE(placed_ball(g.last).isApprox(Eigen::Vector2d(-3.0 + 0.4125, -(4.5 - kLine)), 1e-9));
}

TEST(referee_rules, GoalKickWhenTheAttackersTouchedLast) {
  for (const std::string spot : {"centre_line", "goal_area"}) {
    RefereeConfig c = no_stuck();
    c.goal_kick_spot = spot;
    ScriptedGame g(c);
    g.to_live_ball(6.5, -2.0);
    open_play(g, 1);  // team 0 attacks +x and touched last
    g.ball_to(7.4, -2.2);
    EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kGoalKick) << spot;
    EXPECT_EQ(g.referee.game_control_data().secondary_state_info[0], 13);
    const Eigen::Vector2d expected = spot == "centre_line" ? Eigen::Vector2d(0.0, -(4.5 - kLine))
                                                           : Eigen::Vector2d(7.0 - 1.0, -2.0);
    EXPECT_TRUE(placed_ball(g.last).isApprox(expected)) << spot;
  }
}

TEST(referee_rules, CornerKickWhenTheDefendersTouchedLast) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(6.5, 3.0);
  open_play(g, 2);  // team 1's goalkeeper defends +x and touched last
  g.ball_to(7.4, 3.1);
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kCornerKick);
  EXPECT_EQ(g.referee.game_control_data().secondary_state_info[0], 7);
  EXPECT_TRUE(placed_ball(g.last).isApprox(Eigen::Vector2d(7.0 - kLine, 4.5 - kLine)));
}

TEST(referee_rules, PlacedBallIsClearedOfRobots) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(2.0, 4.0);
  set_pose(g.truth.robots[3], 2.4, 4.1);  // 0.45 m from the throw-in spot
  g.touch(3);
  g.tick();
  g.touch(3, false);
  g.ball_to(2.0, 4.7);
  const auto moved = commands_of<PlaceRobot>(g.last);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved[0].robot_index, 3);
  const Eigen::Vector2d spot(2.0, 4.475);
  EXPECT_NEAR((Eigen::Vector2d(moved[0].x_m, moved[0].y_m) - spot).norm(), 1.0, 1e-9);
  EXPECT_EQ(g.count(EventKind::kBallPlaced), 1);
}

TEST(referee_rules, RobotsClearedFromThePlacedBallDoNotLandOnEachOther) {
  // two robots side by side near the throw-in spot, both in the same direction from it
  ScriptedGame g(no_stuck());
  g.to_live_ball(2.0, 4.0);
  set_pose(g.truth.robots[2], 2.4, 4.1);
  set_pose(g.truth.robots[3], 2.5, 4.15);
  g.touch(3);
  g.tick();
  g.touch(3, false);
  g.ball_to(2.0, 4.7);
  const auto moved = commands_of<PlaceRobot>(g.last);
  ASSERT_EQ(moved.size(), 2u);
  const Eigen::Vector2d spot(2.0, 4.475);
  const Eigen::Vector2d a(moved[0].x_m, moved[0].y_m), b(moved[1].x_m, moved[1].y_m);
  EXPECT_GE((a - b).norm(), RefereeConfig{}.spot_clearance_m) << a.transpose() << " / " << b.transpose();
  for (const Eigen::Vector2d& p : {a, b}) {
    EXPECT_GE((p - spot).norm(), 1.0 - 1e-9);
    EXPECT_LE(std::abs(p.y()), 4.5) << "on the field";
  }
}

// ---- ball in play -----------------------------------------------------------------------

TEST(referee_rules, BallInPlayAfterFiveCentimetresOrTenSeconds) {
  {
    ScriptedGame g(no_stuck());
    g.to_playing();
    g.ball_to(0.04, 0.0);
    EXPECT_FALSE(g.referee.ball_in_play());
    g.ball_to(0.0, 0.051);
    EXPECT_TRUE(g.referee.ball_in_play());
  }
  {
    ScriptedGame g(no_stuck());
    g.to_playing();
    g.run_for(9.99);
    EXPECT_FALSE(g.referee.ball_in_play());
    g.tick();
    EXPECT_TRUE(g.referee.ball_in_play());
    EXPECT_EQ(g.count(EventKind::kBallInPlay), 1);
  }
}

// ---- kick-off positions -----------------------------------------------------------------

TEST(referee_rules, IllegallyPositionedRobotsAreRelocatedAtSet) {
  ScriptedGame g(no_stuck());
  ASSERT_TRUE(g.run_until([&] { return g.in(GameState::kReady); }, 5.0));
  set_pose(g.truth.robots[1], -0.3, 0.2);  // kicking team inside the circle: legal
  set_pose(g.truth.robots[2], 0.8, 0.5);   // defender inside the circle
  set_pose(g.truth.robots[3], -2.0, 1.0);  // defender on the opponent half
  ASSERT_TRUE(g.run_until([&] { return g.in(GameState::kSet); }, 50.0));
  const auto moved = commands_of<PlaceRobot>(g.last);
  ASSERT_EQ(moved.size(), 2u);
  EXPECT_EQ(moved[0].robot_index, 2);
  EXPECT_NEAR(moved[0].x_m, 4.9, 1e-9);  // own penalty mark
  EXPECT_NEAR(moved[0].y_m, 0.0, 1e-9);
  EXPECT_NEAR(moved[0].yaw_rad, M_PI, 1e-9);
  EXPECT_EQ(moved[1].robot_index, 3);
  EXPECT_NEAR(moved[1].x_m, 4.9, 1e-9);  // the next free spot 1 m beside it
  EXPECT_NEAR(moved[1].y_m, 1.0, 1e-9);
  const auto events = g.events_of(EventKind::kIllegalPosition);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_NE(events[0].reason.find("centre circle"), std::string::npos);
  EXPECT_NE(events[1].reason.find("opponent half"), std::string::npos);
}

TEST(referee_rules, DefenderEnteringTheCircleBeforeBallInPlayIsRemoved) {
  ScriptedGame g(no_stuck());
  g.to_playing();
  set_pose(g.truth.robots[3], 1.6, 0.0);  // just outside: fine
  g.tick();
  EXPECT_EQ(g.record(3).penalty, Penalty::kNone);
  set_pose(g.truth.robots[3], 1.4, 0.0);
  g.tick();
  EXPECT_EQ(g.record(3).penalty, Penalty::kIllegalDefence);
  ASSERT_EQ(commands_of<RemoveRobot>(g.last).size(), 1u);
  // once the ball is in play anyone may go there
  g.nudge_ball();
  set_pose(g.truth.robots[2], 0.5, 0.0);
  g.tick();
  EXPECT_EQ(g.record(2).penalty, Penalty::kNone);
}

// ---- incapable robots -------------------------------------------------------------------

TEST(referee_rules, FallenRobotIsRemovedAfterTwentySeconds) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(-3.0, 2.0);
  auto& r = g.truth.robots[3];
  r.other_part_on_ground = true;
  g.run_for(19.0);
  r.other_part_on_ground = false;  // gets up: the count starts again
  g.tick();
  r.other_part_on_ground = true;
  g.run_for(20.0);
  EXPECT_EQ(g.record(3).penalty, Penalty::kNone);
  g.tick();
  EXPECT_EQ(g.record(3).penalty, Penalty::kPickupOrIncapable);
  EXPECT_EQ(g.count(EventKind::kFallen), 1);
  ASSERT_EQ(commands_of<RemoveRobot>(g.last).size(), 1u);
  EXPECT_EQ(commands_of<RemoveRobot>(g.last)[0].robot_index, 3);
}

TEST(referee_rules, RobotOffTheTurfIsRemovedAfterTwentySeconds) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(-3.0, 2.0);
  set_pose(g.truth.robots[3], 3.0, 4.5 + 0.99);  // on the border strip: still on the turf
  g.run_for(30.0);
  EXPECT_EQ(g.record(3).penalty, Penalty::kNone);
  set_pose(g.truth.robots[3], 3.0, 4.5 + 1.05);
  g.run_for(20.0);
  EXPECT_EQ(g.record(3).penalty, Penalty::kNone);
  g.tick();
  EXPECT_EQ(g.record(3).penalty, Penalty::kPickupOrIncapable);
  EXPECT_EQ(g.count(EventKind::kOffTurf), 1);
}

// ---- ball holding -----------------------------------------------------------------------

// Robot lying over the ball at (x, y): its link origins surround the ball.
void lie_over_ball(world::GroundTruthRobot& r, double x, double y) {
  set_pose(r, x + 0.3, y);
  r.other_part_on_ground = false;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(x - 0.4, y - 0.3, 0.1), Eigen::Vector3d(x - 0.4, y + 0.3, 0.1),
                                  Eigen::Vector3d(x + 0.5, y - 0.3, 0.1), Eigen::Vector3d(x + 0.5, y + 0.3, 0.1)})
    r.X_FieldLink.push_back(Eigen::Isometry3d(Eigen::Translation3d(p)));
}

TEST(referee_rules, BallHoldingIsAnIndirectFreeKick) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(2.0, 1.0);
  lie_over_ball(g.truth.robots[3], 2.0, 1.0);
  g.run_for(5.0);
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kNormal);
  g.tick();
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kIndirectFreeKick);
  EXPECT_EQ(g.referee.game_control_data().secondary_state_info[0], 7);
  EXPECT_TRUE(placed_ball(g.last).isApprox(Eigen::Vector2d(2.0, 1.0)));
  EXPECT_EQ(g.count(EventKind::kBallHolding), 1);
  EXPECT_EQ(g.events_of(EventKind::kBallHolding)[0].robot, 3);
}

TEST(referee_rules, NoBallHoldingWhenTheBallIsOutsideTheFootprint) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(2.0, 1.0);
  lie_over_ball(g.truth.robots[3], 2.0, 1.5);  // the footprint ends 0.2 m short of the ball
  g.run_for(10.0);
  EXPECT_EQ(g.count(EventKind::kBallHolding), 0);
}

TEST(referee_rules, GoalkeeperMayHoldTheBallInItsPenaltyArea) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(6.0, 0.5);
  lie_over_ball(g.truth.robots[2], 6.0, 0.5);  // team 1's goalkeeper, team 1 defends +x
  g.run_for(10.0);
  EXPECT_EQ(g.count(EventKind::kBallHolding), 0);
  lie_over_ball(g.truth.robots[3], 6.0, 0.5);  // a field player there is penalised
  g.run_for(6.0);
  EXPECT_EQ(g.count(EventKind::kBallHolding), 1);
}

// ---- physical contact -------------------------------------------------------------------

// Robots 1 (team 0) and 3 (team 1) at the given places, in contact at `contact`.
void contact(ScriptedGame& g, Eigen::Vector2d offender, Eigen::Vector2d victim, Eigen::Vector2d point) {
  set_pose(g.truth.robots[1], offender.x(), offender.y());
  set_pose(g.truth.robots[3], victim.x(), victim.y());
  g.truth.robot_contacts = {{1, 3, {point.x(), point.y(), 0.5}}};
}

TEST(referee_rules, PushingNearTheBallIsADirectFreeKick) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(1.0, 0.0);
  // robot 1 pushes from behind: 0.75 m from the ball, 0.35 m farther than robot 3
  contact(g, {1.75, 0.0}, {1.4, 0.0}, {1.57, 0.0});
  g.run_for(1.0);
  EXPECT_EQ(g.count(EventKind::kPushing), 0);
  g.tick();  // more than 1 s of contact
  EXPECT_EQ(g.count(EventKind::kPushing), 1);
  EXPECT_EQ(g.events_of(EventKind::kPushing)[0].robot, 1);
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kDirectFreeKick);
  EXPECT_EQ(g.referee.game_control_data().secondary_state_info[0], 13);
  EXPECT_EQ(g.record(1).warnings, 1);
  EXPECT_EQ(g.record(1).penalty, Penalty::kNone);
}

TEST(referee_rules, PushingInsideOwnPenaltyAreaIsAPenaltyKick) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(-5.0, 0.3);
  // robot 1 (team 0, defending -x) pushes robot 3 from behind inside its own penalty area
  contact(g, {-5.6, 0.3}, {-5.2, 0.3}, {-5.4, 0.3});
  ASSERT_TRUE(g.run_until([&] { return g.count(EventKind::kPushing) == 1; }, 1.1));
  g.truth.robot_contacts.clear();
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kPenaltyKick);
  EXPECT_EQ(g.referee.game_control_data().secondary_state_info[0], 13);
  EXPECT_TRUE(placed_ball(g.last).isApprox(Eigen::Vector2d(-4.9, 0.0)));
  // at the execution the defending goalkeeper may stay, the offender next to the mark may not
  set_pose(g.truth.robots[0], -6.9, 0.0);
  set_pose(g.truth.robots[1], -5.5, 0.5);
  ASSERT_TRUE(g.run_until([&] { return g.referee.game_control_data().secondary_state_info[1] == 2; }, 21.0));
  EXPECT_EQ(g.record(0).penalty, Penalty::kNone);
  EXPECT_EQ(g.record(1).penalty, Penalty::kIllegalDefence);
}

TEST(referee_rules, ChargingFarFromTheBallIsARemovalPenalty) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(-3.0, 0.0);
  contact(g, {3.0, 2.0}, {3.4, 2.0}, {3.2, 2.0});
  g.truth.robots[1].trunk_velocity_mps = {0.5, 0.0, 0.0};
  g.walk_for(1.0);
  g.tick();
  EXPECT_EQ(g.count(EventKind::kPushing), 1);
  EXPECT_EQ(g.record(1).penalty, Penalty::kPhysicalContact);
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kNormal);
  EXPECT_EQ(g.record(3).penalty, Penalty::kNone);
}

TEST(referee_rules, NoChargeBelowTheSpeedOrAwayFromTheOpponent) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(-3.0, 0.0);
  contact(g, {3.0, 2.0}, {3.4, 2.0}, {3.2, 2.0});
  g.truth.robots[1].trunk_velocity_mps = {0.19, 0.0, 0.0};
  g.run_for(1.5);
  g.truth.robots[1].trunk_velocity_mps = {0.0, 0.5, 0.0};  // 90 degrees off the opponent
  g.run_for(1.5);
  EXPECT_EQ(g.count(EventKind::kPushing), 0);
}

// A walking robot's trunk sways from foot to foot faster than the charging speed; the referee
// judges the walking velocity over a gait cycle, as it sees the robot walk.
TEST(referee_rules, TrunkSwayOfARobotWalkingOnTheSpotIsNoCharge) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(-3.0, 0.0);
  contact(g, {3.0, 2.0}, {3.4, 2.0}, {3.2, 2.0});
  // a sway of 0.35 m/s, reversing every step (0.27 s), towards the opponent and away
  for (int step = 0; step < 12; ++step) {
    g.truth.robots[1].trunk_velocity_mps = {step % 2 ? -0.35 : 0.35, 0.0, 0.0};
    g.run_for(0.27);
  }
  EXPECT_EQ(g.count(EventKind::kPushing), 0);
  RefereeConfig instantaneous = no_stuck();
  instantaneous.charging_velocity_window_s = 0.0;
  ScriptedGame h(instantaneous);
  h.to_live_ball(-3.0, 0.0);
  contact(h, {3.0, 2.0}, {3.4, 2.0}, {3.2, 2.0});
  h.truth.robots[1].trunk_velocity_mps = {0.35, 0.0, 0.0};
  h.tick();
  EXPECT_EQ(h.count(EventKind::kPushing), 1) << "judged on the trunk's instantaneous velocity it would be";
}

TEST(referee_rules, ShortOrEvenContactNearTheBallIsNoFoul) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(1.0, 0.0);
  contact(g, {1.75, 0.0}, {1.4, 0.0}, {1.57, 0.0});
  g.run_for(0.9);
  g.truth.robot_contacts.clear();  // they separate
  g.run_for(1.5);
  contact(g, {1.75, 0.0}, {1.4, 0.0}, {1.57, 0.0});
  g.run_for(0.9);  // 0.9 s within the last 2 s: still no foul
  EXPECT_EQ(g.count(EventKind::kPushing), 0);
  // equally far from the ball, even a long contact is no foul
  contact(g, {1.0, 0.4}, {1.0, -0.4}, {1.0, 0.0});
  g.run_for(3.0);
  EXPECT_EQ(g.count(EventKind::kPushing), 0);
}

TEST(referee_rules, ChargingAnOpponentWhoPlaysTheBall) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(1.0, 0.0);
  // robot 3 goes for the ball, robot 1 crosses into it from the side
  contact(g, {1.5, 0.5}, {1.5, 0.1}, {1.5, 0.3});
  g.truth.robots[3].trunk_velocity_mps = {-0.3, 0.0, 0.0};
  g.truth.robots[1].trunk_velocity_mps = {0.0, -0.4, 0.0};
  g.walk_for(1.0);
  g.tick();
  EXPECT_EQ(g.count(EventKind::kPushing), 1);
  EXPECT_EQ(g.events_of(EventKind::kPushing)[0].robot, 1);
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kDirectFreeKick);
}

TEST(referee_rules, ContactWithTheGoalkeeperInItsGoalArea) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(6.0, 0.8);
  set_pose(g.truth.robots[1], 6.2, 0.5);
  set_pose(g.truth.robots[2], 6.5, 0.4);  // team 1's goalkeeper in its goal area
  g.truth.robot_contacts = {{2, 1, {6.35, 0.45, 0.5}}};
  g.tick();
  ASSERT_EQ(g.count(EventKind::kPushing), 1);
  EXPECT_EQ(g.events_of(EventKind::kPushing)[0].robot, 1);
  EXPECT_EQ(g.referee.secondary_state(), SecondaryState::kDirectFreeKick);  // not in team 0's own area
}

TEST(referee_rules, PushingWhileTheBallIsNotInPlayIsARemovalPenalty) {
  ScriptedGame g(no_stuck());
  ASSERT_TRUE(g.run_until([&] { return g.in(GameState::kReady); }, 5.0));
  contact(g, {-1.75, 0.0}, {-1.4, 0.0}, {-1.57, 0.0});
  g.truth.ball.position_m = {-1.0, 0.0, g.truth.ball.radius_m};
  ASSERT_TRUE(g.run_until([&] { return g.count(EventKind::kPushing) == 1; }, 1.1));
  EXPECT_EQ(g.record(1).penalty, Penalty::kPhysicalContact);
  EXPECT_TRUE(g.in(GameState::kReady));
}

TEST(referee_rules, FoulImmunityAfterAFoul) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(1.0, 0.0);
  auto charge = [&] {
    contact(g, {1.5, 0.5}, {1.5, 0.1}, {1.5, 0.3});
    g.truth.robots[3].trunk_velocity_mps = {-0.3, 0.0, 0.0};
    g.truth.robots[1].trunk_velocity_mps = {0.0, -0.4, 0.0};
  };
  charge();
  g.walk_for(1.0);
  g.tick();
  ASSERT_EQ(g.count(EventKind::kPushing), 1);
  // the free kick moved both away from the ball; they charge again at once, but the immunity holds
  charge();
  g.run_for(1.9);
  EXPECT_EQ(g.count(EventKind::kPushing), 1);
  g.run_for(0.2);
  EXPECT_EQ(g.count(EventKind::kPushing), 2);
  EXPECT_EQ(g.record(1).penalty, Penalty::kPhysicalContact);  // ball not in play: removal
}

// ---- free-kick distance ----------------------------------------------------------------

TEST(referee_rules, OpponentsTooCloseAtExecutionAreRemoved) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(2.0, 4.0);
  g.touch(3);
  g.tick();
  g.touch(3, false);
  g.ball_to(2.0, 4.7);  // throw-in for team 0 at (2.0, 4.475)
  ASSERT_EQ(g.referee.secondary_state(), SecondaryState::kThrowIn);
  set_pose(g.truth.robots[3], 2.6, 3.3);  // opponent 1.33 m away
  set_pose(g.truth.robots[2], 3.6, 4.0);  // opponent 1.67 m away
  set_pose(g.truth.robots[1], 2.0, 3.8);  // the thrower's teammate may be close
  g.run_for(19.99);
  EXPECT_EQ(g.record(3).penalty, Penalty::kNone);  // positioning is not judged yet
  g.tick();
  EXPECT_EQ(g.referee.game_control_data().secondary_state_info[1], 2);
  EXPECT_EQ(g.record(3).penalty, Penalty::kIllegalDefence);
  EXPECT_EQ(g.record(2).penalty, Penalty::kNone);
  EXPECT_EQ(g.record(1).penalty, Penalty::kNone);
}

// ---- game stuck, dropped ball -----------------------------------------------------------

TEST(referee_rules, GameStuckForTwoMinutesIsADroppedBall) {
  ScriptedGame g;
  g.to_live_ball(2.0, 2.0);  // the ball is in play at (0.1, 0) and then moves here
  g.ball_to(2.03, 2.0);      // less than 0.05 m: the two minutes keep running
  g.run_for(119.98);
  EXPECT_TRUE(g.in(GameState::kPlaying));
  g.tick();
  EXPECT_TRUE(g.in(GameState::kReady));
  EXPECT_EQ(g.count(EventKind::kDroppedBall), 1);
  EXPECT_EQ(g.referee.game_control_data().kick_off_team, kDroppedBallTeam);
  EXPECT_TRUE(placed_ball(g.last).isZero());
  // at SET both teams must be outside the centre circle
  set_pose(g.truth.robots[1], -0.5, 0.0);
  ASSERT_TRUE(g.run_until([&] { return g.in(GameState::kSet); }, 46.0));
  const auto moved = commands_of<PlaceRobot>(g.last);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_EQ(moved[0].robot_index, 1);
  // and in PLAYING until the ball is in play
  g.to_playing();
  set_pose(g.truth.robots[1], -1.2, 0.0);
  g.tick();
  EXPECT_EQ(g.record(1).penalty, Penalty::kIllegalDefence);
}

TEST(referee_rules, MovingBallIsNotStuck) {
  ScriptedGame g;
  g.to_live_ball(2.0, 2.0);
  for (int i = 0; i < 5; ++i) {
    g.run_for(100.0);
    g.ball_to(2.0 + 0.06 * (i + 1), 2.0);
  }
  EXPECT_EQ(g.count(EventKind::kDroppedBall), 0);
}

// ---- last touch -------------------------------------------------------------------------

TEST(referee_rules, LastTouchIsTheLatestTouchToBegin) {
  ScriptedGame g(no_stuck());
  g.to_live_ball(1.0, 1.0);
  EXPECT_EQ(g.referee.last_touch_robot(), -1);
  g.touch(3);
  g.tick();
  EXPECT_EQ(g.referee.last_touch_robot(), 3);
  EXPECT_EQ(g.referee.last_touch_team(), 1);
  g.touch(1);  // robot 1 joins while robot 3 still touches
  g.tick();
  EXPECT_EQ(g.referee.last_touch_robot(), 1);
  g.tick();
  EXPECT_EQ(g.referee.last_touch_robot(), 1);
  g.touch(1, false);
  g.touch(3, false);
  g.run_for(1.0);
  EXPECT_EQ(g.referee.last_touch_robot(), 1);  // kept after the touch ends
  g.touch(2);
  g.touch(0);
  g.tick();
  EXPECT_EQ(g.referee.last_touch_robot(), 0);  // simultaneous: lowest index
  EXPECT_EQ(g.record(3).ball_touches, 1);
}

// ---- return packets ---------------------------------------------------------------------

TEST(referee_rules, ReturnPacketsAreCountedAndMalformedOnesDropped) {
  ScriptedGame g;
  g.tick();
  const auto alive = encode(ReturnData{13, 2, ReturnMessage::kAlive});
  EXPECT_TRUE(g.referee.receive_return_packet(alive));
  auto bad = alive;
  bad[7] = 9;
  EXPECT_FALSE(g.referee.receive_return_packet(bad));
  EXPECT_FALSE(g.referee.receive_return_packet(std::span<const std::uint8_t>(alive.data(), 5)));
  EXPECT_FALSE(g.referee.receive_return_packet(encode(ReturnData{99, 1, ReturnMessage::kAlive})));
  EXPECT_FALSE(g.referee.receive_return_packet(encode(ReturnData{13, 3, ReturnMessage::kAlive})));
  const ReturnPacketCounts& n = g.referee.return_packets();
  EXPECT_EQ(n.accepted, 1);
  EXPECT_EQ(n.malformed, 2);
  EXPECT_EQ(n.unknown_sender, 2);
  EXPECT_EQ(g.record(3).return_packets, 1);
  EXPECT_EQ(g.record(3).last_message, ReturnMessage::kAlive);
  EXPECT_EQ(g.record(2).return_packets, 0);
  // a robot may announce itself as goalkeeper
  EXPECT_TRUE(g.referee.receive_return_packet(encode(ReturnData{13, 2, ReturnMessage::kGoalkeeper})));
  const GameControlData d = g.referee.game_control_data();
  EXPECT_TRUE(d.teams[1].players[1].goal_keeper);
  EXPECT_FALSE(d.teams[1].players[0].goal_keeper);
  EXPECT_EQ(g.count(EventKind::kGoalkeeper), 1);
}

}  // namespace
}  // namespace referee::testing
