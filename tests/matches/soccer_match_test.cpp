// Refereed 2 vs 2 games of the soccer software with oracle perception, short enough for ctest.
#include "agent/localization/localization_log.h"
#include "matches/match_config.h"
#include "matches/runner.h"
#include "robots/model/robot_model.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/telemetry_csv.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using adultsim::test::ScratchDir;
using adultsim::test::TelemetryCsv;

namespace {

namespace fs = std::filesystem;

const fs::path kOracle = fs::path(ADULTSIM_DATA_DIR) / "matches/2v2_oracle.yaml";
const fs::path kVsBaseline = fs::path(ADULTSIM_DATA_DIR) / "matches/2v2_vs_baseline.yaml";

// a short game: 1 s INITIAL, 9 s READY (the robots walk in from the touch lines), 2 s SET, then play
matches::Overrides short_game(double duration_s) {
  matches::Overrides o;
  o.duration_s = duration_s;
  o.set = {"referee.rules.initial_duration_s=1", "referee.rules.ready_duration_s=9", "referee.rules.set_duration_s=2"};
  return o;
}

nlohmann::json run(const fs::path& file, const matches::Overrides& o, const fs::path& out, int threads = 1) {
  matches::RunOptions options{file, out, robots::RobotModel::default_robots_dir(), false, threads, {}};
  return matches::run_match(matches::load_match(file, o), options);
}

// the result without what depends on the wall clock
nlohmann::json without_wall_time(nlohmann::json r) {
  r.erase("wall_time_s");
  r.erase("real_time_factor");
  r.erase("time_profile_s");
  r.erase("match_file");
  return r;
}

TEST(SoccerMatch, ShortOracleGameIsPlayedWalkedAndRepeatsBitForBit) {
  const nlohmann::json a = run(kOracle, short_game(13.0), ScratchDir("a"));
  // the control ticks run beside the physics steps on a second thread: the same game
  const nlohmann::json b = run(kOracle, short_game(13.0), ScratchDir("b"), 2);
  EXPECT_EQ(without_wall_time(a).dump(), without_wall_time(b).dump());

  ASSERT_EQ(a["robots"].size(), 4u);
  double distance_m = 0.0;
  for (const auto& r : a["robots"]) {
    EXPECT_EQ(r["controller"], "soccer");
    for (const char* key :
         {"goals", "kicks", "falls", "penalties", "distance_m", "localization_error_median_m", "localization_mirrored_share"})
      EXPECT_TRUE(r.contains(key)) << key;
    EXPECT_EQ(r["localization_mirrored_share"].get<double>(), 0.0) << "a short game from the touch lines";
    EXPECT_GT(r["team_messages_sent"].get<int>(), 10);
    distance_m += r["distance_m"].get<double>();
  }
  // in READY every robot walks from the touch line towards its kick-off position
  EXPECT_GT(distance_m, 4.0);
  for (const char* part : {"physics", "agent", "agent_cpu", "perception_oracle", "render", "network", "referee"})
    EXPECT_TRUE(a["time_profile_s"].contains(part)) << part;
  EXPECT_EQ(a["game"]["period"], "first_half");
}

// At half time the teams change ends and the handlers stand the robots on the touch lines of the
// half they now defend, where the robot software expects them in INITIAL.
TEST(SoccerMatch, TheSecondHalfStartsFromTheTouchLinesOfTheOtherHalf) {
  matches::Overrides o = short_game(14.5);
  o.set.insert(o.set.end(), {"referee.rules.ready_duration_s=6", "referee.rules.half_duration_s=10",
                             "referee.rules.half_time_break_s=2", "telemetry.enabled=true", "telemetry.robot=0"});
  const ScratchDir out("halves");
  const nlohmann::json r = run(kOracle, o, out);
  ASSERT_EQ(r["game"]["period"], "second_half");
  std::ifstream csv(out / "telemetry.csv");
  std::string header, line, last;
  std::getline(csv, header);
  while (std::getline(csv, line)) last = line;
  ASSERT_FALSE(last.empty());
  // t_s, true_com_x_m, true_com_y_m lead the row; the match file enters robot 0 at (-1.0, 4.5)
  std::stringstream row(last);
  std::string t, x, y;
  std::getline(row, t, ',');
  std::getline(row, x, ',');
  std::getline(row, y, ',');
  EXPECT_NEAR(std::stod(x), 1.0, 0.3);
  EXPECT_NEAR(std::stod(y), -4.5, 0.3);
}

TEST(SoccerMatch, BaselineTeamPlaysToo) {
  const nlohmann::json r = run(kVsBaseline, short_game(12.0), ScratchDir("baseline"));
  ASSERT_EQ(r["robots"].size(), 4u);
  EXPECT_EQ(r["robots"][0]["behaviour"], "force_field");
  EXPECT_EQ(r["robots"][2]["behaviour"], "baseline");
  EXPECT_GT(r["robots"][2]["distance_m"].get<double>() + r["robots"][3]["distance_m"].get<double>(), 2.0);
}

// Localization logs replay to the game's own figures, and writing them changes nothing.
TEST(SoccerMatch, LocalizationLogsReplayToTheGamesFigures) {
  const matches::Overrides plain = short_game(20.0);
  matches::Overrides logged = plain;
  logged.set.push_back("telemetry.localization_logs=true");
  const ScratchDir out("logs");
  const nlohmann::json with_logs = run(kOracle, logged, out);
  EXPECT_EQ(without_wall_time(with_logs).dump(), without_wall_time(run(kOracle, plain, ScratchDir("plain"))).dump());
  for (const auto& r : with_logs["robots"]) {
    const fs::path file = out / ("localization_" + r["id"].get<std::string>() + ".log");
    ASSERT_TRUE(fs::exists(file)) << file;
    const agent::LocalizationLog log = agent::read_localization_log(file);
    const agent::ReplayResult replayed = agent::replay(log, log.header.params);
    ASSERT_GE(replayed.errors_m.size(), 5u) << "a sample a second in play";
    EXPECT_EQ(replayed.errors_m.size(), r["localization_samples"].get<std::size_t>());
    EXPECT_EQ(replayed.median_error_m(), r["localization_error_median_m"].get<double>()) << r["id"];
  }
}

void expect_rejected(const fs::path& file, const std::string& assignment, const std::vector<std::string>& words) {
  matches::Overrides o;
  o.set = {assignment};
  try {
    matches::load_match(file, o);
    ADD_FAILURE() << assignment << " was accepted";
  } catch (const config::Error& e) {
    for (const auto& w : words) EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what() << " lacks " << w;
  }
}

TEST(SoccerMatch, BadPerceptionOrBehaviourFailsAtLoadNamingTheKey) {
  expect_rejected(kOracle, "teams[0].players[1].perception=camera", {"teams[0].players[1].perception", "camera"});
  expect_rejected(kOracle, "teams[1].players[0].behaviour=chase", {"teams[1].players[0].behaviour", "chase"});
  expect_rejected(kOracle, "teams[1].players[1].soccer.behaviour=baseline",
                  {"teams[1].players[1].soccer.behaviour", "teams[1].players[1].behaviour"});
}

TEST(SoccerMatch, TelemetryOfASoccerPlayerHasItsMotionSignalsToo) {
  const ScratchDir out("telemetry");
  matches::Overrides o;
  o.duration_s = 0.5;
  o.set = {"telemetry.enabled=true", "telemetry.robot=1"};
  run(kVsBaseline, o, out);
  const TelemetryCsv csv = TelemetryCsv::read(out / "telemetry.csv");
  for (const char* column : {"est_x_m", "command_x", "activity", "est_pitch_rad", "plan_step_x_m", "motion_activity",
                             "true_nearest_robot_x_m", "true_nearest_robot_y_m", "nearest_obstacle_x_m", "obstacles",
                             "true_robot_contact_z_m", "true_touching_ball", "kick_request", "kick_direction_rad"})
    EXPECT_NO_THROW(csv.column(column)) << column;
  const std::size_t nearest_x = csv.column("true_nearest_robot_x_m"), nearest_y = csv.column("true_nearest_robot_y_m");
  const std::size_t contact_z = csv.column("true_robot_contact_z_m"), touching = csv.column("true_touching_ball");
  int rows = 0;
  for (const auto& values : csv.rows) {
    ASSERT_EQ(values.size(), csv.names.size());
    // the robots stand apart on the touch lines: the nearest is a real robot, not the robot itself
    const double nearest_m = std::hypot(values[nearest_x], values[nearest_y]);
    EXPECT_GT(nearest_m, 0.5);
    EXPECT_LT(nearest_m, 15.0);
    // apart, it touches neither another robot nor the ball in the centre circle
    EXPECT_TRUE(std::isnan(values[contact_z]));
    EXPECT_EQ(values[touching], 0.0);
    ++rows;
  }
  EXPECT_GE(rows, 40) << "a row per control tick";
}

TEST(SoccerMatch, EffectiveConfigurationIsAValidMatchFile) {
  const ScratchDir out("config");
  matches::Overrides o;
  o.duration_s = 0.1;
  run(kVsBaseline, o, out);
  const matches::MatchConfig reloaded = matches::load_match(out / "config.yaml", {});
  EXPECT_EQ(reloaded.teams[1].players[0].behaviour, "baseline");
  EXPECT_EQ(reloaded.teams[1].players[0].soccer.behaviour, "baseline");
  EXPECT_EQ(reloaded.teams[1].players[1].soccer.player_number, 2);
  EXPECT_EQ(reloaded.teams[1].players[1].soccer.team_number, 2);
}

}  // namespace
