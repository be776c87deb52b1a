// The simulated robot running the whole soccer software: each control tick it hands what the
// robot senses and hears (joints, IMU, percepts from its percept provider, GameController
// packets, team messages) to the SoccerAgent and MotionControl, exactly as the agent program on
// the real robot would, and returns the joint request.
//
// Per tick: odometry of the last tick -> SoccerAgent (localization, world model, behaviour) ->
// MotionControl (gait, kicks, falls) -> HeadControl (head joints). Odometry is what the robot
// computes itself: the gait's filtered command converted to a walking velocity by the Capture
// Step model (the speed the walk scenarios measured for each command), integrated over the tick;
// none while standing, falling, lying or getting up.
//
// With vision perception the robot software also has its camera thread: camera_image() runs the
// vision network on a camera frame as it arrives (the runner calls it on a worker thread, beside
// tick()); its output comes back to the control loop with vision_result(), and the next tick
// turns it into percepts with the camera's pose at the frame's exposure time, interpolated from
// the poses the robot's kinematics and attitude estimate gave at the recent ticks.
#pragma once

#include "agent/motion/motion_control.h"
#include "agent/soccer/head_control.h"
#include "agent/soccer/soccer_agent.h"
#include "agent/vision/camera_pose.h"
#include "agent/vision/vision.h"
#include "matches/controller.h"
#include "referee/protocol/game_control_data.h"

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <vector>

namespace matches {

class SoccerController : public RobotController {
 public:
  /// `seed` is the match seed (the agent derives its streams from it and its team and number).
  /// With `player.perception` vision it loads the vision network (throws agent::VisionModelError
  /// when the model does not fit).
  SoccerController(const robots::RobotModel& model, const robots::FieldSpec& field, const PlayerConfig& player,
                   std::uint64_t seed);

  robots::JointRequest tick(robots::TimeUs now_us, const robots::JointSensorData& joints,
                            const std::optional<robots::ImuData>& imu) override;
  void game_controller_packet(std::span<const std::uint8_t> bytes) override;
  void percepts(const agent::VisionPercepts& percepts) override;
  void team_message(std::span<const std::uint8_t> bytes) override { inbox_.emplace_back(bytes.begin(), bytes.end()); }
  std::vector<std::vector<std::uint8_t>> take_team_messages() override;
  void telemetry(std::vector<std::pair<std::string, double>>* signals) const override;
  std::optional<Eigen::Vector3d> commanded_velocity() const override;

  /// Whether it runs the vision network (perception: vision).
  bool has_vision() const { return vision_ != nullptr; }
  /// The camera thread: the vision network on one camera frame. Safe to call from another
  /// thread while tick() runs; calls of one robot run one at a time.
  agent::NetworkOutput camera_image(const robots::CameraImage& image);
  /// The camera thread's output for the frame exposed at `stamp_us`, handed to the control loop;
  /// the next tick makes percepts of the newest one.
  void vision_result(robots::TimeUs stamp_us, agent::NetworkOutput output);

  /// The agent's outputs of the last tick (estimated pose, ball, game state, behaviour).
  const agent::SoccerAgentOutput& agent_output() const { return output_; }
  const agent::MotionControl& motion() const { return motion_; }
  /// Kicks the gait has started (requests it took, not rejected ones).
  int kicks() const { return kicks_; }
  /// GameController packets that failed to decode.
  int bad_game_controller_packets() const { return bad_packets_; }
  /// The percepts of the newest camera frame that reached the agent.
  const agent::VisionPercepts& latest_percepts() const { return percepts_; }
  /// Writes the agent's localization log to `file`, before the first tick (localization_log.h).
  void log_localization(const std::filesystem::path& file) { agent_.log_localization(file); }
  /// The open localization log, if any: the runner adds the truth where it samples the estimate.
  agent::LocalizationLogWriter* localization_log() { return agent_.localization_log(); }
  /// Camera frames whose percepts reached the agent, and those among them that showed a ball.
  int percept_frames() const { return percept_frames_; }
  int percept_frames_with_ball() const { return percept_frames_with_ball_; }

 private:
  agent::MotionControl motion_;
  agent::CaptureStepPlanner speed_model_;
  agent::SoccerAgent agent_;
  agent::HeadControl head_;
  std::optional<referee::GameControlData> game_control_;
  agent::VisionPercepts percepts_;
  std::vector<std::vector<std::uint8_t>> inbox_;
  std::vector<std::vector<std::uint8_t>> outbox_;
  agent::SoccerAgentOutput output_;
  agent::MotionRequest request_;
  std::optional<robots::TimeUs> last_tick_us_;
  std::optional<double> last_yaw_rad_;  ///< the attitude estimate's yaw at the last tick
  std::uint32_t last_kick_sequence_ = 0;
  int kicks_ = 0;
  int bad_packets_ = 0;
  int percept_frames_ = 0;
  int percept_frames_with_ball_ = 0;
  // vision perception only
  std::unique_ptr<agent::Vision> vision_;
  std::mutex network_mutex_;  ///< the network serves one camera frame at a time
  std::optional<agent::CameraPoseEstimator> camera_pose_;
  std::size_t joints_per_robot_ = 0;  ///< servos; the first ticks have no readings yet
  agent::CameraPoseHistory camera_poses_;
  struct PendingFrame {
    robots::TimeUs stamp_us = 0;
    agent::NetworkOutput output;
  };
  std::optional<PendingFrame> pending_frame_;
};

}  // namespace matches
