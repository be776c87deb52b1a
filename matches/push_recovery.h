// The push-recovery technical challenge (HL AdultSize 2022, challenge A): the robot walks on the
// spot; a pendulum — a cushioned bob of m_B on a rope of length L — is retracted by D and
// released to hit it at CoM height. A push is absorbed when the robot has not fallen within
// the observation time after the impact. Ranking metric M = (sqrt(H) / h_c) (m_B / m_R) (h_i / h_c)
// with H = L - sqrt(L^2 - D^2) the drop height, m_R the robot's mass, h_c its CoM height and h_i
// the hit height.
#pragma once

#include "robots/config/config.h"
#include "world/world.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace matches {

class RobotController;

struct PushSpec {
  double mass_kg = 3.0;
  double retraction_m = 0.5;       ///< D: horizontal distance the bob is pulled back
  std::string direction = "front"; ///< where the pendulum hits the robot: its front or its back
  template <class V>
  void visit(V& v) {
    v("mass_kg", mass_kg, {0.5, 20.0});
    v("retraction_m", retraction_m, {0.0, 1.5});
    v("direction", direction, config::Choices{{"front", "back", "left", "right"}});
  }
};

struct PushRecoveryConfig {
  bool enabled = false;
  int robot = 0;                    ///< index of the robot pushed, in match-file order
  double rope_length_m = 1.75;      ///< L (1.5-2 m)
  double bob_radius_m = 0.1;
  double bob_restitution = 0.2;     ///< the cushion
  double first_push_s = 6.0;        ///< the robot is walking on the spot by then
  double clearance_m = 0.14;        ///< from the CoM to the bob's surface at the bottom of the swing
  double observe_s = 4.0;           ///< after the impact
  double pause_s = 2.0;             ///< between pushes
  double impact_timeout_s = 3.0;    ///< a release that hits nothing within this is recorded as a miss
  std::vector<PushSpec> pushes;
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("robot", robot, {0, 21});
    v("rope_length_m", rope_length_m, {0.5, 3.0});
    v("bob_radius_m", bob_radius_m, {0.02, 0.5});
    v("bob_restitution", bob_restitution, {0.0, 1.0});
    v("first_push_s", first_push_s, {0.0, 1e4});
    v("clearance_m", clearance_m, {0.0, 1.0});
    v("observe_s", observe_s, {0.5, 60.0});
    v("pause_s", pause_s, {0.0, 60.0});
    v("impact_timeout_s", impact_timeout_s, {0.5, 60.0});
    v("pushes", pushes);
  }
};

/// Drives the challenge from the runner: one call per control tick, on ground truth.
class PushRecovery {
 public:
  /// Adds the pendulum to `world`; throws config::Error for a retraction beyond 0.75 L. `robot`
  /// drives the pushed robot: after a fall it is stood up and restarted, so that every push of
  /// a series meets a robot walking on the spot (not one still in its get-up motion).
  PushRecovery(const PushRecoveryConfig& config, world::World& world, double robot_mass_kg, RobotController* robot);

  void tick(const world::GroundTruth& truth, world::World& world);
  bool done() const { return next_ >= config_.pushes.size() && phase_ == Phase::idle; }
  /// pushes[], the largest retraction absorbed per mass and direction, and M.
  nlohmann::json result() const;

 private:
  enum class Phase { waiting, released, observing, idle };
  void release(const world::GroundTruth& truth, world::World& world);
  void park(world::World& world);

  PushRecoveryConfig config_;
  double robot_mass_kg_;
  RobotController* robot_;
  int prop_ = -1;
  Phase phase_ = Phase::waiting;
  std::size_t next_ = 0;
  robots::TimeUs phase_since_us_ = 0;
  double com_height_m_ = 0.0;
  double hit_height_m_ = 0.0;
  double impact_speed_mps_ = 0.0;
  robots::TimeUs impact_us_ = -1;
  bool fell_ = false;
  nlohmann::json pushes_ = nlohmann::json::array();
};

}  // namespace matches
