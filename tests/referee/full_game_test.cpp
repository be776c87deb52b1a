// A whole scripted game with the default (rule) timings: two halves with goals, balls out,
// a removal penalty, a dropped ball and a pushing foul, to FINISHED with the right score and log.

#include "scripted_game.h"

#include <sstream>

namespace referee::testing {
namespace {

class FullGame : public ScriptedGame {
 public:
  /// `robot` plays the ball to (x, y): one tick touching it there.
  void kick(int robot, double x, double y, double z = -1.0) {
    touch(robot);
    ball_to(x, y, z);
    touch(robot, false);
  }
  bool normal_play() const {
    return in(GameState::kPlaying) && referee.secondary_state() == SecondaryState::kNormal;
  }
  void to_normal_play() { ASSERT_TRUE(run_until([&] { return normal_play(); }, 60.0)); }
  /// Runs until `done`, rolling the ball 0.1 m every minute of play so the game is never stuck.
  bool play_on_until(const std::function<bool()>& done, double max_seconds) {
    for (double t = 0; t < max_seconds; t += 60.0) {
      if (run_until(done, 60.0)) return true;
      if (normal_play()) ball_to(truth.ball.position_m.x() + 0.1, truth.ball.position_m.y());
      if (done()) return true;
    }
    return false;
  }
};

TEST(referee_full_game, TwoHalvesToTheFinalWhistle) {
  FullGame g;

  // ---- first half: team 0 attacks +x and kicks off
  g.to_playing();
  g.kick(1, 0.5, 0.0);
  EXPECT_TRUE(g.referee.ball_in_play());
  g.kick(3, 1.0, 0.3);
  g.kick(1, 6.5, 0.5);
  g.ball_to(7.3, 0.5);
  ASSERT_EQ(g.referee.score(0), 1);

  // team 1 kicks off; team 0's kicker still stands in the centre circle and is moved at SET
  g.to_playing();
  EXPECT_EQ(g.count(EventKind::kIllegalPosition), 1);
  g.kick(3, -0.5, 0.0);
  g.kick(3, -1.0, 3.0);
  g.ball_to(-1.0, 4.7);  // over the touch line, team 1 last: throw-in for team 0
  ASSERT_EQ(g.referee.secondary_state(), SecondaryState::kThrowIn);
  g.to_normal_play();
  g.kick(1, -1.0, 3.5);

  // team 1's goalkeeper falls and stays down: removed, back 30 s later on the -y touch line
  g.truth.robots[2].other_part_on_ground = true;
  ASSERT_TRUE(g.run_until([&] { return g.record(2).penalty != Penalty::kNone; }, 21.0));
  ASSERT_TRUE(g.run_until([&] { return g.record(2).penalty == Penalty::kNone; }, 31.0));
  const auto back = commands_of<PlaceRobot>(g.last);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_NEAR(back[0].x_m, 4.9, 1e-9);
  EXPECT_NEAR(back[0].y_m, -4.475, 1e-9);

  // nobody plays the ball for two minutes: dropped ball
  ASSERT_TRUE(g.run_until([&] { return g.count(EventKind::kDroppedBall) == 1; }, 125.0));
  EXPECT_EQ(g.referee.game_control_data().kick_off_team, kDroppedBallTeam);
  g.to_playing();
  ASSERT_TRUE(g.run_until([&] { return g.referee.ball_in_play(); }, 11.0));

  ASSERT_TRUE(g.play_on_until([&] { return g.in(GameState::kFinished); }, 400.0));
  EXPECT_EQ(g.truth.time_us, robots::from_seconds(602.0));
  EXPECT_EQ(g.referee.score(0), 1);
  EXPECT_EQ(g.referee.score(1), 0);

  // ---- second half: team 1 attacks +x and kicks off; everyone is on the wrong half at SET
  ASSERT_TRUE(g.run_until([&] { return g.referee.period() == Period::kSecondHalf; }, 11.0));
  g.to_playing();
  EXPECT_EQ(g.count(EventKind::kIllegalPosition), 1 + 4);
  g.kick(3, 0.4, 0.0);
  g.kick(1, 2.0, 0.0);
  g.kick(3, 6.5, 0.0);
  g.ball_to(7.3, 0.0);
  ASSERT_EQ(g.referee.score(1), 1);

  // team 0 kicks off and shoots wide of team 1's goal: goal kick for team 1
  g.to_playing();
  g.kick(1, -0.5, 0.0);
  g.kick(1, -6.5, 2.5);
  g.ball_to(-7.4, 2.7);
  ASSERT_EQ(g.referee.secondary_state(), SecondaryState::kGoalKick);
  EXPECT_EQ(g.referee.game_control_data().secondary_state_info[0], 13);
  g.to_normal_play();

  // team 1's goalkeeper clears it over its own goal line: corner kick for team 0
  g.kick(2, -6.0, -1.5);
  g.ball_to(-7.4, -1.7);
  ASSERT_EQ(g.referee.secondary_state(), SecondaryState::kCornerKick);
  EXPECT_EQ(g.referee.game_control_data().secondary_state_info[0], 7);
  g.to_normal_play();

  // team 1 wins the ball and scores again
  g.kick(3, -3.0, -3.0);
  g.kick(3, 6.0, -0.5);
  g.ball_to(7.3, -0.6);
  ASSERT_EQ(g.referee.score(1), 2);
  g.to_playing();
  g.kick(1, -0.5, 0.0);

  // far from the ball, robot 1 charges into robot 3: removal penalty
  set_pose(g.truth.robots[1], 3.0, 3.0);
  set_pose(g.truth.robots[3], 3.4, 3.0);
  g.truth.robots[1].trunk_velocity_mps = {0.6, 0.0, 0.0};
  g.walk_for(1.0);
  g.truth.robot_contacts = {{3, 1, {3.2, 3.0, 0.5}}};
  g.tick();
  g.truth.robot_contacts.clear();
  EXPECT_EQ(g.record(1).penalty, Penalty::kPhysicalContact);

  ASSERT_TRUE(g.play_on_until([&] { return g.referee.finished(); }, 600.0));
  EXPECT_EQ(g.truth.time_us, robots::from_seconds(602.0 + 10.0 + 2.0 + 600.0));

  // ---- the result
  EXPECT_EQ(g.referee.score(0), 1);
  EXPECT_EQ(g.referee.score(1), 2);
  EXPECT_EQ(g.referee.winner(), 1);
  const GameControlData d = g.referee.game_control_data();
  EXPECT_EQ(d.state, GameState::kFinished);
  EXPECT_EQ(d.teams[0].score, 1);
  EXPECT_EQ(d.teams[1].score, 2);

  // the log holds the decisions in order
  const std::vector<std::pair<EventKind, int>> expected = {
      {EventKind::kGoal, 0},        {EventKind::kIllegalPosition, 0}, {EventKind::kThrowIn, 0},
      {EventKind::kFallen, 1},      {EventKind::kPenalised, 1},       {EventKind::kUnpenalised, 1},
      {EventKind::kDroppedBall, -1}, {EventKind::kPeriod, -1},        {EventKind::kGoal, 1},
      {EventKind::kGoalKick, 1},    {EventKind::kCornerKick, 0},      {EventKind::kGoal, 1},
      {EventKind::kPushing, 0},     {EventKind::kPenalised, 0},       {EventKind::kPeriod, -1},
  };
  std::size_t next = 0;
  for (const Event& e : g.referee.events())
    if (next < expected.size() && e.kind == expected[next].first && e.team == expected[next].second) ++next;
  EXPECT_EQ(next, expected.size()) << "missing " << to_string(expected[std::min(next, expected.size() - 1)].first);
  EXPECT_EQ(g.referee.events().back().period, Period::kGameOver);
  EXPECT_NE(g.referee.events().back().reason.find("1:2"), std::string::npos);
  EXPECT_EQ(g.count(EventKind::kGoal), 3);
  EXPECT_EQ(g.count(EventKind::kDroppedBall), 1);

  // result.json material
  const nlohmann::json result = g.referee.results_json();
  EXPECT_EQ(result["score"], nlohmann::json({1, 2}));
  EXPECT_EQ(result["winner"], 1);
  EXPECT_TRUE(result["shootout_score"].is_null());
  EXPECT_EQ(result["robots"][2]["penalties"], 1);
  EXPECT_EQ(result["robots"][2]["penalised_s"], 30.0);
  EXPECT_EQ(result["robots"][1]["penalties"], 1);
  EXPECT_EQ(result["robots"][1]["goals"], 1);
  EXPECT_EQ(result["robots"][3]["goals"], 2);
  EXPECT_EQ(result["teams"][1]["penalties"], 1);
  EXPECT_EQ(result["event_counts"]["goal"], 3);
  EXPECT_EQ(result["event_counts"]["throw_in"], 1);

  std::ostringstream jsonl;
  write_events_jsonl(g.referee.events(), jsonl);
  std::istringstream lines(jsonl.str());
  std::string line;
  std::size_t count = 0;
  while (std::getline(lines, line)) {
    EXPECT_TRUE(nlohmann::json::parse(line).is_object());
    ++count;
  }
  EXPECT_EQ(count, g.referee.events().size());
}

}  // namespace
}  // namespace referee::testing
