// What drives a simulated robot each control tick: robot I/O in, joint request out.
// The robot software (agent) plugs in here; "stand" holds the standing pose without it.
#pragma once

#include "agent/motion/motion_control.h"
#include "agent/representations/vision.h"
#include "matches/match_config.h"
#include "matches/motion_script.h"
#include "robots/io/robot_io.h"
#include "robots/model/robot_model.h"

#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>
#include <string>

namespace matches {

class RobotController {
 public:
  virtual ~RobotController() = default;
  virtual robots::JointRequest tick(robots::TimeUs now_us, const robots::JointSensorData& joints,
                                    const std::optional<robots::ImuData>& imu) = 0;
  /// A GameController packet as it arrives on the robot's network (688 bytes, unparsed).
  /// Controllers without robot software ignore it.
  virtual void game_controller_packet(std::span<const std::uint8_t> bytes) {}
  /// Return packets (8 bytes each) the robot has sent since the last call.
  virtual std::vector<std::vector<std::uint8_t>> take_return_packets() { return {}; }
  /// The percepts of a camera frame, as the robot's percept provider delivers them.
  virtual void percepts(const agent::VisionPercepts& percepts) {}
  /// A teammate's team message as it arrives on the robot's network (unparsed).
  virtual void team_message(std::span<const std::uint8_t> bytes) {}
  /// Team messages the robot has broadcast since the last call.
  virtual std::vector<std::vector<std::uint8_t>> take_team_messages() { return {}; }
  /// Named internal signals of the robot software for the telemetry log (none without it).
  virtual void telemetry(std::vector<std::pair<std::string, double>>* signals) const {}
  /// The walking velocity (m/s forward, m/s left, rad/s) the robot is asked for at the moment,
  /// as its gait model predicts it for the command; none when it is not asked to walk.
  virtual std::optional<Eigen::Vector3d> commanded_velocity() const { return std::nullopt; }
  /// Restarts the robot software from scratch, as a handler who stands a fallen robot up and
  /// reboots it would; controllers without state have nothing to restart.
  virtual void restart() {}
};

/// The motion layer's signals for the telemetry log: attitude, balance state, gait and Capture
/// Step plan, motion activity.
void motion_telemetry(const agent::MotionControl& motion, std::vector<std::pair<std::string, double>>* signals);

/// Holds the robot's standing pose at full stiffness.
class StandController : public RobotController {
 public:
  explicit StandController(const robots::RobotModel& model);
  robots::JointRequest tick(robots::TimeUs now_us, const robots::JointSensorData& joints,
                            const std::optional<robots::ImuData>& imu) override;

 private:
  robots::JointRequest request_;
};

/// The robot software's motion layer, driven by a scripted behaviour.
class MotionController : public RobotController {
 public:
  MotionController(const robots::RobotModel& model, const agent::MotionControlParams& params,
                   const MotionScript& script, robots::Random rng);
  robots::JointRequest tick(robots::TimeUs now_us, const robots::JointSensorData& joints,
                            const std::optional<robots::ImuData>& imu) override;
  const agent::MotionControl& motion() const { return *motion_; }
  void restart() override;
  void telemetry(std::vector<std::pair<std::string, double>>* signals) const override;
  std::optional<Eigen::Vector3d> commanded_velocity() const override;
  /// A kick request from a scenario; it rides on the script's requests from the next tick on
  /// (as does a kick of the script's own; the newer of the two is in force).
  void request_kick(const agent::KickRequest& kick);

 private:
  const robots::RobotModel& model_;
  agent::MotionControlParams params_;
  std::unique_ptr<agent::MotionControl> motion_;
  agent::CaptureStepPlanner speed_model_;
  agent::GaitParams gait_params_;
  ScriptPlayer script_;
  agent::MotionRequest request_;
  agent::KickRequest kick_;
  std::uint32_t script_kick_sequence_ = 0;
};

/// The controller a player's configuration asks for; `seed` and `name` seed its randomness.
std::unique_ptr<RobotController> make_controller(const PlayerConfig& player, const robots::RobotModel& model,
                                                 const robots::FieldSpec& field, std::uint64_t seed,
                                                 const std::string& name);

}  // namespace matches
