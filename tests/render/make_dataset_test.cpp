// Runs build/bin/make_dataset as a user would.
#include "render/video_writer.h"
#include "tests/support/scratch_dir.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

using adultsim::test::ScratchDir;

namespace {

namespace fs = std::filesystem;

// runs the tool; returns its exit status and what it printed
std::pair<int, std::string> run(const std::string& args) {
  const ScratchDir log_dir("log");
  const fs::path log = log_dir / "output.txt";
  const int status =
      std::system((std::string(MAKE_DATASET_BINARY) + " " + args + " > " + log.string() + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text.str()};
}

std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    files[fs::relative(e.path(), dir).string()] = bytes.str();
  }
  return files;
}

TEST(MakeDataset, SameSeedGivesTheSameBytes) {
  const ScratchDir a("a"), b("b"), c("c");
  const std::string common = " --images 3 --width 80 --height 60 --ball-designs 0,3-4";
  ASSERT_EQ(run("--seed 5 --out " + a.string() + common).first, 0);
  ASSERT_EQ(run("--seed 5 --out " + b.string() + common).first, 0);
  ASSERT_EQ(run("--seed 6 --out " + c.string() + common).first, 0);
  const auto fa = contents(a), fb = contents(b), fc = contents(c);
  ASSERT_EQ(fa.size(), 3u * 3u + 2u) << "3 images, 6 label maps, annotations, dataset.json";
  EXPECT_EQ(fa, fb);
  EXPECT_NE(fa.at("images/000000.png"), fc.at("images/000000.png"));

  // the annotations describe what the label maps show
  std::ifstream lines(a / "annotations.jsonl");
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j.at("index"), n);
    EXPECT_EQ(j.at("width_px"), 80);
    const int design = j.at("ball_design");
    EXPECT_TRUE(design == 0 || design == 3 || design == 4) << design;
    EXPECT_EQ(j.at("camera").at("quaternion_wxyz").size(), 4u);
    const auto& objects = j.at("objects");
    ASSERT_GE(objects.size(), 6u) << "ball, four posts, the camera robot";
    EXPECT_EQ(objects[0].at("class"), "ball");
    const robots::CameraImage classes = render::read_png(a / j.at("class_map").get<std::string>());
    EXPECT_EQ(classes.width_px, 80);
    std::vector<int> count(256, 0);
    for (std::size_t p = 0; p < classes.rgb.size(); p += 3) ++count[classes.rgb[p]];
    for (int v = 6; v < 256; ++v) EXPECT_EQ(count[v], 0) << "class " << v;
    ++n;
  }
  EXPECT_EQ(n, 3);
}

TEST(MakeDataset, BadArgumentsAreNamed) {
  const ScratchDir dir("bad");
  const auto [status, text] = run("--seed 1 --images 1 --out " + dir.string() + " --ball-designs 2,99");
  EXPECT_EQ(status, 2);
  EXPECT_NE(text.find("99"), std::string::npos) << text;
  std::ofstream(dir / "render.yaml") << "lighting:\n  exposur: 1.2\n";
  const auto [status2, text2] =
      run("--seed 1 --images 1 --out " + dir.string() + " --config " + (dir / "render.yaml").string());
  EXPECT_EQ(status2, 2);
  EXPECT_NE(text2.find("lighting.exposur"), std::string::npos) << text2;
  EXPECT_NE(text2.find("render.yaml"), std::string::npos) << text2;
}

}  // namespace
