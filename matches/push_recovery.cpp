#include "matches/push_recovery.h"

#include "matches/controller.h"
#include "matches/robot_stats.h"

#include <cmath>
#include <map>
#include <tuple>

namespace matches {

namespace {

// unit vector from the robot towards where the pendulum hangs
Eigen::Vector3d side_vector(const std::string& direction, double heading_rad) {
  double angle = heading_rad;
  if (direction == "back") angle += M_PI;
  else if (direction == "left") angle += 0.5 * M_PI;
  else if (direction == "right") angle -= 0.5 * M_PI;
  return {std::cos(angle), std::sin(angle), 0.0};
}

// the pendulum waits beside the field, out of the way
const Eigen::Vector3d kParkedPivot_m(0.0, -8.0, 2.8);

}  // namespace

PushRecovery::PushRecovery(const PushRecoveryConfig& config, world::World& world, double robot_mass_kg,
                           RobotController* robot)
    : config_(config), robot_mass_kg_(robot_mass_kg), robot_(robot) {
  for (std::size_t i = 0; i < config_.pushes.size(); ++i)
    if (config_.pushes[i].retraction_m > 0.75 * config_.rope_length_m)
      throw config::Error("push_recovery.pushes[" + std::to_string(i) +
                          "].retraction_m: the rules allow at most 0.75 x rope_length_m");
  world::PendulumSpec spec;
  spec.rope_length_m = config_.rope_length_m;
  spec.bob_radius_m = config_.bob_radius_m;
  spec.restitution = config_.bob_restitution;
  spec.bob_mass_kg = config_.pushes.empty() ? 3.0 : config_.pushes[0].mass_kg;
  prop_ = world.add_pendulum(spec, kParkedPivot_m);
  if (config_.pushes.empty()) phase_ = Phase::idle;
}

void PushRecovery::park(world::World& world) {
  world.set_pendulum(prop_, kParkedPivot_m, kParkedPivot_m - Eigen::Vector3d(0, 0, config_.rope_length_m));
}

void PushRecovery::release(const world::GroundTruth& truth, world::World& world) {
  const PushSpec& push = config_.pushes[next_];
  const world::GroundTruthRobot& r = truth.robots.at(config_.robot);
  com_height_m_ = r.com_m.z();
  hit_height_m_ = r.com_m.z();
  const Eigen::Vector3d out = side_vector(push.direction, world::heading_rad(r.X_FieldTrunk));
  // at the bottom of its swing the bob just reaches the robot at CoM height
  Eigen::Vector3d bottom = r.com_m + out * (config_.clearance_m + config_.bob_radius_m);
  bottom.z() = hit_height_m_;
  const double L = config_.rope_length_m;
  const Eigen::Vector3d pivot = bottom + Eigen::Vector3d(0, 0, L);
  const double D = push.retraction_m;
  const Eigen::Vector3d retracted = pivot + out * D - Eigen::Vector3d(0, 0, std::sqrt(L * L - D * D));
  world.set_pendulum_mass(prop_, push.mass_kg);
  world.set_pendulum(prop_, pivot, retracted);
  impact_speed_mps_ = 0.0;
  fell_ = false;
}

void PushRecovery::tick(const world::GroundTruth& truth, world::World& world) {
  const robots::TimeUs now = truth.time_us;
  const world::GroundTruthRobot& r = truth.robots.at(config_.robot);
  auto record = [&](bool missed) {
    const PushSpec& push = config_.pushes[next_];
    const double L = config_.rope_length_m;
    const double D = push.retraction_m;
    const double H = L - std::sqrt(L * L - D * D);
    const double metric = std::sqrt(H) / com_height_m_ * (push.mass_kg / robot_mass_kg_) * (hit_height_m_ / com_height_m_);
    pushes_.push_back({{"mass_kg", push.mass_kg},
                       {"retraction_m", D},
                       {"direction", push.direction},
                       {"absorbed", !missed && !fell_},
                       {"missed", missed},
                       {"impact_speed_mps", impact_speed_mps_},
                       {"impact_time_s", missed ? nlohmann::json() : nlohmann::json(robots::to_seconds(impact_us_))},
                       {"drop_height_m", H},
                       {"hit_height_m", hit_height_m_},
                       {"metric_M", metric}});
    park(world);
    if (fell_) {
      // a handler stands the robot up where it lies and restarts it, for the next push
      world.place_robot(config_.robot, {r.X_FieldTrunk.translation().x(), r.X_FieldTrunk.translation().y(),
                                        world::heading_rad(r.X_FieldTrunk), 0.0});
      robot_->restart();
    }
    ++next_;
    phase_ = next_ < config_.pushes.size() ? Phase::waiting : Phase::idle;
    phase_since_us_ = now;
  };

  switch (phase_) {
    case Phase::waiting: {
      const robots::TimeUs wait_us =
          robots::from_seconds(next_ == 0 ? config_.first_push_s : config_.pause_s) + (next_ == 0 ? 0 : phase_since_us_);
      if (now >= wait_us) {
        release(truth, world);
        phase_ = Phase::released;
        phase_since_us_ = now;
      }
      break;
    }
    case Phase::released:
      if (truth.props.at(prop_).touching_robot) {
        impact_us_ = now;
        phase_ = Phase::observing;
        phase_since_us_ = now;
      } else if (now - phase_since_us_ > robots::from_seconds(config_.impact_timeout_s)) {
        record(true);
      } else {
        // the bob is fastest just before it hits
        impact_speed_mps_ = std::max(impact_speed_mps_, truth.props.at(prop_).velocity_mps.norm());
      }
      break;
    case Phase::observing:
      if (is_down(r)) fell_ = true;
      if (now - phase_since_us_ >= robots::from_seconds(config_.observe_s)) record(false);
      break;
    case Phase::idle:
      break;
  }
}

nlohmann::json PushRecovery::result() const {
  nlohmann::json j;
  j["pushes"] = pushes_;
  // per mass, direction and retraction: how many of the pushes were absorbed
  using Key = std::tuple<double, std::string, double>;
  std::map<Key, std::pair<int, int>> counts;
  for (const auto& p : pushes_) {
    auto& c = counts[Key{p["mass_kg"].get<double>(), p["direction"].get<std::string>(), p["retraction_m"].get<double>()}];
    ++c.second;
    if (p["absorbed"].get<bool>()) ++c.first;
  }
  // the challenge's unit is a series: the largest retraction at which every push was absorbed
  std::map<std::pair<double, std::string>, double> largest;
  double best_metric = 0.0;
  j["series"] = nlohmann::json::array();
  for (const auto& [key, c] : counts) {
    const auto& [mass, direction, retraction] = key;
    j["series"].push_back({{"mass_kg", mass}, {"direction", direction}, {"retraction_m", retraction},
                           {"absorbed", c.first}, {"pushes", c.second}});
    if (c.first == c.second) {
      auto& l = largest[{mass, direction}];
      l = std::max(l, retraction);
    }
  }
  j["largest_retraction_absorbed"] = nlohmann::json::array();
  for (const auto& [key, retraction] : largest) {
    j["largest_retraction_absorbed"].push_back({{"mass_kg", key.first}, {"direction", key.second}, {"retraction_m", retraction}});
    for (const auto& p : pushes_)
      if (p["mass_kg"].get<double>() == key.first && p["direction"] == key.second &&
          p["retraction_m"].get<double>() == retraction)
        best_metric = std::max(best_metric, p["metric_M"].get<double>());
  }
  j["metric_M"] = best_metric;
  j["robot_mass_kg"] = robot_mass_kg_;
  j["com_height_m"] = com_height_m_;
  return j;
}

}  // namespace matches
