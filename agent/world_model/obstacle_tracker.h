// Obstacles: other robots seen by vision, tracked in the robot frame. Each tick the tracks move
// by the inverse odometry delta and lose a little confidence (the robot may walk away); a robot
// percept updates the nearest track within the association gate (a low-pass on its position) or
// starts a new one. A track inside a frame's view (VisionPercepts::view_m) that no percept of
// that frame matched loses more: it was looked at and not there. So a robot remembers an
// obstacle it turned its head from, or came too close to see (below the image), and forgets one
// it looks at and does not find. Tracks that fade out or have not been seen for too long are
// dropped. Teammates' reported poses are added as obstacles too, so a robot also avoids a
// teammate it cannot see.
//
// Reads: VisionPercepts (robots), odometry delta, RobotPose, TeamModel. Provides: ObstacleModel.
#pragma once

#include "agent/representations/localization.h"
#include "agent/representations/pose2.h"
#include "agent/representations/vision.h"
#include "agent/representations/world_model.h"
#include "robots/config/config.h"

#include <vector>

namespace agent {

struct ObstacleTrackerParams {
  /// A percept this close to a track's prediction belongs to it (m).
  double association_gate_m = 0.7;
  /// Weight of a new percept in the track's position (0..1).
  double position_gain = 0.4;
  /// Confidence of a new track, added per sighting, lost per second in any case, and lost per
  /// frame that had the track in view and did not see it.
  double initial_confidence = 0.4;
  double confidence_per_sighting = 0.25;
  /// With 0.1 and 0.03 (a robot out of view remembered ~5 s, one in view and not seen forgotten
  /// in 0.6 s) vision games fell more: seeds 1 and 2, 32 and 25 falls against 17 and 19, all
  /// but one within 2 s of touching another robot (2026-12-23). Remembered robots that moved on
  /// bend the walk around places where nobody stands.
  double decay_per_s = 0.3;
  double missed_in_view = 0.0;
  /// Tracks below this confidence, or unseen this long (s), are dropped.
  double min_confidence = 0.1;
  double timeout_s = 5.0;
  int max_obstacles = 8;
  /// Percepts below this confidence are ignored.
  double min_percept_confidence = 0.3;
  /// Teammates' poses become obstacles when their pose confidence is at least this.
  double teammate_min_pose_confidence = 0.3;

  template <class V>
  void visit(V& v) {
    v("association_gate_m", association_gate_m, config::Range{0.05, 5.0});
    v("position_gain", position_gain, config::Range{0.01, 1.0});
    v("initial_confidence", initial_confidence, config::Range{0.0, 1.0});
    v("confidence_per_sighting", confidence_per_sighting, config::Range{0.0, 1.0});
    v("decay_per_s", decay_per_s, config::Range{0.0, 10.0});
    v("missed_in_view", missed_in_view, config::Range{0.0, 1.0});
    v("min_confidence", min_confidence, config::Range{0.0, 1.0});
    v("timeout_s", timeout_s, config::Range{0.1, 120.0});
    v("max_obstacles", max_obstacles, config::Range{1, 64});
    v("min_percept_confidence", min_percept_confidence, config::Range{0.0, 1.0});
    v("teammate_min_pose_confidence", teammate_min_pose_confidence, config::Range{0.0, 1.0});
  }
};

class ObstacleTracker {
 public:
  explicit ObstacleTracker(const ObstacleTrackerParams& params = {});

  /// Moves the tracks by the odometry delta X_PrevNow and decays them over `dt_s`.
  void predict(double dt_s, const Pose2& odometry_delta, robots::TimeUs now_us);
  /// Associates the robot percepts of a new frame.
  void update(const VisionPercepts& percepts);
  /// Fills the model: the vision tracks plus the teammates' reported poses.
  void provide(const RobotPose& pose, const TeamModel& team, ObstacleModel* model) const;
  void reset() { tracks_.clear(); }
  const std::vector<Obstacle>& tracks() const { return tracks_; }

 private:
  ObstacleTrackerParams params_;
  std::vector<Obstacle> tracks_;
  robots::TimeUs last_frame_us_ = -1;
  robots::TimeUs now_us_ = 0;
};

}  // namespace agent
