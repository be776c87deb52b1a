#include "matches/soccer_controller.h"

#include <cmath>

namespace matches {

SoccerController::SoccerController(const robots::RobotModel& model, const robots::FieldSpec& field,
                                   const PlayerConfig& player, std::uint64_t seed)
    : motion_(model, player.motion, agent::default_motions_dir()),
      speed_model_(player.motion.capture_step),
      agent_(field, player.soccer, seed,
             [planner = agent::CaptureStepPlanner(player.motion.capture_step)](const Eigen::Vector3d& velocity) {
               return planner.normalised_command(velocity);
             }),
      head_(model, player.head) {
  if (player.perception == "vision") {
    vision_ = std::make_unique<agent::Vision>(player.vision.agent, robots::CameraModel::from_params(model.camera()));
    camera_pose_.emplace(model);
    joints_per_robot_ = model.actuated_joints().size();
  }
}

void SoccerController::percepts(const agent::VisionPercepts& percepts) {
  percepts_ = percepts;
  ++percept_frames_;
  if (!percepts.balls.empty()) ++percept_frames_with_ball_;
}

agent::NetworkOutput SoccerController::camera_image(const robots::CameraImage& image) {
  // the network only: tick() uses the rest of vision_ meanwhile
  const std::lock_guard lock(network_mutex_);
  return vision_->network().infer(image);
}

void SoccerController::vision_result(robots::TimeUs stamp_us, agent::NetworkOutput output) {
  pending_frame_ = PendingFrame{stamp_us, std::move(output)};
}

void SoccerController::game_controller_packet(std::span<const std::uint8_t> bytes) {
  const auto decoded = referee::decode_game_control_data(bytes);
  if (decoded.ok) {
    game_control_ = decoded.value;
  } else {
    ++bad_packets_;
  }
}

std::vector<std::vector<std::uint8_t>> SoccerController::take_team_messages() {
  std::vector<std::vector<std::uint8_t>> out;
  out.swap(outbox_);
  return out;
}

robots::JointRequest SoccerController::tick(robots::TimeUs now_us, const robots::JointSensorData& joints,
                                            const std::optional<robots::ImuData>& imu) {
  const double dt_s = last_tick_us_ ? robots::to_seconds(now_us - *last_tick_us_) : 0.0;
  last_tick_us_ = now_us;

  // odometry of the last tick: the walking velocity the gait was producing
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  if (motion_.activity() == agent::MotionActivity::gait && motion_.gait_state().mode != agent::GaitState::Mode::standing)
    velocity = speed_model_.speed_mps(motion_.gait_state().filtered_command);
  Eigen::Vector3d delta = velocity * dt_s;
  // the turn from the gyro-integrated yaw: it sees what the gait model cannot (collisions, slips,
  // kicks), and over a tick its drift is negligible
  const agent::AttitudeEstimate& attitude = motion_.attitude();
  if (attitude.valid && last_yaw_rad_) delta.z() = std::remainder(attitude.yaw_rad - *last_yaw_rad_, 2.0 * M_PI);
  last_yaw_rad_ = attitude.valid ? std::optional<double>(attitude.yaw_rad) : std::nullopt;
  // integrated along the arc of a constant velocity over the tick (midpoint heading)
  const agent::Pose2 odometry(agent::Pose2(0.0, 0.0, 0.5 * delta.z()).rotate(delta.head<2>()), delta.z());

  if (pending_frame_) {
    if (const auto X_RobotCamera = camera_poses_.at(pending_frame_->stamp_us))
      percepts(vision_->percepts_from(std::move(pending_frame_->output), pending_frame_->stamp_us, *X_RobotCamera));
    pending_frame_.reset();
  }

  agent::SoccerAgentInput in;
  in.now_us = now_us;
  in.odometry_delta = odometry.to_isometry();
  in.percepts = percepts_.valid ? &percepts_ : nullptr;
  in.game_control = game_control_ ? &*game_control_ : nullptr;
  in.team_messages = inbox_;
  in.fallen = !motion_.standing();
  agent_.tick(in, &output_);
  inbox_.clear();
  if (output_.team_message) outbox_.push_back(std::move(*output_.team_message));

  request_ = {output_.gait, output_.kick, output_.game.penalised};
  robots::JointRequest joints_out = motion_.update(now_us, joints, imu, request_);
  // where the camera was when the encoders were read, for the frames that arrive later
  if (camera_pose_ && motion_.attitude().valid && joints.position_rad.size() == joints_per_robot_)
    camera_poses_.record(joints.stamp_us, camera_pose_->X_RobotCamera(joints, motion_.attitude()));
  if (motion_.activity() == agent::MotionActivity::gait) head_.update(dt_s, output_.head, motion_.attitude(), &joints_out);

  const agent::GaitState& gait = motion_.gait_state();
  if (gait.last_kick_sequence != last_kick_sequence_) {
    last_kick_sequence_ = gait.last_kick_sequence;
    if (!gait.last_kick_rejected) ++kicks_;
  }
  return joints_out;
}

std::optional<Eigen::Vector3d> SoccerController::commanded_velocity() const {
  if (!request_.gait.walk) return std::nullopt;
  return speed_model_.speed_mps(motion_.gait_state().filtered_command);
}

void SoccerController::telemetry(std::vector<std::pair<std::string, double>>* s) const {
  const agent::RobotPose& pose = output_.pose;
  const agent::BallModel& ball = output_.ball;
  // the nearest obstacle the behaviour avoids (robot frame), NaN when there is none
  Eigen::Vector2d obstacle_m(std::nan(""), std::nan(""));
  for (const auto& o : output_.obstacles.obstacles)
    if (std::isnan(obstacle_m.x()) || o.position_robot_m.norm() < obstacle_m.norm()) obstacle_m = o.position_robot_m;
  s->insert(s->end(), {{"est_x_m", pose.X_FieldRobot.x()},
                       {"est_y_m", pose.X_FieldRobot.y()},
                       {"est_theta_rad", pose.X_FieldRobot.rotation_rad},
                       {"pose_confidence", pose.confidence},
                       {"ball_valid", ball.valid ? 1.0 : 0.0},
                       {"ball_x_m", ball.position_robot_m.x()},
                       {"ball_y_m", ball.position_robot_m.y()},
                       {"obstacles", static_cast<double>(output_.obstacles.obstacles.size())},
                       {"nearest_obstacle_x_m", obstacle_m.x()},
                       {"nearest_obstacle_y_m", obstacle_m.y()},
                       {"command_x", request_.gait.velocity.x()},
                       {"command_y", request_.gait.velocity.y()},
                       {"command_turn", request_.gait.velocity.z()},
                       {"walk", request_.gait.walk ? 1.0 : 0.0},
                       {"activity", static_cast<double>(output_.behaviour.activity)},
                       {"role", static_cast<double>(output_.behaviour.role)},
                       {"kicks", static_cast<double>(kicks_)},
                       {"kick_request", static_cast<double>(request_.kick.sequence)},
                       {"kick_direction_rad", request_.kick.direction_rad},
                       {"kick_strength", request_.kick.strength},
                       {"kick_ball_x_m", request_.kick.ball_m.x()},
                       {"kick_ball_y_m", request_.kick.ball_m.y()},
                       {"game_state", static_cast<double>(output_.game.state)},
                       {"set_play", static_cast<double>(output_.game.set_play)},
                       {"set_play_phase", static_cast<double>(output_.game.set_play_phase)},
                       {"penalised", output_.game.penalised ? 1.0 : 0.0},
                       {"keep_distance", output_.game.keep_distance ? 1.0 : 0.0}});
  motion_telemetry(motion_, s);
}

}  // namespace matches
