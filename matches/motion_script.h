// Scripted motion requests for scenarios: what a behaviour would ask of the motion, as data.
#pragma once

#include "agent/motion/motion_control.h"
#include "robots/config/config.h"
#include "robots/random/random.h"

#include <optional>
#include <vector>

namespace matches {

/// From `at_s` on: walk (or stand) with the normalised command `velocity` (forward, left, turn).
struct ScriptStep {
  double at_s = 0.0;
  bool walk = true;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  template <class V>
  void visit(V& v) {
    v("at_s", at_s, {0.0, 1e6});
    v("walk", walk);
    v("velocity", velocity, {-1.0, 1.0});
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
};

}  // namespace matches
