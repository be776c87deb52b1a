// vision_eval: the robot's vision on a held-out set of rendered frames, against ground truth.
//
//   vision_eval --seed S --images N --out FILE.json [--model FILE.onnx] [--ball-designs 4,7,11]
//               [--set key=value]... [--robot nimbro_op2x] [--dump DIR --dump-images K]
//
// Renders N random game scenes (tools/dataset's SceneSampler: that seed, by default only the
// ball designs held out of training), runs agent::Vision on each colour image with the true
// camera pose (so that positions come out in the field frame) and writes detection, projection
// and segmentation figures and the per-frame cost on one thread (llvmpipe with LP_NUM_THREADS=0,
// OpenCV with one thread). What counts as visible, matched and so on: docs/vision.md.
// --dump writes the first K frames with the detections drawn (DIR/NNNNNN.png): ground truth in
// green, balls red, goalposts blue, robots yellow, line cells white, the field boundary cyan.
#include "agent/vision/vision.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "robots/config/config.h"
#include "robots/random/random.h"
#include "robots/stats/median.h"
#include "tools/dataset/scene_sampler.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// the timed frame's supersampling: a match camera's, unless its match file sets another
const double kMatchSupersampling = render::CameraConfig{}.supersampling;

// which ground-truth objects the recalls count, and how near a detection must come
struct Criteria {
  int ball_min_visible_px = 6;
  int goalpost_min_visible_px = 20;
  int robot_min_visible_px = 40;
  double max_occluded_fraction = 0.5;
  int keypoint_support_px = 4;
  double ball_min_tolerance_px = 4.0;
  double ball_tolerance_radii = 0.6;
  double goalpost_tolerance_px = 8.0;
  double robot_tolerance_px = 12.0;
  // robots on the ground, as obstacle avoidance uses them: a percept within this of a robot's
  // ground point (between its feet) is on it, and a robot this near counts, feet in view or not
  double robot_ground_tolerance_m = 0.5;
  double robot_near_range_m = 2.0;
  double line_fraction = 0.2;
};

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CPU time of the calling thread: on a machine shared with other jobs it shows what a frame
// costs without the time the thread waited for a core
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double ratio(int a, int b) { return b > 0 ? static_cast<double>(a) / b : std::nan(""); }

json number_or_null(double x) { return std::isfinite(x) ? json(std::round(x * 1e4) / 1e4) : json(nullptr); }

// "0,2,5-7" -> {0, 2, 5, 6, 7}
// whether instance `instance` shows within `radius` pixels of uv (the key point is not hidden)
bool supported(const render::LabelImage& labels, int instance, const Eigen::Vector2d& uv, int radius) {
  const int u = static_cast<int>(uv.x()), v = static_cast<int>(uv.y());
  for (int y = std::max(0, v - radius); y <= std::min(labels.height_px - 1, v + radius); ++y)
    for (int x = std::max(0, u - radius); x <= std::min(labels.width_px - 1, u + radius); ++x)
      if (labels.instance_at(x, y) == instance) return true;
  return false;
}

// the label image as the network's segmentation target at its resolution (as tools/vision/data.py)
std::vector<std::uint8_t> segment_target(const render::LabelImage& labels, int width, int height,
                                         double line_fraction) {
  std::array<cv::Mat, 3> fractions;
  for (int c = 0; c < 3; ++c) {
    cv::Mat one_hot(labels.height_px, labels.width_px, CV_32F);
    for (int y = 0; y < labels.height_px; ++y)
      for (int x = 0; x < labels.width_px; ++x) {
        const int k = static_cast<int>(labels.at(x, y));
        one_hot.at<float>(y, x) = (c == 0 ? (k == 0 || k >= 3) : k == c) ? 1.0f : 0.0f;
      }
    cv::resize(one_hot, fractions[c], cv::Size(width, height), 0.0, 0.0, cv::INTER_AREA);
  }
  std::vector<std::uint8_t> target(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float background = fractions[0].at<float>(y, x), field = fractions[1].at<float>(y, x);
      std::uint8_t c = field > background ? 1 : 0;
      if (fractions[2].at<float>(y, x) >= line_fraction) c = 2;
      target[static_cast<std::size_t>(y) * width + x] = c;
    }
  return target;
}

struct IoU {
  long long intersection = 0;
  long long union_ = 0;
  void add(bool predicted, bool truth) {
    intersection += predicted && truth;
    union_ += predicted || truth;
  }
  double value() const { return union_ > 0 ? static_cast<double>(intersection) / union_ : std::nan(""); }
};

// the frame as BGR with ground truth and detections drawn on it
cv::Mat annotated(const robots::CameraImage& image, const render::Frame& truth, const agent::VisionDebug& debug,
                  int camera_robot) {
  cv::Mat rgb(image.height_px, image.width_px, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  const auto pt = [](const Eigen::Vector2d& p) { return cv::Point2d(p.x(), p.y()); };
  for (const Eigen::Vector2d& p : debug.line_px) cv::circle(bgr, pt(p), 1, cv::Scalar(255, 255, 255), cv::FILLED);
  for (const Eigen::Vector2d& p : debug.boundary_px) cv::circle(bgr, pt(p), 1, cv::Scalar(255, 255, 0), cv::FILLED);
  for (const render::ObjectLabel& o : truth.objects) {
    if (o.visible_px == 0 || (o.label == render::LabelClass::Robot && o.robot == camera_robot)) continue;
    const auto& key = o.label == render::LabelClass::Ball ? o.centre_px : o.ground_px;
    if (key) cv::circle(bgr, pt(*key), 6, cv::Scalar(0, 255, 0), 1);
  }
  const std::array<cv::Scalar, agent::kNumHeatmapClasses> colours{cv::Scalar(0, 0, 255), cv::Scalar(255, 0, 0),
                                                                   cv::Scalar(0, 255, 255)};
  for (int c = 0; c < agent::kNumHeatmapClasses; ++c)
    for (const agent::PixelDetection& d : debug.detections[c]) {
      cv::drawMarker(bgr, pt(d.pixel), colours[c], cv::MARKER_CROSS, 8, 1);
      cv::putText(bgr, std::to_string(static_cast<int>(std::round(d.confidence * 100))), pt(d.pixel) + cv::Point2d(4, -4),
                  cv::FONT_HERSHEY_PLAIN, 0.7, colours[c]);
    }
  return bgr;
}

struct Recall {
  int seen = 0;
  int found = 0;
  json to_json() const { return {{"n", seen}, {"found", found}}; }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vision_eval: the robot's vision on held-out rendered frames"};
  std::uint64_t seed = 0;
  int images = 0;
  std::string out_file, model_file, designs_text = "4,7,11", robot = "nimbro_op2x";
  std::vector<std::string> sets;
  std::string dump_dir;
  int dump_images = 20;
  app.add_option("--seed", seed, "seed of the scenes")->required();
  app.add_option("--images", images, "number of frames")->required()->check(CLI::PositiveNumber);
  app.add_option("--out", out_file, "result JSON")->required();
  app.add_option("--model", model_file, "ONNX model (default: the committed light model)");
  app.add_option("--ball-designs", designs_text, "ball designs to draw from (default: the held-out 4,7,11)");
  app.add_option("--set", sets, "vision parameter, e.g. ball.threshold=0.5");
  app.add_option("--robot", robot, "robot description");
  app.add_option("--dump", dump_dir, "write annotated frames here");
  app.add_option("--dump-images", dump_images, "how many frames --dump writes")->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  // one thread for the per-frame figures: llvmpipe draws on the calling thread, OpenCV DNN runs
  // each layer on one thread
  setenv("LP_NUM_THREADS", "0", 1);
  cv::setNumThreads(1);
  const Criteria criteria;

  try {
    config::Layers layers;
    for (const std::string& s : sets) layers.set(s);
    agent::VisionParams params = config::read<agent::VisionParams>(layers, "");
    if (!model_file.empty()) params.network.model_file = std::filesystem::absolute(model_file).string();
    const std::vector<int> designs = dataset::parse_designs(designs_text);

    const auto model = std::make_shared<const robots::RobotModel>(
        robots::RobotModel::load(robot, robots::RobotModel::default_robots_dir()));
    const robots::CameraModel camera_model = robots::CameraModel::from_params(model->camera());
    const robots::FieldSpec field = world::WorldSpec{}.field;
    agent::Vision vision(params, camera_model);
    render::Renderer renderer;
    dataset::SceneSampler sampler(seed, model, field, render::RenderConfig{}, designs);

    Recall ball_near, ball_far, goalpost, robot_recall;
    int ball_detections = 0, ball_true_detections = 0;
    // where the false ball detections are: frames without a ball in view, near the ball (within
    // three tolerances), elsewhere
    int false_no_ball = 0, false_near_ball = 0, false_elsewhere = 0;
    int goalpost_detections = 0, goalpost_true = 0, robot_detections = 0, robot_true = 0;
    Recall robot_near_ground;
    int robot_ground_percepts = 0, robot_ground_true = 0;
    std::vector<double> ball_rel_errors, render_ms, inference_ms, postprocess_ms, render_cpu_ms, inference_cpu_ms;
    IoU line_iou, field_iou, line_iou_full, field_iou_full;

    for (int i = 0; i < images; ++i) {
      const dataset::SampledScene s = sampler.sample(i);
      const auto assets = render::build_assets(field, {model}, s.look, s.look_seed);
      render::SceneOptions options;
      options.R_FieldBall = s.R_FieldBall;
      const render::Scene scene = render::build_scene(assets, s.truth, options);
      const render::Camera camera = render::head_camera(*model, s.camera_robot);
      const Eigen::Isometry3d X_FieldCamera = render::camera_pose(camera, s.truth);
      const render::Sensor sensor{s.sensor, robots::stream_seed(seed, "vision_eval.noise." + std::to_string(i))};
      // The labelled render first: its colour image is the one evaluated (the label pass does
      // not change it), and it uploads this scene's assets, so that the timed colour render
      // below costs what a frame in a match costs. That one uses a match camera's settings:
      // the dataset supersamples half of its images, a match camera (by default) none.
      const render::Frame truth = renderer.render(scene, camera, X_FieldCamera, sensor);
      render::Sensor match_sensor = sensor;
      match_sensor.config.supersampling = kMatchSupersampling;
      const auto render_start = Clock::now();
      double cpu_start = thread_cpu_ms();
      renderer.render(scene, camera, X_FieldCamera, match_sensor, render::Passes::Colour);
      render_ms.push_back(ms_since(render_start));
      render_cpu_ms.push_back(thread_cpu_ms() - cpu_start);

      const auto inference_start = Clock::now();
      cpu_start = thread_cpu_ms();
      agent::NetworkOutput output = vision.network().infer(truth.image);
      inference_ms.push_back(ms_since(inference_start));
      inference_cpu_ms.push_back(thread_cpu_ms() - cpu_start);
      const auto post_start = Clock::now();
      const agent::VisionPercepts percepts = vision.percepts_from(std::move(output), truth.image.stamp_us, X_FieldCamera);
      postprocess_ms.push_back(ms_since(post_start));
      const agent::VisionDebug& debug = vision.debug();

      if (!dump_dir.empty() && i < dump_images) {
        std::filesystem::create_directories(dump_dir);
        char name[32];
        std::snprintf(name, sizeof name, "%06d.png", i);
        cv::imwrite((std::filesystem::path(dump_dir) / name).string(),
                    annotated(truth.image, truth, debug, s.camera_robot));
      }

      const Eigen::Vector2d camera_xy = X_FieldCamera.translation().head<2>();
      const auto& ball_dets = debug.detections[static_cast<int>(agent::HeatmapClass::Ball)];
      ball_detections += static_cast<int>(ball_dets.size());
      for (const render::ObjectLabel& o : truth.objects) {
        const double range_m = (o.ground_m.head<2>() - camera_xy).norm();
        if (o.label == render::LabelClass::Ball) {
          // detections on the ball, visible enough to count or not, are true detections
          const double distance_3d = (o.centre_m - X_FieldCamera.translation()).norm();
          const double radius_px = camera_model.focal_px() * params.ball_radius_m / std::max(distance_3d, 0.1);
          const double tolerance = std::max(criteria.ball_min_tolerance_px, criteria.ball_tolerance_radii * radius_px);
          int best = -1;
          for (std::size_t d = 0; d < ball_dets.size(); ++d) {
            const bool near_centre = o.centre_px && (ball_dets[d].pixel - *o.centre_px).norm() <= tolerance;
            if (near_centre && best < 0) best = static_cast<int>(d);
          }
          ball_true_detections += best >= 0;
          for (std::size_t d = 0; d < ball_dets.size(); ++d) {
            if (static_cast<int>(d) == best) continue;
            if (o.visible_px == 0 || !o.centre_px) ++false_no_ball;
            else if ((ball_dets[d].pixel - *o.centre_px).norm() <= 3.0 * tolerance) ++false_near_ball;
            else ++false_elsewhere;
          }
          const bool counted = o.centre_in_image && o.visible_px >= criteria.ball_min_visible_px &&
                               o.occluded_fraction <= criteria.max_occluded_fraction && range_m < 10.0;
          if (!counted) continue;
          Recall& bin = range_m < 5.0 ? ball_near : ball_far;
          ++bin.seen;
          if (best < 0) continue;
          ++bin.found;
          for (const agent::ObjectPercept& p : percepts.balls)
            if ((p.pixel - ball_dets[best].pixel).norm() < 1e-9)
              ball_rel_errors.push_back((p.position_m - o.ground_m.head<2>()).norm() / range_m);
        }
      }
      // goalposts and robots: each detection matches at most one object and the other way round
      const auto match_keypoints = [&](render::LabelClass label, agent::HeatmapClass cls, int min_visible,
                                       double tolerance, double max_range_m, Recall& recall, int& detections,
                                       int& true_detections) {
        const auto& dets = debug.detections[static_cast<int>(cls)];
        std::vector<bool> used(dets.size(), false);
        detections += static_cast<int>(dets.size());
        for (const render::ObjectLabel& o : truth.objects) {
          if (o.label != label || !o.ground_px) continue;
          if (label == render::LabelClass::Robot && o.robot == s.camera_robot) continue;
          int best = -1;
          double best_distance = tolerance;
          for (std::size_t d = 0; d < dets.size(); ++d) {
            const double distance = (dets[d].pixel - *o.ground_px).norm();
            if (!used[d] && distance <= best_distance) {
              best = static_cast<int>(d);
              best_distance = distance;
            }
          }
          if (best >= 0) {
            used[best] = true;
            ++true_detections;
          }
          const double range_m = (o.ground_m.head<2>() - camera_xy).norm();
          const bool counted = o.ground_in_image && o.visible_px >= min_visible &&
                               o.occluded_fraction <= criteria.max_occluded_fraction && range_m < max_range_m &&
                               supported(truth.labels, o.instance, *o.ground_px, criteria.keypoint_support_px);
          if (!counted) continue;
          ++recall.seen;
          recall.found += best >= 0;
        }
      };
      match_keypoints(render::LabelClass::Goalpost, agent::HeatmapClass::Goalpost, criteria.goalpost_min_visible_px,
                      criteria.goalpost_tolerance_px, 8.0, goalpost, goalpost_detections, goalpost_true);
      match_keypoints(render::LabelClass::Robot, agent::HeatmapClass::Robot, criteria.robot_min_visible_px,
                      criteria.robot_tolerance_px, 6.0, robot_recall, robot_detections, robot_true);
      // robot percepts on the ground against the robots' ground points
      const auto is_other_robot = [&](const render::ObjectLabel& o) {
        return o.label == render::LabelClass::Robot && o.robot != s.camera_robot;
      };
      for (const agent::ObjectPercept& p : percepts.robots) {
        ++robot_ground_percepts;
        robot_ground_true += std::any_of(truth.objects.begin(), truth.objects.end(), [&](const render::ObjectLabel& o) {
          return is_other_robot(o) && (o.ground_m.head<2>() - p.position_m).norm() < criteria.robot_ground_tolerance_m;
        });
      }
      for (const render::ObjectLabel& o : truth.objects) {
        if (!is_other_robot(o) || o.visible_px < criteria.robot_min_visible_px ||
            (o.ground_m.head<2>() - camera_xy).norm() >= criteria.robot_near_range_m)
          continue;
        ++robot_near_ground.seen;
        robot_near_ground.found += std::any_of(percepts.robots.begin(), percepts.robots.end(), [&](const auto& p) {
          return (o.ground_m.head<2>() - p.position_m).norm() < criteria.robot_ground_tolerance_m;
        });
      }

      // segmentation at the network's resolution and at the camera's
      const agent::SegmentMap& seg = debug.network.segments;
      const std::vector<std::uint8_t> target =
          segment_target(truth.labels, seg.width, seg.height, criteria.line_fraction);
      for (std::size_t k = 0; k < target.size(); ++k) {
        line_iou.add(seg.class_id[k] == 2, target[k] == 2);
        field_iou.add(seg.class_id[k] == 1, target[k] == 1);
      }
      const double sx = vision.network().pixels_per_cell_x(), sy = vision.network().pixels_per_cell_y();
      for (int v = 0; v < truth.labels.height_px; ++v)
        for (int u = 0; u < truth.labels.width_px; ++u) {
          const int cx = std::min(seg.width - 1, static_cast<int>((u + 0.5) / sx));
          const int cy = std::min(seg.height - 1, static_cast<int>((v + 0.5) / sy));
          const agent::SegmentClass predicted = seg.at(cx, cy);
          const render::LabelClass t = truth.labels.at(u, v);
          line_iou_full.add(predicted == agent::SegmentClass::Line, t == render::LabelClass::Line);
          field_iou_full.add(predicted == agent::SegmentClass::Field, t == render::LabelClass::Field);
        }
    }

    json designs_json = json::array();
    for (int d : designs) designs_json.push_back(d);
    const json result = {
        {"seed", seed},
        {"images", images},
        {"model", vision.network().model_path().string()},
        {"model_size", vision.network().model_size()},
        {"ball_designs", designs_json},
        {"ball",
         {{"recall_0_5m", number_or_null(ratio(ball_near.found, ball_near.seen))},
          {"recall_5_10m", number_or_null(ratio(ball_far.found, ball_far.seen))},
          {"precision", number_or_null(ratio(ball_true_detections, ball_detections))},
          {"median_rel_error", number_or_null(robots::median(ball_rel_errors))},
          {"counts",
           {{"0_5m", ball_near.to_json()},
            {"5_10m", ball_far.to_json()},
            {"detections", ball_detections},
            {"true_detections", ball_true_detections},
            {"false_without_ball_in_view", false_no_ball},
            {"false_near_ball", false_near_ball},
            {"false_elsewhere", false_elsewhere}}}}},
        {"goalpost",
         {{"recall_0_8m", number_or_null(ratio(goalpost.found, goalpost.seen))},
          {"precision", number_or_null(ratio(goalpost_true, goalpost_detections))},
          {"counts", goalpost.to_json()}}},
        {"robot",
         {{"recall_0_6m", number_or_null(ratio(robot_recall.found, robot_recall.seen))},
          {"precision", number_or_null(ratio(robot_true, robot_detections))},
          {"counts", robot_recall.to_json()},
          {"near_ground_recall_0_2m", number_or_null(ratio(robot_near_ground.found, robot_near_ground.seen))},
          {"ground_precision", number_or_null(ratio(robot_ground_true, robot_ground_percepts))},
          {"ground_counts",
           {{"near", robot_near_ground.to_json()},
            {"percepts", robot_ground_percepts},
            {"percepts_on_a_robot", robot_ground_true}}}}},
        {"line_iou", number_or_null(line_iou.value())},
        {"field_iou", number_or_null(field_iou.value())},
        {"line_iou_full_res", number_or_null(line_iou_full.value())},
        {"field_iou_full_res", number_or_null(field_iou_full.value())},
        {"timing",
         {{"render_ms", number_or_null(robots::median(render_ms))},
          {"inference_ms", number_or_null(robots::median(inference_ms))},
          {"postprocess_ms", number_or_null(robots::median(postprocess_ms))},
          {"render_cpu_ms", number_or_null(robots::median(render_cpu_ms))},
          {"inference_cpu_ms", number_or_null(robots::median(inference_cpu_ms))},
          {"statistic", "median per frame, one thread; *_ms wall clock, *_cpu_ms the thread's CPU time"},
          {"width_px", camera_model.width_px()},
          {"height_px", camera_model.height_px()},
          {"render_supersampling", kMatchSupersampling}}},
        {"effective_config_yaml", YAML::Dump(config::to_yaml(params))}};
    const std::filesystem::path out_path(out_file);
    if (out_path.has_parent_path()) std::filesystem::create_directories(out_path.parent_path());
    const std::filesystem::path tmp = out_path.string() + ".tmp";
    {
      std::ofstream f(tmp, std::ios::binary);
      f << result.dump(2) << '\n';
      if (!f) throw std::runtime_error("cannot write " + tmp.string());
    }
    std::filesystem::rename(tmp, out_path);
    std::cout << result.dump(2) << "\n";
  } catch (const config::Error& e) {
    std::cerr << "vision_eval: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vision_eval: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
