// Runs build/bin/localization_replay on a log as a user would.
#include "agent/localization/localization_log.h"

#include "tests/agent/localization/synthetic_percepts.h"
#include "tests/support/scratch_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

using adultsim::test::ScratchDir;

namespace agent {
namespace {

// a robot standing at its initial placement for 5 s, sampled once a second
void write_log(const std::filesystem::path& file) {
  const robots::FieldSpec field;
  FieldLocalization probe(field, {}, robots::Random(1, "probe"));
  const Pose2 truth = probe.initial_placement_poses()[0];
  LocalizationLogWriter log(file, {3, "team1_player1/localization", field, {}});
  robots::Random random(2, "percepts");
  for (int tick = 1; tick <= 500; ++tick) {
    const robots::TimeUs t_us = tick * 10'000;
    log.predict(Pose2(), t_us);
    if (tick % 3 == 0) log.update(testing::synthetic_percepts(field, truth, t_us, random), {});
    if (tick % 100 == 0) log.truth(t_us, truth);
  }
  log.flush();
}

std::pair<int, std::string> run(const std::string& args, const ScratchDir& dir) {
  const std::filesystem::path out = dir / "output.txt";
  const int status = std::system((std::string(REPLAY_BINARY) + " " + args + " > " + out.string() + " 2>&1").c_str());
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

TEST(LocalizationReplay, PrintsTheFiguresOfEachLog) {
  const ScratchDir dir;
  write_log(dir / "localization_team1_player1.log");
  const auto [status, text] = run((dir / "localization_team1_player1.log").string() + " --json " + (dir / "r.json").string() +
                                      " --set particle_count=100 --stream-suffix /b --trace " + dir.string(),
                                  dir);
  ASSERT_EQ(status, 0) << text;
  EXPECT_NE(text.find("localization_team1_player1.log"), std::string::npos) << text;
  std::ifstream json(dir / "r.json");
  std::stringstream body;
  body << json.rdbuf();
  EXPECT_NE(body.str().find("\"samples\": 5"), std::string::npos) << body.str();
  // the trace: a row per camera frame and per truth sample
  std::ifstream trace(dir / "localization_team1_player1.csv");
  std::string header;
  std::getline(trace, header);
  EXPECT_NE(header.find(",anchored,"), std::string::npos) << header;
  EXPECT_NE(header.find(",own_half,teammate_ball,teammate_ball_anchored,"), std::string::npos) << header;
  int frames = 0, truths = 0;
  for (std::string line; std::getline(trace, line);) {
    frames += line.find(",frame,") != std::string::npos;
    truths += line.find(",truth,") != std::string::npos;
  }
  EXPECT_EQ(frames, 166);
  EXPECT_EQ(truths, 5);
}

TEST(LocalizationReplay, BadKeysAndFilesFailNamingThem) {
  const ScratchDir dir;
  write_log(dir / "a.log");
  auto [status, text] = run((dir / "a.log").string() + " --set circle_wieght=3", dir);
  EXPECT_EQ(status, 2);
  EXPECT_NE(text.find("circle_wieght"), std::string::npos) << text;
  std::ofstream(dir / "b.log") << "not a log";
  std::tie(status, text) = run((dir / "a.log").string() + " " + (dir / "b.log").string(), dir);
  EXPECT_EQ(status, 2);
  EXPECT_NE(text.find("b.log: byte 0"), std::string::npos) << text;
}

}  // namespace
}  // namespace agent
