#include "matches/motion_script.h"

namespace matches {

agent::MotionRequest ScriptPlayer::at(robots::TimeUs now_us) {
  agent::MotionRequest request;
  std::size_t reached = 0;
  for (const auto& step : script_.steps) {
    if (robots::from_seconds(step.at_s) > now_us) break;
    request.gait.walk = step.walk;
    request.gait.velocity = step.velocity;
    ++reached;
  }
  for (; kicked_steps_ < reached; ++kicked_steps_) {
    const ScriptStep& step = script_.steps[kicked_steps_];
    if (!step.kick) continue;
    ++kick_.sequence;
    kick_.direction_rad = step.kick_direction_rad;
    kick_.strength = step.kick_strength;
    kick_.ball_m = step.kick_ball_m;
  }
  request.kick = kick_;
  const RandomCommands& r = script_.random;
  if (r.enabled && now_us >= robots::from_seconds(r.start_s)) {
    if (next_random_us_ < 0 || now_us >= next_random_us_) {
      for (int i = 0; i < 3; ++i) random_velocity_[i] = r.range[i] * rng_.uniform(-1.0, 1.0);
      next_random_us_ = now_us + robots::from_seconds(r.period_s);
    }
    request.gait.walk = true;
    request.gait.velocity = random_velocity_;
  }
  return request;
}

}  // namespace matches
