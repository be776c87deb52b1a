#include "render/renderer.h"

#include "test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

namespace {

using render::LabelClass;

render::Renderer& renderer() {
  static render::Renderer r;  // one context for the whole test binary's thread
  return r;
}

render::Sensor quiet_sensor(std::uint64_t seed = 1) {
  render::Sensor s;
  s.noise_seed = seed;
  return s;
}

struct Rgb {
  int r, g, b;
};

Rgb at(const robots::CameraImage& image, int u, int v) {
  const std::size_t k = (static_cast<std::size_t>(v) * image.width_px + u) * 3;
  return {image.rgb[k], image.rgb[k + 1], image.rgb[k + 2]};
}

// robot 0 at (-3, 0) looking along +x, head pitched down a little
struct GameView {
  world::GroundTruth truth;
  render::Scene scene;
  render::Camera camera;
  Eigen::Isometry3d X_FieldCamera;

  explicit GameView(int ball_design = 0, const Eigen::Vector3d& ball_m = Eigen::Vector3d(-1.5, -0.4, 0.1125))
      : truth(render_test::game_truth(ball_m)),
        scene(render::build_scene(render_test::game_assets(with_design(ball_design)), truth)),
        camera(render::head_camera(*render_test::op2x(), 0)),
        X_FieldCamera(render::camera_pose(camera, truth)) {}

  static render::RenderConfig with_design(int design) {
    render::RenderConfig config;
    config.ball.design = design;
    config.ball.designs = {design};
    return config;
  }
};

Eigen::Vector2d projected(const GameView& view, const Eigen::Vector3d& p) {
  const auto uv = robots::project_point(view.camera.model, view.X_FieldCamera, p);
  EXPECT_TRUE(uv && view.camera.model.in_image(*uv)) << p.transpose();
  return uv.value_or(Eigen::Vector2d::Zero());
}

TEST(Renderer, GivesAnOpenGlContext) { EXPECT_NE(renderer().gl_description().find("OpenGL"), std::string::npos); }

TEST(Renderer, UnusableDriverIsAClearErrorNotACrash) {
  renderer();  // the shared context first, so that it does not see the setting
  setenv("GALLIUM_DRIVER", "no_such_driver", 1);
  try {
    render::Renderer r;
    unsetenv("GALLIUM_DRIVER");
    FAIL() << "no error";
  } catch (const render::RenderError& e) {
    unsetenv("GALLIUM_DRIVER");
    EXPECT_NE(std::string(e.what()).find("GALLIUM_DRIVER"), std::string::npos) << e.what();
  }
}

TEST(Renderer, TurfBelowTheHorizonAndTheBallWhereItProjects) {
  const GameView view;
  const render::Frame f = renderer().render(view.scene, view.camera, view.X_FieldCamera, quiet_sensor());
  ASSERT_EQ(f.image.width_px, 320);
  ASSERT_EQ(f.image.height_px, 240);
  ASSERT_EQ(f.image.rgb.size(), 320u * 240u * 3u);
  // pixels whose ray meets the turf inside the field and that no object covers are green
  int turf = 0, green = 0;
  for (int v = 0; v < 240; v += 4)
    for (int u = 0; u < 320; u += 4) {
      const auto p = robots::pixel_to_plane(view.camera.model, view.X_FieldCamera, {u + 0.5, v + 0.5});
      if (!p || std::abs(p->x()) > 6.5 || std::abs(p->y()) > 4.0) continue;
      if (f.labels.at(u, v) != LabelClass::Field) continue;
      ++turf;
      const Rgb c = at(f.image, u, v);
      green += c.g > c.r + 15 && c.g > c.b + 15;
    }
  ASSERT_GT(turf, 500);
  EXPECT_GT(green, 0.95 * turf);
  // the classic ball: a cluster of white panel pixels around its projected centre
  const Eigen::Vector2d ball = projected(view, view.truth.ball.position_m);
  EXPECT_EQ(f.objects.at(0).name, "ball");
  EXPECT_LT((*f.objects[0].centre_px - ball).norm(), 1e-9);
  int white = 0, not_green = 0;
  for (int dv = -4; dv <= 4; ++dv)
    for (int du = -4; du <= 4; ++du) {
      const Rgb c = at(f.image, static_cast<int>(ball.x()) + du, static_cast<int>(ball.y()) + dv);
      white += std::min({c.r, c.g, c.b}) > 120 && std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}) < 40;
      not_green += !(c.g > c.r + 15 && c.g > c.b + 15);
    }
  EXPECT_GE(white, 15) << "white hexagons";
  EXPECT_LT(white, 81) << "and black pentagons";
  EXPECT_EQ(not_green, 81);
}

TEST(Renderer, LabelPassAgreesWithTheProjection) {
  const GameView view;
  const render::Frame f = renderer().render(view.scene, view.camera, view.X_FieldCamera, quiet_sensor());
  auto label = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector2d uv = projected(view, p);
    return std::pair(f.labels.at(static_cast<int>(uv.x()), static_cast<int>(uv.y())),
                     f.labels.instance_at(static_cast<int>(uv.x()), static_cast<int>(uv.y())));
  };
  EXPECT_EQ(label(view.truth.ball.position_m), std::pair(LabelClass::Ball, 1));
  const robots::FieldSpec field;
  const Eigen::Vector2d post = field.goalpost_centre_m(1, -1);
  EXPECT_EQ(label(Eigen::Vector3d(post.x(), post.y(), 0.9)), std::pair(LabelClass::Goalpost, 3));
  EXPECT_EQ(f.objects.at(2).name, "goalpost_+x_-y");
  const world::GroundTruthRobot& robot = view.truth.robots[2];
  EXPECT_EQ(label(robot.X_FieldTrunk * Eigen::Vector3d(0.0, 0.0, 0.17)), std::pair(LabelClass::Robot, 5 + 2 + 1));
  EXPECT_EQ(label(Eigen::Vector3d(0.0, -1.5, 0.0)), std::pair(LabelClass::Line, 0)) << "the halfway line";
  EXPECT_EQ(label(Eigen::Vector3d(-0.6, 0.3, 0.0)), std::pair(LabelClass::Field, 0));
  // beside the goal, the hall
  EXPECT_EQ(label(Eigen::Vector3d(7.0, -3.5, 2.0)), std::pair(LabelClass::Background, 0));
  // object records: what is in view and what is not
  EXPECT_TRUE(f.objects[0].centre_in_image);
  EXPECT_GT(f.objects[0].visible_px, 20);
  EXPECT_LT(f.objects[0].occluded_fraction, 0.05);
  const render::ObjectLabel& behind = f.objects.at(3);  // goalpost_-x_+y, behind the camera
  EXPECT_FALSE(behind.centre_in_image);
  EXPECT_EQ(behind.visible_px, 0);
}

TEST(Renderer, RenderedMarkersLandOnTheirProjectedPixels) {
  // small spheres spread over the image, corners included, where the distortion is strongest
  auto assets = std::make_shared<render::SceneAssets>();
  assets->id = 424242;
  assets->meshes.push_back(render::sphere_mesh(0.015, 2, {255, 255, 255, 255}));
  const render::Camera camera = render::head_camera(*render_test::op2x(), -1);
  Eigen::Isometry3d X_FieldCamera = Eigen::Isometry3d::Identity();
  X_FieldCamera.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  render::Scene scene;
  scene.assets = assets;
  std::vector<Eigen::Vector2d> targets;
  for (double v : {12.0, 60.0, 120.0, 180.0, 228.0})
    for (double u : {14.0, 80.0, 160.0, 240.0, 306.0}) targets.emplace_back(u, v);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const Eigen::Vector3d p = X_FieldCamera * (2.0 * camera.model.ray(targets[k]));
    render::Instance i;
    i.mesh = 0;
    i.X_FieldMesh.translation() = p;
    i.label = LabelClass::Ball;
    i.object = static_cast<int>(k);
    scene.instances.push_back(i);
    render::SceneObject o;
    o.name = "marker";
    o.centre_m = p;
    scene.objects.push_back(o);
  }
  const render::Frame f = renderer().render(scene, camera, X_FieldCamera, quiet_sensor());
  for (std::size_t k = 0; k < targets.size(); ++k) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int n = 0;
    for (int v = 0; v < 240; ++v)
      for (int u = 0; u < 320; ++u)
        if (f.labels.instance_at(u, v) == static_cast<int>(k) + 1) {
          sum += Eigen::Vector2d(u + 0.5, v + 0.5);
          ++n;
        }
    ASSERT_GT(n, 3) << "marker " << k;
    const Eigen::Vector2d centroid = sum / n;
    EXPECT_LT((centroid - targets[k]).norm(), 1.0)
        << "marker " << k << " at " << targets[k].transpose() << " seen at " << centroid.transpose();
    EXPECT_LT((*f.objects[k].centre_px - targets[k]).norm(), 1e-6);
  }
}

TEST(Renderer, SameSceneAndSeedGiveTheSameBytes) {
  const GameView view;
  const render::Frame a = renderer().render(view.scene, view.camera, view.X_FieldCamera, quiet_sensor(5));
  const render::Frame b = renderer().render(view.scene, view.camera, view.X_FieldCamera, quiet_sensor(5));
  render::Renderer other;
  const render::Frame c = other.render(view.scene, view.camera, view.X_FieldCamera, quiet_sensor(5));
  EXPECT_EQ(a.image.rgb, b.image.rgb);
  EXPECT_EQ(a.image.rgb, c.image.rgb) << "a second context draws the same";
  EXPECT_EQ(a.labels.class_id, c.labels.class_id);
  EXPECT_EQ(a.labels.instance, c.labels.instance);
  const render::Frame d = renderer().render(view.scene, view.camera, view.X_FieldCamera, quiet_sensor(6));
  EXPECT_NE(a.image.rgb, d.image.rgb) << "another noise seed";
  EXPECT_EQ(a.labels.class_id, d.labels.class_id);
  render::Scene later = view.scene;
  later.time_us += 33'333;
  const render::Frame e = renderer().render(later, view.camera, view.X_FieldCamera, quiet_sensor(5));
  EXPECT_NE(a.image.rgb, e.image.rgb) << "the noise changes from frame to frame";
  EXPECT_EQ(e.image.stamp_us, later.time_us);
}

// the label pass draws into a second target in the same pass: the colour image must not depend
// on it (vision_eval evaluates the labelled frame's image, a match renders colour only)
TEST(Renderer, ColourFrameIsTheSameWithAndWithoutTheLabelPass) {
  const GameView view;
  auto expect_same = [&](const render::Camera& camera, const Eigen::Isometry3d& X_FieldCamera,
                         const render::Sensor& sensor, const std::string& what) {
    const render::Frame colour = renderer().render(view.scene, camera, X_FieldCamera, sensor, render::Passes::Colour);
    const render::Frame both = renderer().render(view.scene, camera, X_FieldCamera, sensor, render::Passes::ColourAndLabels);
    EXPECT_EQ(colour.image.rgb, both.image.rgb) << what;
  };
  for (const double supersampling : {1.0, 2.0}) {
    for (const auto& [width, height] : {std::pair{320, 240}, std::pair{640, 480}}) {
      robots::CameraParams params = render_test::op2x()->camera();
      params.width_px = width;
      params.height_px = height;
      render::Camera camera = view.camera;
      camera.model = render::CameraModel::from_params(params);
      render::Sensor sensor = quiet_sensor(3);
      sensor.config.supersampling = supersampling;
      expect_same(camera, view.X_FieldCamera, sensor,
                  std::to_string(width) + "x" + std::to_string(height) + ", supersampling " + std::to_string(supersampling));
    }
  }
  const render::Camera overview = render::overview_camera({});
  expect_same(overview, overview.X_LinkCamera, quiet_sensor(3), "overview camera");
}

TEST(Renderer, TwoBallDesignsDiffer) {
  const Eigen::Vector3d near_ball(-2.0, -0.1, 0.1125);
  const GameView classic(0, near_ball), stripes(3, near_ball);
  const render::Frame a = renderer().render(classic.scene, classic.camera, classic.X_FieldCamera, quiet_sensor());
  const render::Frame b = renderer().render(stripes.scene, stripes.camera, stripes.X_FieldCamera, quiet_sensor());
  double inside = 0.0;
  int n_inside = 0, differ_outside = 0;
  for (std::size_t p = 0; p < a.labels.class_id.size(); ++p) {
    const bool ball = a.labels.instance[p] == 1;
    double d = 0.0;
    for (int c = 0; c < 3; ++c) d += std::abs(int(a.image.rgb[3 * p + c]) - int(b.image.rgb[3 * p + c]));
    if (ball) {
      inside += d;
      ++n_inside;
    } else {
      differ_outside += d > 0;
    }
  }
  ASSERT_GT(n_inside, 200) << "the ball is close";
  EXPECT_GT(inside / n_inside, 60.0);
  EXPECT_LT(differ_outside, n_inside / 4) << "only the ball (and its blended rim) changes";
}

TEST(Renderer, OccludedBallIsReportedSo) {
  // the ball right behind robot 2's legs as robot 0 sees it
  const GameView view(0, Eigen::Vector3d(1.35, 0.45, 0.1125));
  const render::Frame f = renderer().render(view.scene, view.camera, view.X_FieldCamera, quiet_sensor());
  const render::ObjectLabel& ball = f.objects.at(0);
  EXPECT_TRUE(ball.centre_in_image);
  EXPECT_GT(ball.occluded_fraction, 0.3);
  const GameView open(0, Eigen::Vector3d(-1.0, -1.2, 0.1125));
  const render::Frame g = renderer().render(open.scene, open.camera, open.X_FieldCamera, quiet_sensor());
  EXPECT_LT(g.objects.at(0).occluded_fraction, 0.02);
  EXPECT_GT(g.objects.at(0).visible_px, 20);
}

TEST(Renderer, CameraDoesNotSeeTheHeadItSitsIn) {
  const GameView view;
  const render::Frame f = renderer().render(view.scene, view.camera, view.X_FieldCamera, quiet_sensor());
  EXPECT_NE(f.labels.at(160, 120), LabelClass::Robot);
  int own = 0;
  for (std::size_t p = 0; p < f.labels.instance.size(); ++p) own += f.labels.instance[p] == 5 + 0 + 1;
  EXPECT_LT(own, 320 * 240 / 10);
}

TEST(Renderer, OverviewShowsTheField) {
  const GameView view;
  const render::Camera overview = render::overview_camera({});
  const render::Frame f = renderer().render(view.scene, overview, overview.X_LinkCamera, quiet_sensor());
  ASSERT_EQ(f.image.width_px, 960);
  const auto centre = robots::project_point(overview.model, overview.X_LinkCamera, {0.5, 0.5, 0.0});
  ASSERT_TRUE(centre);
  EXPECT_EQ(f.labels.at(static_cast<int>(centre->x()), static_cast<int>(centre->y())), LabelClass::Field);
  for (int r = 0; r < 4; ++r) EXPECT_TRUE(f.objects.at(5 + r).centre_in_image) << f.objects[5 + r].name;
}

}  // namespace
