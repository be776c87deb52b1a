// The simulated world: one deterministic Bullet multibody world holding the field, the ball,
// the goals and the humanoids, stepped at a fixed step. Bullet stays behind this header.
//
// Robots are driven only through the robot I/O types: a JointRequest goes to the servo models
// (after the command latency); JointSensorData and ImuData come back as the robot's driver
// would deliver them (after their latency). Everything else here is ground truth, for the
// referee, the renderer, the match runner and tests.
#pragma once

#include "robots/io/robot_io.h"
#include "robots/model/robot_model.h"
#include "world/ground_truth.h"
#include "world/world_spec.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace world {

/// The physics produced a non-finite or runaway state; the message names the body and time.
class PhysicsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where a robot is put: field position of its trunk, heading, and the height of its lowest
/// point above the turf; pitch and roll tilt the trunk (pitch +pi/2 lays it face down).
struct RobotPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  double drop_height_m = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
};

/// A pendulum: a cushioned spherical bob on a rope from a fixed pivot (the push-recovery
/// challenge). The rope is modelled as a rigid rod: it is taut through the swing that matters.
struct PendulumSpec {
  double bob_mass_kg = 3.0;
  double bob_radius_m = 0.1;
  double rope_length_m = 1.75;
  double restitution = 0.2;  ///< the cushion
};

class World {
 public:
  /// `seed` seeds every sensor noise source (each by its own stable name).
  World(const WorldSpec& spec, std::uint64_t seed);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldSpec& spec() const;
  robots::TimeUs time_us() const;
  robots::TimeUs step_us() const;

  /// Adds a humanoid in its standing pose at `pose`, servos holding that pose; returns its index.
  int add_robot(std::shared_ptr<const robots::RobotModel> model, int team, int player, const RobotPose& pose);
  int num_robots() const;
  const robots::RobotModel& robot_model(int robot) const;

  /// Advances the world by one physics step. Throws PhysicsError on a blow-up.
  void step();

  /// Queues a joint request for `robot`; its servos act on it after the command latency.
  void command(int robot, const robots::JointRequest& request);
  /// The same for a request sent at `sent_us` (at most now) that the caller hands over only now:
  /// its arrival, `sent_us` + the command latency, must not have passed a step already taken
  /// (std::logic_error otherwise), so the servos see it when they would have.
  void command(int robot, const robots::JointRequest& request, robots::TimeUs sent_us);
  /// Servo readings as delivered now (sampled one sensor latency ago).
  robots::JointSensorData joint_sensors(int robot);
  /// The newest IMU sample delivered by now, if any.
  std::optional<robots::ImuData> imu(int robot);

  /// The true state now.
  GroundTruth ground_truth() const;

  /// Puts the ball at rest (or moving) at `position_m`.
  void place_ball(const Eigen::Vector3d& position_m, const Eigen::Vector3d& velocity_mps = Eigen::Vector3d::Zero(),
                  const Eigen::Vector3d& angular_velocity_radps = Eigen::Vector3d::Zero());
  /// Lifts `robot` off and puts it down at `pose` in its standing pose, at rest, servos holding it.
  void place_robot(int robot, const RobotPose& pose);
  /// Sets a robot's whole state (trunk pose and actuated joints), at rest; for scenarios and tests.
  void set_robot_state(int robot, const Eigen::Isometry3d& X_FieldTrunk, const std::vector<double>& q_actuated_rad);
  /// Adds a pendulum hanging from `pivot_m`; returns its prop index.
  int add_pendulum(const PendulumSpec& spec, const Eigen::Vector3d& pivot_m);
  /// Moves a pendulum's pivot and puts its bob at rest at `bob_position_m` (rope taut: the bob
  /// must be one rope length from the pivot, else std::invalid_argument).
  void set_pendulum(int prop, const Eigen::Vector3d& pivot_m, const Eigen::Vector3d& bob_position_m);
  /// Changes a pendulum's bob mass (kg).
  void set_pendulum_mass(int prop, double bob_mass_kg);

  /// Adds a force (field frame, N) at a point of a link (link frame, m) during the next step only.
  void apply_force(int robot, int link, const Eigen::Vector3d& force_N, const Eigen::Vector3d& point_link_m);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace world
