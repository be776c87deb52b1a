// Configuration (defaults from the rules, errors that name the key), internal faults, and the
// event log's JSON lines.

#include "referee/gc_udp.h"
#include "scripted_game.h"

#include <sstream>

namespace referee::testing {
namespace {

TEST(referee_config, DefaultsAreTheRules) {
  const RefereeConfig c;
  EXPECT_EQ(c.ready_duration_s, 45.0);
  EXPECT_EQ(c.set_duration_s, 5.0);
  EXPECT_EQ(c.half_duration_s, 600.0);
  EXPECT_EQ(c.extra_half_duration_s, 300.0);
  EXPECT_EQ(c.shootout_kicks, 5);
  EXPECT_EQ(c.shootout_trial_s, 60.0);
  EXPECT_EQ(c.ball_in_play_distance_m, 0.05);
  EXPECT_EQ(c.ball_in_play_timeout_s, 10.0);
  EXPECT_EQ(c.placement_s, 5.0);
  EXPECT_EQ(c.positioning_s, 15.0);
  EXPECT_EQ(c.ball_clearance_m, 1.0);
  EXPECT_EQ(c.opponent_distance_m, 1.5);
  EXPECT_EQ(c.goal_kick_spot, "centre_line");
  EXPECT_EQ(c.penalty_duration_s, 30.0);
  EXPECT_EQ(c.reentry_spacing_m, 1.0);
  EXPECT_EQ(c.fallen_timeout_s, 20.0);
  EXPECT_EQ(c.off_turf_timeout_s, 20.0);
  EXPECT_EQ(c.ball_holding_distance_m, 0.75);
  EXPECT_EQ(c.ball_holding_timeout_s, 5.0);
  EXPECT_EQ(c.pushing_contact_s, 1.0);
  EXPECT_EQ(c.pushing_window_s, 2.0);
  EXPECT_EQ(c.pushing_ball_vicinity_m, 2.0);
  EXPECT_EQ(c.pushing_distance_threshold_m, 0.1);
  EXPECT_EQ(c.charging_speed_mps, 0.2);
  EXPECT_EQ(c.charging_direction_deg, 30.0);
  EXPECT_EQ(c.charging_velocity_window_s, 1.0);
  EXPECT_EQ(c.stuck_timeout_s, 120.0);
  EXPECT_EQ(c.stuck_distance_m, 0.05);
  EXPECT_FALSE(c.knock_out);
  const GcUdpConfig udp;
  EXPECT_EQ(udp.destination_port, 3838);
  EXPECT_EQ(udp.listen_port, 3939);
}

RefereeConfig read_yaml(const std::string& yaml) {
  config::Layers layers;
  layers.merge(YAML::Load(yaml), "match.yaml");
  return config::read<RefereeConfig>(layers, "referee");
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const config::Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(referee_config, ReadsFromTheMatchFile) {
  const RefereeConfig c = read_yaml("referee: {ready_duration_s: 30, knock_out: true, goal_kick_spot: goal_area}");
  EXPECT_EQ(c.ready_duration_s, 30.0);
  EXPECT_TRUE(c.knock_out);
  EXPECT_EQ(c.goal_kick_spot, "goal_area");
  EXPECT_EQ(c.half_duration_s, 600.0);
}

TEST(referee_config, BadConfigNamesTheKey) {
  std::string e = error_of([] { read_yaml("referee: {ready_durations_s: 30}"); });
  EXPECT_NE(e.find("referee.ready_durations_s"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("match.yaml"), std::string::npos) << e;
  e = error_of([] { read_yaml("referee: {half_duration_s: -1}"); });
  EXPECT_NE(e.find("referee.half_duration_s"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  e = error_of([] { read_yaml("referee: {knock_out: maybe}"); });
  EXPECT_NE(e.find("referee.knock_out"), std::string::npos) << e;
  e = error_of([] { read_yaml("referee: {goal_kick_spot: penalty_mark}"); });
  EXPECT_NE(e.find("referee.goal_kick_spot"), std::string::npos) << e;
  EXPECT_NE(e.find("centre_line"), std::string::npos) << e;
  e = error_of([] { read_yaml("referee: {shootout_kicks: 2.5}"); });
  EXPECT_NE(e.find("referee.shootout_kicks"), std::string::npos) << e;
}

TEST(referee_config, InconsistentValuesNameTheKey) {
  RefereeConfig c;
  c.pushing_contact_s = 2.0;
  c.pushing_window_s = 2.0;
  std::string e = error_of([&] { validate(c); });
  EXPECT_NE(e.find("referee.pushing_contact_s"), std::string::npos) << e;
  e = error_of([&] { Referee(c, robots::FieldSpec{}, two_vs_two()); });
  EXPECT_NE(e.find("referee.pushing_contact_s"), std::string::npos) << e;
  c = RefereeConfig{};
  c.foul_ball_distance_m = 3.0;
  e = error_of([&] { validate(c, "match.referee"); });
  EXPECT_NE(e.find("match.referee.foul_ball_distance_m"), std::string::npos) << e;
}

TEST(referee_config, EffectiveConfigurationIsWritten) {
  RefereeConfig c;
  c.ready_duration_s = 12.5;
  const YAML::Node out = config::to_yaml(c);
  EXPECT_EQ(out["ready_duration_s"].as<double>(), 12.5);
  EXPECT_EQ(out["goal_kick_spot"].as<std::string>(), "centre_line");
  // and reads back to the same values
  config::Layers layers;
  layers.merge(out, "effective");
  EXPECT_EQ(config::read<RefereeConfig>(layers, "").ready_duration_s, 12.5);
}

std::string fault_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Fault& e) {
    return e.what();
  }
  return "no fault";
}

TEST(referee_config, BadSetupIsAFault) {
  MatchSetup s = two_vs_two();
  s.teams[1].team_number = 7;
  EXPECT_NE(fault_of([&] { Referee(RefereeConfig{}, robots::FieldSpec{}, s); }).find("team number 7"),
            std::string::npos);
  s = two_vs_two();
  s.players_per_team = 12;
  EXPECT_NE(fault_of([&] { Referee(RefereeConfig{}, robots::FieldSpec{}, s); }).find("players_per_team"),
            std::string::npos);
  s = two_vs_two();
  s.teams[1].colour = TeamColour::kBlue;
  EXPECT_NE(fault_of([&] { Referee(RefereeConfig{}, robots::FieldSpec{}, s); }).find("blue"), std::string::npos);
  s = two_vs_two();
  s.teams[0].team_number = kDroppedBallTeam;
  EXPECT_NE(fault_of([&] { Referee(RefereeConfig{}, robots::FieldSpec{}, s); }).find("reserved"), std::string::npos);
}

TEST(referee_config, InconsistentSnapshotsAreFaults) {
  {
    ScriptedGame g;
    g.truth.robots[3].player = 1;  // two team-1 robots with player number 1
    EXPECT_NE(fault_of([&] { g.tick(); }).find("two robots with player number 1"), std::string::npos);
  }
  {
    ScriptedGame g;
    g.truth.robots[0].player = 3;
    EXPECT_NE(fault_of([&] { g.tick(); }).find("player number 3"), std::string::npos);
  }
  {
    ScriptedGame g;
    g.tick();
    g.truth.robots.pop_back();
    EXPECT_NE(fault_of([&] { g.tick(); }).find("3 robots"), std::string::npos);
  }
  {
    ScriptedGame g;
    g.tick();
    std::swap(g.truth.robots[0], g.truth.robots[2]);
    EXPECT_NE(fault_of([&] { g.tick(); }).find("robot 0 was team 0"), std::string::npos);
  }
  {
    ScriptedGame g;
    g.run_for(1.0);
    g.truth.time_us -= 2 * kTickUs;
    EXPECT_NE(fault_of([&] { g.referee.step(g.truth); }).find("time went backwards"), std::string::npos);
  }
  {
    ScriptedGame g;
    g.tick();
    g.truth.ball.position_m.x() = std::nan("");
    EXPECT_NE(fault_of([&] { g.tick(); }).find("not finite"), std::string::npos);
  }
  {
    ScriptedGame g;
    g.tick();
    g.truth.robot_contacts = {{1, 4, Eigen::Vector3d::Zero()}};
    EXPECT_NE(fault_of([&] { g.tick(); }).find("robots 1 and 4"), std::string::npos);
  }
}

TEST(referee_config, EventsAreWrittenAsJsonLines) {
  ScriptedGame g;
  g.to_live_ball(1.0, 1.0);
  std::ostringstream out;
  write_events_jsonl(g.referee.events(), out);
  std::istringstream in(out.str());
  std::string line;
  std::vector<nlohmann::json> lines;
  while (std::getline(in, line)) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), g.referee.events().size());
  ASSERT_GE(lines.size(), 5u);
  EXPECT_EQ(lines[0]["kind"], "period");
  EXPECT_EQ(lines[0]["reason"], "first half");
  EXPECT_EQ(lines[0]["time_us"], 0);
  const nlohmann::json& kick_off = lines[3];
  EXPECT_EQ(kick_off["kind"], "kick_off");
  EXPECT_EQ(kick_off["team"], 0);
  EXPECT_EQ(kick_off["state"], "ready");
  EXPECT_EQ(kick_off["time_us"], 2'000'000);
  EXPECT_EQ(kick_off["time_s"], 2.0);
  EXPECT_EQ(kick_off["secs_remaining"], 600);
  EXPECT_TRUE(kick_off["robot"].is_null());
  EXPECT_EQ(lines.back()["kind"], "ball_in_play");
  const std::map<std::string, int> counts = g.referee.event_counts();
  EXPECT_EQ(counts.at("state"), 4);  // initial, ready, set, playing
  EXPECT_EQ(counts.at("ball_in_play"), 1);
}

}  // namespace
}  // namespace referee::testing
