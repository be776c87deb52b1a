// Spots for the ball and for robots, and the commands that put them there.

#include "referee/geometry.h"
#include "referee/referee_impl.h"

#include <algorithm>
#include <cmath>

namespace referee {

void Referee::Impl::place_ball(const Eigen::Vector2d& spot) {
  const Eigen::Vector3d p(spot.x(), spot.y(), truth->ball.radius_m);
  commands.emplace_back(PlaceBall{p});
  last_ball_inside_m = p;
}

void Referee::Impl::place_robot(int robot, const Eigen::Vector2d& p, double yaw) {
  commands.emplace_back(PlaceRobot{robot, p.x(), p.y(), yaw});
  // a robot put down upright starts its fallen and off-turf timers afresh
  robots[robot].fallen_us = 0;
  robots[robot].off_turf_us = 0;
  robots[robot].holding_us = 0;
}

void Referee::Impl::remove_robot(int robot) { commands.emplace_back(RemoveRobot{robot}); }

bool Referee::Impl::spot_free(const Eigen::Vector2d& p, int ignore, const std::vector<Eigen::Vector2d>& taken) const {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const int robot = static_cast<int>(i);
    if (robot == ignore || !robots[i].active()) continue;
    if ((trunk_xy(robot) - p).norm() < config.spot_clearance_m) return false;
  }
  for (const Eigen::Vector2d& q : taken)
    if ((q - p).norm() < config.spot_clearance_m) return false;
  return true;
}

// Own half's touch line at the height of the own penalty mark, on the side away from the ball;
// when that is taken, the next spot towards the halfway line, then towards the goal line, every
// reentry_spacing_m.
Eigen::Vector2d Referee::Impl::reentry_spot(int robot, const std::vector<Eigen::Vector2d>& taken) const {
  const int own = -attack_sign(team_of(robot));
  const double x0 = own * (field.half_length_m() - field.penalty_mark_distance_m);
  const double side = ball_xy().y() >= 0 ? -1.0 : 1.0;
  const double y = side * (field.half_width_m() - 0.5 * field.line_width_m);
  const double x_max = field.half_length_m() - 0.5 * field.line_width_m;
  const double step = config.reentry_spacing_m;
  const int steps = static_cast<int>(std::ceil(field.length_m / step));
  for (int k = 0; k <= 2 * steps; ++k) {
    const int n = (k + 1) / 2;
    const double x = n == 0 ? x0 : x0 + (k % 2 == 1 ? -own : own) * n * step;
    if (own * x < 0 || std::abs(x) > x_max) continue;
    if (spot_free({x, y}, robot, taken)) return {x, y};
  }
  return {x0, y};
}

// The own penalty mark, or the next free spot beside it across the field, every reentry_spacing_m.
Eigen::Vector2d Referee::Impl::relocation_spot(int robot, const std::vector<Eigen::Vector2d>& taken) const {
  const int own = -attack_sign(team_of(robot));
  const double x = own * (field.half_length_m() - field.penalty_mark_distance_m);
  const double y_max = field.half_width_m() - 0.5 * field.line_width_m;
  const double step = config.reentry_spacing_m;
  const int steps = static_cast<int>(std::ceil(field.width_m / step));
  for (int k = 0; k <= 2 * steps; ++k) {
    const int n = (k + 1) / 2;
    const double y = n == 0 ? 0.0 : (k % 2 == 1 ? 1 : -1) * n * step;
    if (std::abs(y) > y_max) continue;
    if (spot_free({x, y}, robot, taken)) return {x, y};
  }
  return {x, 0.0};
}

void Referee::Impl::clear_ball_spot(const Eigen::Vector2d& spot) {
  const double clearance = config.ball_clearance_m;
  std::vector<Eigen::Vector2d> taken;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const int robot = static_cast<int>(i);
    if (!robots[i].active()) continue;
    const Eigen::Vector2d d = trunk_xy(robot) - spot;
    if (d.norm() >= clearance) continue;
    // straight away from the ball; a robot right on the spot steps towards the field's centre, or its own half
    Eigen::Vector2d away = d;
    if (away.norm() < 1e-6) away = spot.norm() > 1e-6 ? Eigen::Vector2d(-spot) : Eigen::Vector2d(-attack_sign(team_of(robot)), 0.0);
    const Eigen::Vector2d target = free_spot_around(spot, clearance, std::atan2(away.y(), away.x()), robot, taken);
    taken.push_back(target);
    place_robot(robot, target, trunk_yaw(robot));
    record(EventKind::kBallPlaced, team_of(robot), robot,
           "moved to (" + fixed(target.x()) + ", " + fixed(target.y()) + "), " + fixed((target - spot).norm()) +
               " m from the placed ball");
  }
}

// On the circle of `radius` around `centre`, the free spot nearest to the direction
// `direction_rad` (every 15 degrees either way), then the same on circles further out, every
// spot_clearance_m: two robots moved away from the ball together must not land on each other.
Eigen::Vector2d Referee::Impl::free_spot_around(const Eigen::Vector2d& centre, double radius, double direction_rad,
                                               int robot, const std::vector<Eigen::Vector2d>& taken) const {
  constexpr double kAngleStep_rad = M_PI / 12.0;
  const Eigen::Vector2d first = clamp_to_field(field, centre + radius * Eigen::Vector2d(std::cos(direction_rad), std::sin(direction_rad)));
  for (int ring = 0; ring < 4; ++ring) {
    const double r = radius + ring * config.spot_clearance_m;
    for (int k = 0; k <= 24; ++k) {
      const double angle = direction_rad + ((k + 1) / 2) * kAngleStep_rad * (k % 2 == 1 ? 1.0 : -1.0);
      const Eigen::Vector2d p = clamp_to_field(field, centre + r * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
      if ((p - centre).norm() >= radius - 1e-9 && spot_free(p, robot, taken)) return p;
    }
  }
  return first;
}

Eigen::Vector2d Referee::Impl::throw_in_spot(const Eigen::Vector3d& exit) const {
  const double side = exit.y() >= 0 ? 1.0 : -1.0;
  const double x_max = field.half_length_m() - 0.5 * field.line_width_m;
  return {std::clamp(exit.x(), -x_max, x_max), side * (field.half_width_m() - 0.5 * field.line_width_m)};
}

Eigen::Vector2d Referee::Impl::goal_kick_spot(const Eigen::Vector3d& exit) const {
  const double goal = exit.x() >= 0 ? 1.0 : -1.0;
  const double side = exit.y() >= 0 ? 1.0 : -1.0;
  if (config.goal_kick_spot == "goal_area")
    return {goal * (field.half_length_m() - field.goal_area_length_m), side * 0.5 * field.goal_area_width_m};
  return {0.0, side * (field.half_width_m() - 0.5 * field.line_width_m)};
}

Eigen::Vector2d Referee::Impl::corner_spot(const Eigen::Vector3d& exit) const {
  const double goal = exit.x() >= 0 ? 1.0 : -1.0;
  const double side = exit.y() >= 0 ? 1.0 : -1.0;
  return {goal * (field.half_length_m() - 0.5 * field.line_width_m),
          side * (field.half_width_m() - 0.5 * field.line_width_m)};
}

}  // namespace referee
