#include "render/scene.h"

#include "render/ball_designs.h"
#include "robots/config/config.h"
#include "robots/random/random.h"
#include "test_scenes.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <set>

namespace {

using render::LabelClass;

const render::Instance& instance_with_mesh(const render::SceneAssets& a, const std::string& name) {
  for (const auto& i : a.static_instances)
    if (a.meshes[i.mesh].name == name) return i;
  throw std::runtime_error("no instance of mesh " + name);
}

double triangle_area(const render::Mesh& m) {
  double area = 0.0;
  auto p = [&](std::uint32_t k) {
    const auto& v = m.vertices[k].position_m;
    return Eigen::Vector3d(v[0], v[1], v[2]);
  };
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3)
    area += 0.5 * (p(m.indices[t + 1]) - p(m.indices[t])).cross(p(m.indices[t + 2]) - p(m.indices[t])).norm();
  return area;
}

TEST(Scene, LinesAreTheLineLayout) {
  const robots::FieldSpec field;
  const auto assets = render_test::game_assets();
  const render::Instance& lines = instance_with_mesh(*assets, "lines");
  EXPECT_EQ(lines.label, LabelClass::Line);
  const render::Mesh& mesh = assets->meshes[lines.mesh];
  const robots::LineLayout layout = robots::line_layout(field);
  double expected = 0.0;
  for (const auto& s : layout.segments) expected += (s.b_m - s.a_m).norm() * s.width_m;
  for (const auto& a : layout.arcs) expected += (a.end_rad - a.start_rad) * a.radius_m * a.width_m;
  EXPECT_NEAR(triangle_area(mesh), expected, 1e-3 * expected);
  // every segment's four corners are vertices of the mesh, on the turf
  for (const auto& s : layout.segments) {
    const Eigen::Vector2d d = (s.b_m - s.a_m).normalized();
    const Eigen::Vector2d n = 0.5 * s.width_m * Eigen::Vector2d(-d.y(), d.x());
    for (const Eigen::Vector2d& c : std::array<Eigen::Vector2d, 4>{s.a_m + n, s.a_m - n, s.b_m + n, s.b_m - n}) {
      const bool found = std::any_of(mesh.vertices.begin(), mesh.vertices.end(), [&](const render::Vertex& v) {
        return std::hypot(v.position_m[0] - c.x(), v.position_m[1] - c.y()) < 1e-5 && v.position_m[2] == 0.0f;
      });
      EXPECT_TRUE(found) << "corner " << c.transpose();
    }
  }
  // the centre circle: arc vertices at the layout's radius plus or minus half the width
  const auto& arc = layout.arcs.at(0);
  int on_circle = 0;
  for (const auto& v : mesh.vertices) {
    const double r = std::hypot(v.position_m[0] - arc.centre_m.x(), v.position_m[1] - arc.centre_m.y());
    if (std::abs(r - (arc.radius_m - 0.5 * arc.width_m)) < 1e-5 ||
        std::abs(r - (arc.radius_m + 0.5 * arc.width_m)) < 1e-5)
      ++on_circle;
  }
  EXPECT_GE(on_circle, 4 * 16);
}

TEST(Scene, FloorCoversTheHallAroundTheTurfButNotUnderIt) {
  const robots::FieldSpec field;
  const auto assets = render_test::game_assets();
  const render::Mesh& floor = assets->meshes[instance_with_mesh(*assets, "floor").mesh];
  const double ex = field.half_length_m() + field.border_strip_width_m;
  const double ey = field.half_width_m() + field.border_strip_width_m;
  const double wx = ex + assets->config.surroundings.wall_distance_m;
  const double wy = ey + assets->config.surroundings.wall_distance_m;
  auto xy = [&](std::uint32_t k) {
    return Eigen::Vector2d(floor.vertices[k].position_m[0], floor.vertices[k].position_m[1]);
  };
  auto covered = [&](const Eigen::Vector2d& q) {
    for (std::size_t t = 0; t + 2 < floor.indices.size(); t += 3) {
      const Eigen::Vector2d a = xy(floor.indices[t]), b = xy(floor.indices[t + 1]), c = xy(floor.indices[t + 2]);
      auto side = [](const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& p) {
        return (p1 - p0).x() * (p - p0).y() - (p1 - p0).y() * (p - p0).x();
      };
      if (side(a, b, q) >= 0 && side(b, c, q) >= 0 && side(c, a, q) >= 0) return true;
    }
    return false;
  };
  ASSERT_FALSE(floor.indices.empty());
  for (std::size_t t = 0; t + 2 < floor.indices.size(); t += 3) {
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d p = xy(floor.indices[t + k]);
      inside = inside && std::abs(p.x()) <= ex && std::abs(p.y()) <= ey;
    }
    EXPECT_FALSE(inside) << "triangle " << t / 3 << " lies under the turf";
  }
  // every point between the turf and the walls has floor under it
  int points = 0;
  for (double x = -wx; x <= wx; x += 0.25)
    for (double y = -wy; y <= wy; y += 0.25) {
      if (std::abs(x) < ex && std::abs(y) < ey) continue;
      ++points;
      EXPECT_TRUE(covered({x, y})) << x << ", " << y;
    }
  EXPECT_GT(points, 100);
}

TEST(Scene, GoalpostsStandWhereTheFieldSpecPutsThem) {
  const robots::FieldSpec field;
  const auto assets = render_test::game_assets();
  const render::Scene scene = render::build_scene(assets, render_test::game_truth());
  int posts = 0;
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const render::SceneObject& o = scene.objects[k];
    if (o.label != LabelClass::Goalpost) continue;
    ++posts;
    const int sx = o.ground_m.x() > 0 ? 1 : -1, side = o.ground_m.y() > 0 ? 1 : -1;
    const Eigen::Vector2d expected = field.goalpost_centre_m(sx, side);
    EXPECT_LT((o.ground_m - Eigen::Vector3d(expected.x(), expected.y(), 0.0)).norm(), 1e-12) << o.name;
    // its instance: a post standing on the turf at that spot
    int instances = 0;
    for (const render::Instance& i : scene.instances) {
      if (i.object != static_cast<int>(k)) continue;
      ++instances;
      EXPECT_EQ(i.label, LabelClass::Goalpost);
      EXPECT_LT((i.X_FieldMesh.translation().head<2>() - expected).norm(), 1e-12);
    }
    EXPECT_EQ(instances, 1) << o.name;
  }
  EXPECT_EQ(posts, 4);
  EXPECT_EQ(scene.objects.at(1).name, "goalpost_+x_+y");
}

TEST(Scene, BallAndRobotsComeFromTheGroundTruth) {
  const world::GroundTruth truth = render_test::game_truth();
  const render::Scene scene = render::build_scene(render_test::game_assets(), truth);
  ASSERT_EQ(scene.objects.size(), 1 + 4 + truth.robots.size());
  EXPECT_EQ(scene.objects[0].label, LabelClass::Ball);
  EXPECT_LT((scene.objects[0].centre_m - truth.ball.position_m).norm(), 1e-12);
  int robot_instances = 0, ball_instances = 0;
  for (const render::Instance& i : scene.instances) {
    if (i.label == LabelClass::Ball) {
      ++ball_instances;
      EXPECT_NEAR(i.X_FieldMesh.linear().col(0).norm(), truth.ball.radius_m, 1e-12) << "a unit sphere scaled";
    }
    if (i.label != LabelClass::Robot) continue;
    ++robot_instances;
    const world::GroundTruthRobot& r = truth.robots.at(i.robot);
    EXPECT_EQ(i.object, 5 + i.robot);
    ASSERT_EQ(i.X_FieldPart.size(), r.X_FieldLink.size());
    for (std::size_t k = 0; k < r.X_FieldLink.size(); ++k)
      EXPECT_LT((i.X_FieldPart[k].matrix() - r.X_FieldLink[k].matrix()).norm(), 1e-12);
  }
  EXPECT_EQ(ball_instances, 1);
  EXPECT_EQ(robot_instances, 4);
  const render::SceneObject& robot = scene.objects[5 + 2];
  EXPECT_EQ(robot.name, "robot_t1_p1");
  EXPECT_NEAR(robot.ground_m.x(), 1.0, 0.1) << "the foot point lies under the robot";
  EXPECT_EQ(robot.ground_m.z(), 0.0);
  // team colours: the two teams' meshes differ, and only in the marker colours
  const render::RobotLook& look = scene.assets->robots.at(0);
  const auto& m0 = scene.assets->meshes[look.mesh[0]];
  const auto& m1 = scene.assets->meshes[look.mesh[1]];
  ASSERT_EQ(m0.vertices.size(), m1.vertices.size());
  int differ = 0;
  for (std::size_t k = 0; k < m0.vertices.size(); ++k) differ += m0.vertices[k].rgba != m1.vertices[k].rgba;
  EXPECT_GT(differ, 0);
  EXPECT_LT(differ, static_cast<int>(m0.vertices.size()) / 2);
}

TEST(Scene, BallDesignsAreDistinct) {
  std::set<std::string> names;
  robots::Random random(1, "test.directions");
  std::vector<Eigen::Vector3d> directions;
  for (int k = 0; k < 2000; ++k)
    directions.push_back(Eigen::Vector3d(random.normal(), random.normal(), random.normal()).normalized());
  for (int a = 0; a < render::kNumBallDesigns; ++a) {
    names.insert(std::string(render::ball_design_name(a)));
    for (int b = a + 1; b < render::kNumBallDesigns; ++b) {
      int differ = 0;
      for (const auto& d : directions)
        differ += (render::ball_design_colour(a, d) - render::ball_design_colour(b, d)).norm() > 0.2;
      EXPECT_GT(differ, 100) << render::ball_design_name(a) << " vs " << render::ball_design_name(b);
    }
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(render::kNumBallDesigns));
  EXPECT_GE(render::kNumBallDesigns, 8);
}

TEST(Scene, BallDesignIsPickedBySeedFromTheAllowedOnes) {
  render::RenderConfig c;
  c.ball.designs = {2, 5};
  std::set<int> picked;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const auto a = render::build_assets(robots::FieldSpec{}, {render_test::op2x()}, c, seed);
    picked.insert(a->ball_design);
    EXPECT_GE(a->ball_textures[a->ball_design], 0);
    EXPECT_EQ(a->ball_textures[0], -1) << "only the allowed designs are baked";
  }
  EXPECT_EQ(picked, (std::set<int>{2, 5}));
  c.ball.design = 99;
  EXPECT_THROW(render::build_assets(robots::FieldSpec{}, {}, c, 1), config::Error);
}

TEST(Scene, AssetsAreDeterministicInTheSeed) {
  auto bytes = [](const render::SceneAssets& a) {
    std::vector<std::uint8_t> out;
    for (const auto& m : a.meshes) {
      const auto* p = reinterpret_cast<const std::uint8_t*>(m.vertices.data());
      out.insert(out.end(), p, p + m.vertices.size() * sizeof(render::Vertex));
    }
    return out;
  };
  const render::RenderConfig config = render_test::classic_ball();
  const auto a = render_test::game_assets(config, 11), b = render_test::game_assets(config, 11),
             c = render_test::game_assets(config, 12);
  EXPECT_EQ(bytes(*a), bytes(*b));
  EXPECT_NE(bytes(*a), bytes(*c)) << "the surroundings move with the seed";
  EXPECT_NE(a->id, b->id) << "each build is its own upload";
}

TEST(Scene, UnknownRobotTypeIsAnError) {
  world::GroundTruth truth = render_test::game_truth();
  truth.robots[1].type = "nobody";
  try {
    render::build_scene(render_test::game_assets(), truth);
    FAIL() << "no error";
  } catch (const config::Error& e) {
    EXPECT_NE(std::string(e.what()).find("nobody"), std::string::npos) << e.what();
  }
}

std::string config_error(const std::string& yaml) {
  try {
    config::read<render::RenderConfig>(YAML::Load(yaml), "render", nullptr);
  } catch (const config::Error& e) {
    return e.what();
  }
  return "";
}

TEST(RenderConfig, UnknownKeyIsNamed) {
  const std::string e = config_error("turf: {colour_rgbb: [0.1, 0.5, 0.1]}");
  EXPECT_NE(e.find("render.turf.colour_rgbb"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
}

TEST(RenderConfig, ValueOutOfRangeIsNamed) {
  const std::string e = config_error("lighting: {exposure: 50}");
  EXPECT_NE(e.find("render.lighting.exposure"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  EXPECT_EQ(config_error("ball: {design: 3}\nsurroundings: {spectators: 10}"), "");
}

}  // namespace
