// Vision perception in matches: rendered head cameras through each robot's vision network, on
// worker threads. A short game gives the same result on one and on two threads and its robots
// see the ball; a robot's percepts put the ball where it is; start-up errors (model, OpenGL,
// video file) name what is wrong; --video writes the overview camera.
#include "matches/camera_pipeline.h"
#include "matches/match_config.h"
#include "matches/runner.h"
#include "matches/soccer_controller.h"
#include "referee/protocol/game_control_data.h"
#include "robots/model/robot_model.h"
#include "world/world.h"
#include "tests/support/scratch_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

using adultsim::test::ScratchDir;

namespace {

namespace fs = std::filesystem;

const fs::path k2v2 = fs::path(ADULTSIM_DATA_DIR) / "matches/2v2.yaml";
const fs::path kStand = fs::path(ADULTSIM_DATA_DIR) / "matches/scenarios/stand.yaml";

nlohmann::json run(const fs::path& file, const matches::Overrides& o, const fs::path& out, int threads,
                   const fs::path& video = {}) {
  matches::RunOptions options{file, out, robots::RobotModel::default_robots_dir(), false, threads, video};
  return matches::run_match(matches::load_match(file, o), options);
}

nlohmann::json without_wall_time(nlohmann::json r) {
  r.erase("wall_time_s");
  r.erase("real_time_factor");
  r.erase("time_profile_s");
  return r;
}

TEST(VisionMatch, ShortGameIsTheSameOnOneAndTwoThreadsAndSeesTheBall) {
  matches::Overrides o;
  o.duration_s = 3.0;
  // the robots walk in from the touch lines after 1 s
  o.set = {"referee.rules.initial_duration_s=1"};
  const nlohmann::json one = run(k2v2, o, ScratchDir("one"), 1);
  const nlohmann::json two = run(k2v2, o, ScratchDir("two"), 2);
  EXPECT_EQ(without_wall_time(one).dump(2), without_wall_time(two).dump(2));

  ASSERT_EQ(one["robots"].size(), 4u);
  int frames_with_ball = 0;
  for (const auto& r : one["robots"]) {
    EXPECT_EQ(r["perception"], "vision");
    // 30 Hz from each camera's phase on, delivered 40 ms after exposure
    EXPECT_GE(r["percept_frames"].get<int>(), 85) << r["id"];
    EXPECT_LE(r["percept_frames"].get<int>(), 90) << r["id"];
    frames_with_ball += r["percept_frames_with_ball"].get<int>();
  }
  // the ball lies at the centre, 4.6 m from each robot at its touch line
  EXPECT_GT(frames_with_ball, 60);
  for (const char* part : {"render", "network"}) EXPECT_GT(one["time_profile_s"][part].get<double>(), 0.0) << part;
}

// one robot standing 1.8 m behind the ball, head pitched down; its own percepts, from its own
// camera pose estimate (encoders and attitude), against the truth
TEST(VisionMatch, PerceptsPutTheBallWhereItIs) {
  const auto model = std::make_shared<const robots::RobotModel>(
      robots::RobotModel::load("nimbro_op2x", robots::RobotModel::default_robots_dir()));
  matches::MatchConfig match;
  world::World world(match.world, 1);
  world.add_robot(model, 0, 1, {-3.0, 0.0, 0.0, 0.0});
  const Eigen::Vector3d ball_m(-1.2, 0.3, match.world.ball.radius_m);
  world.place_ball(ball_m);
  matches::PlayerConfig player;
  player.controller = "soccer";
  player.head.min_pitch_rad = 0.4;  // looks down at the ground in front, wherever the behaviour looks
  matches::SoccerController robot(*model, match.world.field, player, 1);
  ASSERT_TRUE(robot.has_vision());
  // INITIAL: the robot stands still
  referee::GameControlData game;
  game.players_per_team = 1;
  game.teams[0].team_number = 1;
  game.teams[1].team_number = 2;
  robot.game_controller_packet(referee::encode(game));

  matches::Renderers renderers(2);
  const auto assets = render::build_assets(match.world.field, {model}, match.render, 1);
  matches::CameraPipeline camera(*model, 0, player.vision, 5, 0, assets, &renderers, &robot);
  matches::WorkerPool pool(
      2, [&](int k) { renderers[k] = std::make_unique<render::Renderer>(); }, [&](int k) { renderers[k].reset(); });
  matches::CameraCosts costs;
  int checked = 0;  // ticks with a ball in the newest percepts
  while (world.time_us() < 1'500'000) {
    if (world.time_us() % match.agent_period_us == 0) {
      camera.deliver(world.time_us(), pool, &costs);
      world.command(0, robot.tick(world.time_us(), world.joint_sensors(0), world.imu(0)));
      const agent::VisionPercepts& p = robot.latest_percepts();
      // after the start: the attitude estimate has settled
      if (p.valid && p.stamp_us > 500'000 && !p.balls.empty()) {
        const world::GroundTruthRobot& me = world.ground_truth().robots[0];
        const Eigen::Vector2d trunk_m = me.X_FieldTrunk.translation().head<2>();
        const Eigen::Vector2d ball_robot_m = Eigen::Rotation2Dd(-world::heading_rad(me.X_FieldTrunk)) *
                                             (ball_m.head<2>() - trunk_m);
        // standing still (INITIAL) the attitude estimate is good to about 0.01 rad: 1.5 cm at 1.7 m
        EXPECT_LT((p.balls.front().position_m - ball_robot_m).norm(), 0.05)
            << "at " << p.balls.front().position_m.transpose() << ", truth " << ball_robot_m.transpose();
        ++checked;
      }
    }
    if (camera.frame_due(world.time_us()))
      camera.expose(std::make_shared<const world::GroundTruth>(world.ground_truth()), pool);
    world.step();
  }
  EXPECT_GT(checked, 30);
  EXPECT_GT(costs.render_cpu_s, 0.0);
}

TEST(VisionMatch, AMissingModelFailsAtStartUpNamingTheKey) {
  matches::Overrides o;
  o.set = {"teams[1].players[0].vision.network.model_file=no_such_model.onnx"};
  const ScratchDir out("model");
  try {
    run(k2v2, o, out, 1);
    FAIL() << "expected a start-up error";
  } catch (const config::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("2v2.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("teams[1].players[0].vision.network.model_file"), std::string::npos) << what;
    EXPECT_NE(what.find("no_such_model.onnx"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(out / "result.json"));
}

TEST(VisionMatch, NoOpenGlContextFailsAtStartUpNamingTheKey) {
  // a driver OSMesa cannot render with stands in for a machine without a usable one
  ::setenv("GALLIUM_DRIVER", "no_such_driver", 1);
  matches::Overrides o;
  const ScratchDir out("gl");
  std::string what;
  try {
    run(k2v2, o, out, 2);
  } catch (const config::Error& e) {
    what = e.what();
  }
  ::unsetenv("GALLIUM_DRIVER");
  EXPECT_NE(what.find("teams[0].players[0].perception"), std::string::npos) << what;
  EXPECT_NE(what.find("OpenGL"), std::string::npos) << what;
  EXPECT_FALSE(fs::exists(out / "result.json"));
}

TEST(VisionMatch, VideoOfTheOverviewCamera) {
  matches::Overrides o;
  o.duration_s = 1.0;
  o.set = {"video.width_px=320", "video.height_px=180"};
  const ScratchDir out("video");
  run(kStand, o, out, 2, out / "match.mp4");
  ASSERT_TRUE(fs::exists(out / "match.mp4"));
  EXPECT_GT(fs::file_size(out / "match.mp4"), 1000u);
}

TEST(VisionMatch, AVideoPathThatCannotBeWrittenFailsAtStartUp) {
  matches::Overrides o;
  o.duration_s = 1.0;
  const ScratchDir out("bad_video");
  try {
    run(kStand, o, out, 1, "/no/such/folder/match.mp4");
    FAIL() << "expected a start-up error";
  } catch (const config::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--video /no/such/folder/match.mp4"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(out / "result.json"));
}

}  // namespace
