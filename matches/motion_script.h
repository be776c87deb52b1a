// Scripted motion requests for scenarios: what a behaviour would ask of the motion, as data.
#pragma once

#include "agent/motion/motion_control.h"
#include "robots/config/config.h"
#include "robots/random/random.h"

#include <optional>
#include <vector>

namespace matches {

/// From `at_s` on: walk (or stand) with the normalised command `velocity` (forward, left, turn);
/// with `kick`, also request one in-walk kick at `at_s`, as a behaviour would (so that a game's
/// requests before a fall can be played to a lone robot: tools/gait/replay_requests.py).
struct ScriptStep {
  double at_s = 0.0;
  bool walk = true;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  bool kick = false;
  double kick_direction_rad = 0.0;
  double kick_strength = 1.0;
  /// The ball in the robot frame when the kick is requested (m).
  Eigen::Vector2d kick_ball_m = Eigen::Vector2d(0.25, 0.0);
  template <class V>
  void visit(V& v) {
    v("at_s", at_s, {0.0, 1e6});
    v("walk", walk);
    v("velocity", velocity, {-1.0, 1.0});
    v("kick", kick);
    v("kick_direction_rad", kick_direction_rad, {-3.15, 3.15});
    v("kick_strength", kick_strength, {0.0, 1.0});
    v("kick_ball_m", kick_ball_m, {-2.0, 2.0});
  }
};

/// Random omnidirectional commands, a new one every `period_s`: each axis (forward, left, turn)
/// uniform in [-range, range] (the full range by default; 0 leaves an axis out).
struct RandomCommands {
  bool enabled = false;
  double start_s = 1.0;
  double period_s = 2.0;
  Eigen::Vector3d range = Eigen::Vector3d::Ones();
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("start_s", start_s, {0.0, 1e6});
    v("period_s", period_s, {0.1, 1e3});
    v("range", range, {0.0, 1.0});
  }
};

struct MotionScript {
  std::vector<ScriptStep> steps;
  RandomCommands random;
  template <class V>
  void visit(V& v) {
    v("steps", steps);
    v("random", random);
  }
};

/// Plays a MotionScript: the request in force at a given time.
class ScriptPlayer {
 public:
  ScriptPlayer(const MotionScript& script, robots::Random rng) : script_(script), rng_(std::move(rng)) {}
  agent::MotionRequest at(robots::TimeUs now_us);

 private:
  MotionScript script_;
  robots::Random rng_;
  robots::TimeUs next_random_us_ = -1;
  Eigen::Vector3d random_velocity_ = Eigen::Vector3d::Zero();
  /// The kick request in force; its sequence rises once per kicking step reached.
  agent::KickRequest kick_;
  std::size_t kicked_steps_ = 0;
};

}  // namespace matches
