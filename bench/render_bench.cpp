// bench_render: time per camera frame for a game scene with four robots, one Renderer on one
// thread (llvmpipe's own rasteriser threads: LP_NUM_THREADS, default all cores; set it to 0
// to keep all the work on this thread).
//
//   build/bin/bench_render [--frames N]
#include "render/renderer.h"
#include "render/scene.h"
#include "robots/model/robot_model.h"
#include "world/world.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <vector>

namespace {

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct Timing {
  double wall_median_ms;
  double wall_min_ms;
  double cpu_mean_ms;
};

Timing time_frames(int frames, const std::function<void()>& frame) {
  for (int i = 0; i < 10; ++i) frame();  // shader variants compile on first use
  std::vector<double> wall;
  const double cpu0 = cpu_ms();
  for (int i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    frame();
    wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  const double cpu = (cpu_ms() - cpu0) / frames;
  std::sort(wall.begin(), wall.end());
  return {wall[wall.size() / 2], wall.front(), cpu};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_render: camera frame times for a four-robot game scene"};
  int frames = 200;
  app.add_option("--frames", frames, "frames per measurement")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  const auto model = std::make_shared<const robots::RobotModel>(
      robots::RobotModel::load("nimbro_op2x", robots::RobotModel::default_robots_dir()));
  world::World w(world::WorldSpec{}, 1);
  w.add_robot(model, 0, 1, {-3.0, 0.0, 0.0, 0.0});
  w.add_robot(model, 0, 2, {-1.5, 1.2, -0.3, 0.0});
  w.add_robot(model, 1, 1, {0.5, -0.4, M_PI, 0.0});
  w.add_robot(model, 1, 2, {3.0, 1.0, M_PI, 0.0});
  w.place_ball({-1.2, -0.3, 0.1125});
  // robot 0 looks down the field at the ball and the others, head pitched as when tracking
  std::vector<double> q = model->standing_pose_rad();
  q[model->actuated_index(model->joint_index("head_pitch"))] = 0.3;
  w.set_robot_state(0, w.ground_truth().robots[0].X_FieldTrunk, q);
  const world::GroundTruth truth = w.ground_truth();

  const auto t0 = std::chrono::steady_clock::now();
  const auto assets = render::build_assets(world::WorldSpec{}.field, {model}, render::RenderConfig{}, 1);
  const double assets_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  render::Renderer renderer;
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::printf("bench_render: %s; LP_NUM_THREADS=%s; %d frames per line\n", renderer.gl_description().c_str(),
              threads ? threads : "(unset: all cores)", frames);
  std::printf("build_assets (once per match, all %d ball designs): %.1f ms\n",
              static_cast<int>(assets->ball_textures.size()), assets_ms);

  const Timing scene_timing = time_frames(frames, [&] { render::build_scene(assets, truth); });
  std::printf("build_scene: %.3f ms\n", scene_timing.wall_median_ms);
  const render::Scene scene = render::build_scene(assets, truth);
  // vertex work scales with the triangles drawn: what each mesh of the scene brings
  std::size_t triangles = 0;
  std::printf("triangles per mesh (all instances, before culling):");
  std::vector<std::size_t> per_mesh(assets->meshes.size(), 0);
  for (const render::Instance& i : scene.instances) {
    const auto mesh = static_cast<std::size_t>(i.mesh);
    per_mesh[mesh] += assets->meshes[mesh].triangle_count();
  }
  for (std::size_t k = 0; k < per_mesh.size(); ++k) {
    if (per_mesh[k] == 0) continue;
    triangles += per_mesh[k];
    std::printf(" %s %zu;", assets->meshes[k].name.c_str(), per_mesh[k]);
  }
  std::printf(" total %zu\n", triangles);
  render::Sensor sensor;
  sensor.noise_seed = 1;

  std::printf("%-28s %12s %12s %12s\n", "frame", "wall median", "wall min", "cpu mean");
  for (const auto& [width, height] : {std::pair{320, 240}, std::pair{640, 480}}) {
    robots::CameraParams params = model->camera();
    params.width_px = width;
    params.height_px = height;
    render::Camera camera = render::head_camera(*model, 0);
    camera.model = render::CameraModel::from_params(params);
    const Eigen::Isometry3d X_FieldCamera = render::camera_pose(camera, truth);
    for (const auto passes : {render::Passes::ColourAndLabels, render::Passes::Colour}) {
      const Timing t = time_frames(frames, [&] { renderer.render(scene, camera, X_FieldCamera, sensor, passes); });
      char name[64];
      std::snprintf(name, sizeof name, "%dx%d %s", width, height,
                    passes == render::Passes::Colour ? "colour" : "colour+labels");
      std::printf("%-28s %9.2f ms %9.2f ms %9.2f ms\n", name, t.wall_median_ms, t.wall_min_ms, t.cpu_mean_ms);
    }
  }
  const render::Camera overview = render::overview_camera({});
  const Timing t = time_frames(
      frames / 4 + 1, [&] { renderer.render(scene, overview, overview.X_LinkCamera, sensor, render::Passes::Colour); });
  std::printf("%-28s %9.2f ms %9.2f ms %9.2f ms\n", "overview 960x540 colour", t.wall_median_ms, t.wall_min_ms,
              t.cpu_mean_ms);
  std::printf("(cpu mean counts every thread of the process, llvmpipe's included)\n");
  return 0;
}
