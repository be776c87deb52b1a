#include "render/scene.h"

#include "render/ball_designs.h"
#include "robots/random/random.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <string>

namespace render {

namespace {

using V2 = Eigen::Vector2d;
using V3 = Eigen::Vector3d;

constexpr int kBallObject = 0;
constexpr int kFirstGoalpostObject = 1;
constexpr int kFirstRobotObject = 5;

Eigen::Vector3f to_float(const V3& v) { return v.cast<float>(); }

Eigen::Affine3d placed(const V3& p, const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity(),
                       const V3& scale = V3::Ones()) {
  Eigen::Affine3d X = Eigen::Affine3d::Identity();
  X.translation() = p;
  X.linear() = R * scale.asDiagonal();
  return X;
}

// a uniform number in [-1, 1] tied to a lattice point, so that shared vertices agree
double lattice_noise(std::uint64_t seed, long i, long j) {
  std::uint64_t h = robots::stream_seed(seed, "render.turf.patches");
  h ^= static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull;
  h = (h ^ (h >> 31)) * 0xBF58476D1CE4E5B9ull;
  h ^= static_cast<std::uint64_t>(j) * 0xC2B2AE3D27D4EB4Full;
  h = (h ^ (h >> 29)) * 0x94D049BB133111EBull;
  h ^= h >> 32;
  return static_cast<double>(h >> 11) * 0x1.0p-52 - 1.0;
}

// smooth noise in [-1, 1] over the plane, one lattice cell per unit
double smooth_noise(std::uint64_t seed, double x, double y) {
  const double fx = std::floor(x), fy = std::floor(y);
  const long i = static_cast<long>(fx), j = static_cast<long>(fy);
  auto smooth = [](double t) { return t * t * (3.0 - 2.0 * t); };
  const double u = smooth(x - fx), v = smooth(y - fy);
  return (lattice_noise(seed, i, j) * (1 - u) + lattice_noise(seed, i + 1, j) * u) * (1 - v) +
         (lattice_noise(seed, i, j + 1) * (1 - u) + lattice_noise(seed, i + 1, j + 1) * u) * v;
}

// a vertical quad from p0 to p1 on the ground up to height z1, turned to face `towards`
Mesh wall_quad(const V2& p0, const V2& p1, double z0, double z1, const V2& towards, const Rgba8& rgba, double tile_m) {
  const V2 d = p1 - p0;
  const V2 normal(d.y(), -d.x());  // the quad_mesh() normal of this corner order
  const bool flip = normal.dot(towards - 0.5 * (p0 + p1)) < 0.0;
  const V2 a = flip ? p1 : p0, b = flip ? p0 : p1;
  const double length = d.norm();
  return quad_mesh(V3(a.x(), a.y(), z0), V3(b.x(), b.y(), z0), V3(b.x(), b.y(), z1), V3(a.x(), a.y(), z1), rgba,
                   length / tile_m, (z1 - z0) / tile_m);
}

class AssetBuilder {
 public:
  AssetBuilder(SceneAssets& a, std::uint64_t seed) : a_(a), seed_(seed) {}

  int add(Mesh m) {
    a_.meshes.push_back(std::move(m));
    return static_cast<int>(a_.meshes.size() - 1);
  }
  int add(Texture t) {
    a_.textures.push_back(std::move(t));
    return static_cast<int>(a_.textures.size() - 1);
  }
  void place(int mesh, const Eigen::Affine3d& X, const Material& material, LabelClass label, int object = -1,
             bool in_label_pass = true) {
    Instance i;
    i.mesh = mesh;
    i.X_FieldMesh = X;
    i.material = material;
    i.label = label;
    i.object = object;
    i.in_label_pass = in_label_pass;
    a_.static_instances.push_back(i);
  }

  void turf() {
    const robots::FieldSpec& f = a_.field;
    const TurfConfig& c = a_.config.turf;
    const double ex = f.half_length_m() + f.border_strip_width_m;
    const double ey = f.half_width_m() + f.border_strip_width_m;
    const double cell = c.patch_size_m / 3.0;  // fine enough that the patches look smooth
    // chunks along x that a camera can skip when they are out of view
    constexpr int kChunks = 4;
    std::array<Mesh, kChunks> turf;
    for (int k = 0; k < kChunks; ++k) turf[k].name = "turf_" + std::to_string(k);
    // stripes are bands in x with a boundary on the halfway line
    const long first = static_cast<long>(std::floor(-ex / c.stripe_width_m));
    const long last = static_cast<long>(std::ceil(ex / c.stripe_width_m));
    for (long s = first; s < last; ++s) {
      const double x0 = std::max(-ex, s * c.stripe_width_m), x1 = std::min(ex, (s + 1) * c.stripe_width_m);
      if (x1 <= x0) continue;
      Mesh stripe = ground_rectangle(V2(x0, -ey), V2(x1, ey), cell, rgba8(c.colour_rgb));
      const double stripe_gain = 1.0 + (s % 2 == 0 ? 0.5 : -0.5) * c.stripe_contrast;
      for (Vertex& v : stripe.vertices) {
        const double patch = smooth_noise(seed_, v.position_m[0] / c.patch_size_m, v.position_m[1] / c.patch_size_m);
        const double gain = stripe_gain * (1.0 + c.patch_variation * patch);
        v.rgba = rgba8(c.colour_rgb * gain);
      }
      const int chunk = std::clamp(static_cast<int>((0.5 * (x0 + x1) + ex) / (2.0 * ex) * kChunks), 0, kChunks - 1);
      turf[chunk].append(stripe);
    }
    const Material m = grain("turf", c.grain, 0.1);
    for (Mesh& chunk : turf) {
      if (chunk.vertices.empty()) continue;
      chunk.set_planar_uv(c.grain_cell_m);
      place(add(std::move(chunk)), Eigen::Affine3d::Identity(), m, LabelClass::Field);
    }
  }

  void lines() {
    const robots::FieldSpec& f = a_.field;
    const LineConfig& c = a_.config.lines;
    const robots::LineLayout layout = robots::line_layout(f);
    Mesh lines;
    lines.name = "lines";
    const Rgba8 white = rgba8(c.colour_rgb);
    for (const robots::LineSegment& s : layout.segments) {
      const V2 d = (s.b_m - s.a_m).normalized();
      const V2 n = 0.5 * s.width_m * V2(-d.y(), d.x());
      auto p = [](const V2& q) { return V3(q.x(), q.y(), 0.0); };
      lines.append(quad_mesh(p(s.a_m - n), p(s.b_m - n), p(s.b_m + n), p(s.a_m + n), white));
    }
    for (const robots::LineArc& arc : layout.arcs) {
      const int n = std::max(16, static_cast<int>(std::ceil((arc.end_rad - arc.start_rad) * arc.radius_m / 0.1)));
      const double r0 = arc.radius_m - 0.5 * arc.width_m, r1 = arc.radius_m + 0.5 * arc.width_m;
      for (int i = 0; i < n; ++i) {
        const double a0 = arc.start_rad + (arc.end_rad - arc.start_rad) * i / n;
        const double a1 = arc.start_rad + (arc.end_rad - arc.start_rad) * (i + 1) / n;
        auto p = [&](double r, double a) {
          return V3(arc.centre_m.x() + r * std::cos(a), arc.centre_m.y() + r * std::sin(a), 0.0);
        };
        lines.append(quad_mesh(p(r0, a0), p(r1, a0), p(r1, a1), p(r0, a1), white));
      }
    }
    lines.set_planar_uv(a_.config.turf.grain_cell_m);
    Material m = grain("lines", a_.config.turf.grain * c.wear, 0.0);
    m.decal = true;
    place(add(std::move(lines)), Eigen::Affine3d::Identity(), m, LabelClass::Line);
  }

  void goals() {
    const robots::FieldSpec& f = a_.field;
    const GoalConfig& c = a_.config.goals;
    const double r = 0.5 * f.goalpost_diameter_m;
    const double post_height = f.goal_height_m + f.goalpost_diameter_m;  // up to the crossbar's top
    const double half_span = 0.5 * f.goal_width_m + f.goalpost_diameter_m;
    const int post = add(cylinder_mesh(r, post_height, 24, rgba8(c.post_colour_rgb)));
    const int bar = add(cylinder_mesh(r, 2.0 * half_span, 24, rgba8(c.post_colour_rgb)));
    const int support = add(cylinder_mesh(0.015, 1.0, 8, rgba8(V3(0.35, 0.35, 0.37))));
    Material white;
    white.specular = 0.2f;
    Material grey;
    Material net;
    net.pattern = Pattern::Net;
    net.pattern_amplitude = static_cast<float>(c.net_string_width_m / c.net_mesh_m);
    net.colour_rgb = to_float(c.net_colour_rgb);
    net.double_sided = true;
    net.blend_layer = 2;
    const Eigen::Matrix3d along_y = Eigen::AngleAxisd(M_PI / 2, V3::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d along_x = Eigen::AngleAxisd(M_PI / 2, V3::UnitY()).toRotationMatrix();
    int object = kFirstGoalpostObject;
    for (int sx : {1, -1}) {
      for (int side : {1, -1}) {
        const V2 p = f.goalpost_centre_m(sx, side);
        place(post, placed(V3(p.x(), p.y(), 0.5 * post_height)), white, LabelClass::Goalpost, object);
        SceneObject o;
        o.label = LabelClass::Goalpost;
        o.name = std::string("goalpost_") + (sx > 0 ? "+x" : "-x") + (side > 0 ? "_+y" : "_-y");
        o.centre_m = V3(p.x(), p.y(), 0.5 * post_height);
        o.ground_m = V3(p.x(), p.y(), 0.0);
        a_.static_objects.push_back(o);
        ++object;
      }
      const double x_line = sx * f.goal_line_centre_x_m();
      place(bar, placed(V3(x_line, 0.0, f.goal_height_m + r), along_y), white, LabelClass::Goalpost);
      // the net on a thin frame behind the goal
      const double x_back = sx * (f.half_length_m() + f.goal_depth_m);
      const double y_side = 0.5 * f.goal_width_m + f.goalpost_diameter_m;
      const double depth = std::abs(x_back - x_line);
      const double x_mid = 0.5 * (x_back + x_line);
      for (int side : {1, -1})
        place(support,
              placed(V3(x_back, side * y_side, 0.5 * post_height), Eigen::Matrix3d::Identity(), V3(1, 1, post_height)),
              grey, LabelClass::Background);
      place(support, placed(V3(x_back, 0.0, post_height), along_y, V3(1, 1, 2 * y_side)), grey, LabelClass::Background);
      for (int side : {1, -1})
        place(support, placed(V3(x_mid, side * y_side, post_height), along_x, V3(1, 1, depth)), grey,
              LabelClass::Background);
      Mesh m;
      m.name = "net";
      const Rgba8 w{255, 255, 255, 255};
      const double g = c.net_mesh_m;
      const double h = post_height;
      m.append(quad_mesh(V3(x_back, -y_side, 0), V3(x_back, y_side, 0), V3(x_back, y_side, h), V3(x_back, -y_side, h),
                         w, 2 * y_side / g, h / g));
      for (int side : {1, -1})
        m.append(quad_mesh(V3(x_line, side * y_side, 0), V3(x_back, side * y_side, 0), V3(x_back, side * y_side, h),
                           V3(x_line, side * y_side, h), w, depth / g, h / g));
      m.append(quad_mesh(V3(x_line, -y_side, h), V3(x_back, -y_side, h), V3(x_back, y_side, h), V3(x_line, y_side, h),
                         w, depth / g, 2 * y_side / g));
      place(add(std::move(m)), Eigen::Affine3d::Identity(), net, LabelClass::Background, -1, false);
    }
  }

  void surroundings() {
    const SurroundingsConfig& c = a_.config.surroundings;
    if (!c.enabled) return;
    const robots::FieldSpec& f = a_.field;
    robots::Random random(seed_, "render.surroundings");
    const double ex = f.half_length_m() + f.border_strip_width_m;
    const double ey = f.half_width_m() + f.border_strip_width_m;
    const double wx = ex + c.wall_distance_m, wy = ey + c.wall_distance_m;
    constexpr double kWallCell_m = 0.03;
    auto jitter = [&](const V3& rgb, double amount) {
      return V3(rgb * (1.0 + random.uniform(-amount, amount))).cwiseMin(1.0).eval();
    };

    // floor beyond the turf, just below it
    Mesh floor = ground_rectangle(V2(-wx - 1, -wy - 1), V2(wx + 1, wy + 1), 2.0, rgba8(c.floor_colour_rgb));
    for (Vertex& v : floor.vertices) v.rgba = rgba8(jitter(c.floor_colour_rgb, 0.08));
    floor.set_planar_uv(0.01);
    floor.name = "floor";
    // the cells under the turf never show, and rasterising them cost 0.2 ms of a 4 ms frame
    auto under_turf = [&](std::uint32_t k) {
      const auto& p = floor.vertices[k].position_m;
      return std::abs(p[0]) <= ex && std::abs(p[1]) <= ey;
    };
    std::vector<std::uint32_t> seen;
    for (std::size_t t = 0; t + 2 < floor.indices.size(); t += 3)
      if (!(under_turf(floor.indices[t]) && under_turf(floor.indices[t + 1]) && under_turf(floor.indices[t + 2])))
        seen.insert(seen.end(), floor.indices.begin() + static_cast<std::ptrdiff_t>(t),
                    floor.indices.begin() + static_cast<std::ptrdiff_t>(t) + 3);
    floor.indices = std::move(seen);

    // walls in panels of slightly different paint, one mesh per side (out of view, skipped)
    const std::array<V2, 5> corners = {V2(wx, wy), V2(-wx, wy), V2(-wx, -wy), V2(wx, -wy), V2(wx, wy)};
    const double z_ceiling = std::max(c.ceiling_height_m, c.wall_height_m);
    std::array<Mesh, 4> walls;
    for (int k = 0; k < 4; ++k) {
      walls[k].name = "wall_" + std::to_string(k);
      const V2 a = corners[k], b = corners[k + 1];
      const int panels = std::max(1, static_cast<int>(std::round((b - a).norm() / 4.0)));
      for (int p = 0; p < panels; ++p) {
        const V2 p0 = a + (b - a) * p / panels, p1 = a + (b - a) * (p + 1) / panels;
        walls[k].append(
            wall_quad(p0, p1, 0.0, c.wall_height_m, V2::Zero(), rgba8(jitter(c.wall_colour_rgb, 0.1)), kWallCell_m));
      }
      // the upper part up to the ceiling, darker
      walls[k].append(
          wall_quad(a, b, c.wall_height_m, z_ceiling, V2::Zero(), rgba8(c.wall_colour_rgb * 0.6), kWallCell_m));
    }
    Mesh ceiling =
        quad_mesh(V3(-wx, -wy, z_ceiling), V3(-wx, wy, z_ceiling), V3(wx, wy, z_ceiling), V3(wx, -wy, z_ceiling),
                  rgba8(V3(0.3, 0.3, 0.32)), 2 * wx / kWallCell_m, 2 * wy / kWallCell_m);
    ceiling.name = "ceiling";

    // light panels under the ceiling: emissive
    Mesh lights;
    lights.name = "ceiling_lights";
    for (double x = -ex + 2.0; x <= ex - 2.0 + 1e-9; x += 4.0)
      for (double y = -ey + 2.0; y <= ey - 2.0 + 1e-9; y += 4.0) {
        const double z = z_ceiling - 0.05;
        lights.append(quad_mesh(V3(x - 0.6, y - 0.3, z), V3(x - 0.6, y + 0.3, z), V3(x + 0.6, y + 0.3, z),
                                V3(x + 0.6, y - 0.3, z), rgba8(V3(1.0, 1.0, 0.96))));
      }
    Material emissive;
    emissive.lit = false;

    // boards, spectators and clutter: coloured boxes, in sectors around the field that a
    // camera can skip when they are out of view
    constexpr int kSectors = 8;
    std::array<Mesh, kSectors> props;
    for (int k = 0; k < kSectors; ++k) props[k].name = "props_" + std::to_string(k);
    auto sector = [&](const V3& p) {
      const double a = std::atan2(p.y(), p.x()) + M_PI;
      return std::clamp(static_cast<int>(a / (2.0 * M_PI) * kSectors), 0, kSectors - 1);
    };
    const std::array<V3, 8> palette = {V3(0.85, 0.1, 0.1),  V3(0.1, 0.3, 0.8), V3(0.95, 0.8, 0.1), V3(0.1, 0.6, 0.2),
                                       V3(0.9, 0.45, 0.05), V3(0.6, 0.1, 0.6), V3(0.9, 0.9, 0.9),  V3(0.1, 0.1, 0.1)};
    auto pick = [&](const auto& list) { return list[static_cast<std::size_t>(random.uniform() * list.size())]; };
    auto box = [&](const V3& size, const V3& centre, double yaw, const V3& rgb) {
      props[sector(centre)].append(box_mesh(size, rgba8(rgb)),
                                   placed(centre, Eigen::AngleAxisd(yaw, V3::UnitZ()).toRotationMatrix()));
    };
    const double board_offset = 0.6;
    for (int k = 0; k < 4; ++k) {
      const V2 a = corners[k].cwiseProduct(V2(ex + board_offset, ey + board_offset).cwiseQuotient(V2(wx, wy)));
      const V2 b = corners[k + 1].cwiseProduct(V2(ex + board_offset, ey + board_offset).cwiseQuotient(V2(wx, wy)));
      const double length = (b - a).norm();
      const V2 dir = (b - a) / length;
      const double yaw = std::atan2(dir.y(), dir.x());
      for (double s = 0.5; s + 3.0 <= length; s += 3.2) {
        if (random.uniform() < 0.3) continue;  // gaps between boards
        const V2 centre = a + dir * (s + 1.5);
        const V3 colour = pick(palette), band = pick(palette);
        box(V3(3.0, 0.05, 0.55), V3(centre.x(), centre.y(), 0.275), yaw, colour);
        box(V3(2.2, 0.07, 0.2), V3(centre.x(), centre.y(), 0.3), yaw, band);
      }
    }
    // somewhere in the ring between the boards and the walls
    auto ring_point = [&](double margin) -> std::optional<V2> {
      for (int attempt = 0; attempt < 100; ++attempt) {
        const V2 p(random.uniform(-wx + margin, wx - margin), random.uniform(-wy + margin, wy - margin));
        if (std::abs(p.x()) > ex + board_offset + 0.4 || std::abs(p.y()) > ey + board_offset + 0.4) return p;
      }
      return std::nullopt;  // the walls stand too close for anything between them and the boards
    };
    const std::array<V3, 6> skin = {V3(0.95, 0.8, 0.7), V3(0.85, 0.65, 0.5), V3(0.6, 0.45, 0.33),
                                    V3(0.45, 0.3, 0.2), V3(0.3, 0.2, 0.15),  V3(0.9, 0.75, 0.6)};
    for (int i = 0; i < c.spectators; ++i) {
      const std::optional<V2> at = ring_point(0.4);
      if (!at) break;
      const V2 p = *at;
      const double yaw = std::atan2(-p.y(), -p.x()) + random.uniform(-0.8, 0.8);  // roughly facing the field
      const double height = random.uniform(1.5, 1.9);
      const bool sitting = random.uniform() < 0.3;
      const double leg = sitting ? 0.45 : 0.47 * height;
      const double torso = 0.32 * height;
      const V3 shirt = jitter(pick(palette), 0.2), trousers = jitter(pick(palette), 0.2) * 0.5;
      box(V3(0.3, 0.32, leg), V3(p.x(), p.y(), 0.5 * leg), yaw, trousers);
      box(V3(0.26, 0.44, torso), V3(p.x(), p.y(), leg + 0.5 * torso), yaw, shirt);
      const V3 head(p.x(), p.y(), leg + torso + 0.13);
      props[sector(head)].append(sphere_mesh(0.11, 0, rgba8(pick(skin))), placed(head));
    }
    for (int i = 0; i < c.clutter; ++i) {
      const std::optional<V2> at = ring_point(0.5);
      if (!at) break;
      const V2 p = *at;
      const double yaw = random.uniform(-M_PI, M_PI);
      const V3 colour = jitter(pick(palette), 0.3);
      if (random.uniform() < 0.35) {  // a table with a laptop
        box(V3(1.2, 0.6, 0.04), V3(p.x(), p.y(), 0.74), yaw, V3(0.75, 0.72, 0.65));
        for (double sx : {-0.55, 0.55}) {
          const V2 q = p + Eigen::Rotation2Dd(yaw) * V2(sx, 0.0);
          box(V3(0.05, 0.55, 0.72), V3(q.x(), q.y(), 0.36), yaw, V3(0.2, 0.2, 0.2));
        }
        box(V3(0.34, 0.24, 0.02), V3(p.x(), p.y(), 0.77), yaw + random.uniform(-0.5, 0.5), V3(0.25, 0.25, 0.28));
      } else {
        const V3 size(random.uniform(0.2, 1.0), random.uniform(0.2, 0.8), random.uniform(0.15, 1.1));
        box(size, V3(p.x(), p.y(), 0.5 * size.z()), yaw, colour);
      }
    }
    // near to far, so that llvmpipe's early depth test spares what lies behind
    for (Mesh& m : props)
      if (!m.vertices.empty())
        place(add(std::move(m)), Eigen::Affine3d::Identity(), Material{}, LabelClass::Background);
    const Material wall = grain("wall", 0.2, 0.02);
    for (Mesh& m : walls) place(add(std::move(m)), Eigen::Affine3d::Identity(), wall, LabelClass::Background);
    place(add(std::move(lights)), Eigen::Affine3d::Identity(), emissive, LabelClass::Background);
    place(add(std::move(ceiling)), Eigen::Affine3d::Identity(), wall, LabelClass::Background);
    place(add(std::move(floor)), placed(V3(0, 0, -0.005)), grain("floor", 0.3, 0.03), LabelClass::Background);
  }

  void robot_looks(const std::vector<std::shared_ptr<const robots::RobotModel>>& models) {
    const RobotLookConfig& c = a_.config.robots;
    auto listed = [](const std::vector<std::string>& names, const std::string& name) {
      return std::find(names.begin(), names.end(), name) != names.end();
    };
    for (const auto& model : models) {
      if (std::any_of(a_.robots.begin(), a_.robots.end(), [&](const RobotLook& l) { return l.type == model->name(); }))
        continue;
      RobotLook look;
      look.type = model->name();
      for (const robots::Frame& fr : model->frames())
        if (fr.name.size() >= 4 && fr.name.compare(fr.name.size() - 4, 4, "sole") == 0)
          look.sole_frames.emplace_back(fr.link, fr.X_LinkFrame);
      const auto& links = model->links();
      if (links.size() > static_cast<std::size_t>(kMaxMeshParts))
        throw config::Error("render: robot description '" + look.type + "' has " + std::to_string(links.size()) +
                            " links; at most " + std::to_string(kMaxMeshParts) + " can be drawn");
      look.links = static_cast<int>(links.size());
      for (int team = 0; team < 2; ++team) {
        const V3 team_rgb = team == 0 ? c.team0_colour_rgb : c.team1_colour_rgb;
        Mesh m;
        m.name = look.type + "/team" + std::to_string(team);
        for (std::size_t k = 0; k < links.size(); ++k) {
          const robots::Link& link = links[k];
          const auto part = static_cast<std::uint32_t>(k);
          const Rgba8 colour = rgba8(listed(c.cover_links, link.name) ? c.cover_colour_rgb : c.body_colour_rgb);
          for (const robots::Shape& s : link.visual)
            m.append(shape_mesh(s, colour, 0.0, 0.0), Eigen::Affine3d(s.X_LinkShape), part);
          if (!link.visual.empty() && listed(c.marker_links, link.name) && c.marker_height_m > 0.0) {
            const robots::Shape& s = link.visual.front();
            m.append(shape_mesh(s, rgba8(team_rgb), c.marker_thickness_m, c.marker_height_m),
                     Eigen::Affine3d(s.X_LinkShape), part);
          }
        }
        look.mesh[team] = add(std::move(m));
      }
      a_.robots.push_back(std::move(look));
    }
  }

  void ball(const BallConfig& c) {
    a_.ball_mesh = add(sphere_mesh(1.0, 3, Rgba8{255, 255, 255, 255}));
    std::vector<int> designs = c.designs;
    if (designs.empty())
      for (int d = 0; d < kNumBallDesigns; ++d) designs.push_back(d);
    auto check = [](int d) {
      if (d < 0 || d >= kNumBallDesigns)
        throw config::Error("render.ball: design " + std::to_string(d) + " does not exist (designs are 0.." +
                            std::to_string(kNumBallDesigns - 1) + ")");
    };
    for (int d : designs) check(d);
    if (c.design >= 0) {
      check(c.design);
      a_.ball_design = c.design;
      if (std::find(designs.begin(), designs.end(), c.design) == designs.end()) designs.push_back(c.design);
    } else {
      robots::Random random(seed_, "render.ball_design");
      a_.ball_design = designs[static_cast<std::size_t>(random.uniform() * designs.size())];
    }
    a_.ball_textures.assign(kNumBallDesigns, -1);
    for (int d : designs)
      if (a_.ball_textures[d] < 0) a_.ball_textures[d] = add(ball_texture(d, c.texture_size_px));
  }

  void shadow() {
    a_.shadow_mesh = add(quad_mesh(V3(-1, -1, 0), V3(1, -1, 0), V3(1, 1, 0), V3(-1, 1, 0), Rgba8{0, 0, 0, 255}));
  }

 private:
  Material grain(const std::string& name, double amplitude, double hue_jitter) const {
    Material m;
    m.pattern = Pattern::Grain;
    m.pattern_amplitude = static_cast<float>(amplitude);
    m.hue_jitter = static_cast<float>(hue_jitter);
    m.pattern_seed = static_cast<std::uint32_t>(robots::stream_seed(seed_, "render.grain." + name));
    return m;
  }

  // a shape's mesh, or (inflate > 0) a band of `band_height_m` around it
  static Mesh shape_mesh(const robots::Shape& s, const Rgba8& colour, double inflate, double band_height_m) {
    const bool band = inflate > 0.0;
    switch (s.kind) {
      case robots::Shape::Kind::Box:
        return box_mesh(band ? V3(s.size_m.x() + 2 * inflate, s.size_m.y() + 2 * inflate, band_height_m) : s.size_m,
                        colour);
      case robots::Shape::Kind::Cylinder:
        return cylinder_mesh(s.size_m.x() + inflate, band ? band_height_m : s.size_m.z(), 16, colour);
      case robots::Shape::Kind::Sphere:
        return sphere_mesh(s.size_m.x() + inflate, 2, colour);
    }
    return {};
  }

  SceneAssets& a_;
  std::uint64_t seed_;
};

std::atomic<std::uint64_t> next_assets_id{1};

}  // namespace

Lighting make_lighting(const LightingConfig& c) {
  Lighting l;
  l.sky_ambient_rgb = c.sky_ambient_rgb;
  l.ground_ambient_rgb = c.ground_ambient_rgb;
  auto direction = [](double azimuth, double elevation) {
    return V3(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  };
  l.lights.push_back({direction(c.key_azimuth_rad, c.key_elevation_rad), c.key_colour_rgb});
  if (c.fill_fraction > 0.0)
    l.lights.push_back(
        {direction(c.key_azimuth_rad + M_PI, 0.5 * c.key_elevation_rad), c.fill_fraction * c.key_colour_rgb});
  l.exposure = c.exposure;
  return l;
}

std::shared_ptr<const SceneAssets> build_assets(const robots::FieldSpec& field,
                                                const std::vector<std::shared_ptr<const robots::RobotModel>>& models,
                                                const RenderConfig& config, std::uint64_t seed) {
  auto a = std::make_shared<SceneAssets>();
  a->id = next_assets_id.fetch_add(1);
  a->field = field;
  a->config = config;
  AssetBuilder b(*a, seed);
  b.turf();
  b.lines();
  b.goals();
  b.surroundings();
  b.robot_looks(models);
  b.ball(config.ball);
  b.shadow();
  return a;
}

Scene build_scene(std::shared_ptr<const SceneAssets> assets, const world::GroundTruth& truth,
                  const SceneOptions& options) {
  const SceneAssets& a = *assets;
  Scene s;
  s.time_us = truth.time_us;
  s.lighting = make_lighting(a.config.lighting);
  s.background_rgb = a.config.surroundings.background_rgb;

  Material shadow;
  shadow.pattern = Pattern::Shadow;
  shadow.pattern_amplitude = 0.55f;
  shadow.blend_layer = 1;
  shadow.decal = true;
  shadow.lit = false;
  auto add_shadow = [&](const V3& p, double yaw, double sx, double sy, double opacity) {
    if (opacity <= 0.0) return;
    Instance i;
    i.mesh = a.shadow_mesh;
    i.X_FieldMesh =
        placed(V3(p.x(), p.y(), 0.0), Eigen::AngleAxisd(yaw, V3::UnitZ()).toRotationMatrix(), V3(sx, sy, 1));
    i.material = shadow;
    i.material.opacity = static_cast<float>(std::min(1.0, opacity));
    i.in_label_pass = false;
    s.instances.push_back(i);
  };

  // the ball
  const world::GroundTruthBall& ball = truth.ball;
  const int design = options.ball_design >= 0 ? options.ball_design : a.ball_design;
  if (design >= kNumBallDesigns || a.ball_textures[design] < 0)
    throw config::Error("render: ball design " + std::to_string(design) + " was not baked into the assets");
  {
    Instance i;
    i.mesh = a.ball_mesh;
    i.X_FieldMesh =
        placed(ball.position_m, options.R_FieldBall.normalized().toRotationMatrix(), V3::Constant(ball.radius_m));
    i.material.pattern = Pattern::CubeMap;
    i.material.texture = a.ball_textures[design];
    i.material.specular = static_cast<float>(a.config.ball.specular);
    i.label = LabelClass::Ball;
    i.object = kBallObject;
    s.instances.push_back(i);
    SceneObject o;
    o.label = LabelClass::Ball;
    o.name = "ball";
    o.centre_m = ball.position_m;
    o.ground_m = V3(ball.position_m.x(), ball.position_m.y(), 0.0);
    s.objects.push_back(o);
    const double height = ball.position_m.z() - ball.radius_m;
    add_shadow(ball.position_m, 0.0, 1.2 * ball.radius_m * (1.0 + height), 1.2 * ball.radius_m * (1.0 + height),
               1.0 - height / 1.0);
  }
  s.objects.insert(s.objects.end(), a.static_objects.begin(), a.static_objects.end());

  // the robots, link by link
  for (std::size_t r = 0; r < truth.robots.size(); ++r) {
    const world::GroundTruthRobot& robot = truth.robots[r];
    const auto look =
        std::find_if(a.robots.begin(), a.robots.end(), [&](const RobotLook& l) { return l.type == robot.type; });
    if (look == a.robots.end())
      throw config::Error("render: no robot description '" + robot.type + "' was given to build_assets()");
    if (robot.team < 0 || robot.team > 1) throw config::Error("render: robot team index must be 0 or 1");
    if (robot.X_FieldLink.size() != static_cast<std::size_t>(look->links))
      throw config::Error("render: robot " + std::to_string(r) + " has " + std::to_string(robot.X_FieldLink.size()) +
                          " link poses, its description " + std::to_string(look->links) + " links");
    const int object = kFirstRobotObject + static_cast<int>(r);
    Instance i;
    i.mesh = look->mesh[robot.team];
    i.X_FieldPart = robot.X_FieldLink;
    i.material.specular = 0.15f;
    i.label = LabelClass::Robot;
    i.object = object;
    i.robot = static_cast<int>(r);
    s.instances.push_back(std::move(i));
    V3 centre = V3::Zero();
    for (const Eigen::Isometry3d& X : robot.X_FieldLink) centre += X.translation();
    centre /= static_cast<double>(robot.X_FieldLink.size());
    V3 ground = V3::Zero();
    for (const auto& [link, X_LinkSole] : look->sole_frames) {
      const Eigen::Isometry3d X_FieldSole = robot.X_FieldLink[link] * X_LinkSole;
      const V3 p = X_FieldSole.translation();
      ground += p;
      const V3 forward = X_FieldSole.linear().col(0);
      add_shadow(p, std::atan2(forward.y(), forward.x()), 0.16, 0.1, 0.8 * (1.0 - p.z() / 0.3));
    }
    if (look->sole_frames.empty()) {
      ground = robot.X_FieldTrunk.translation();
    } else {
      ground /= static_cast<double>(look->sole_frames.size());
    }
    ground.z() = 0.0;
    add_shadow(ground, 0.0, 0.4, 0.4, 0.5);
    SceneObject o;
    o.label = LabelClass::Robot;
    o.name = "robot_t" + std::to_string(robot.team) + "_p" + std::to_string(robot.player);
    o.robot = static_cast<int>(r);
    o.team = robot.team;
    o.centre_m = centre;
    o.ground_m = ground;
    s.objects.push_back(o);
  }
  s.instances.insert(s.instances.end(), a.static_instances.begin(), a.static_instances.end());
  s.assets = std::move(assets);
  return s;
}

}  // namespace render
