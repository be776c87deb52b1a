// The soccer agent: one robot's soccer software for one 100 Hz tick, from what the robot senses
// and hears to what it asks of the motion layer and says to its teammates.
//
// Module graph (each module reads named representations and provides one; no module calls
// another):
//
//   module              reads                                                 provides
//   TeamReceiver        team message bytes                                    TeamModel
//   GameStateTracker    GameControlData, BallModel (of the previous tick)     GameInfo
//   FieldLocalization   odometry delta, VisionPercepts, GameInfo, TeamModel   RobotPose
//   BallFilter          odometry delta, VisionPercepts, RobotPose, TeamModel  BallModel
//   ObstacleTracker     odometry delta, VisionPercepts, RobotPose, TeamModel  ObstacleModel
//   Behaviour           RobotPose, BallModel, ObstacleModel, TeamModel,       BehaviourOutput (GaitCommand,
//   (force field or      GameInfo, fallen                                      KickRequest, HeadRequest, role)
//    baseline)
//   TeamSender          RobotPose, BallModel, BehaviourOutput, GameInfo       team message bytes (rate-limited)
//
// Events: a fall widens the localization's spread (when it starts and when the robot is up
// again) and percepts are ignored while lying; a removal penalty re-initialises localization at
// the re-entry poses (when it starts and ends), forgets ball and obstacles, and ignores odometry
// while the robot is carried; entering INITIAL (a new half) re-initialises at the touch lines.
// Localization holds to the own half in INITIAL, READY and SET and while penalised.
//
// Deterministic: the only random source is the localization's, seeded from the match seed and a
// stable name of the robot; nothing depends on wall time.
#pragma once

#include "agent/behaviour/baseline_behaviour.h"
#include "agent/behaviour/behaviour.h"
#include "agent/behaviour/force_field_behaviour.h"
#include "agent/localization/field_localization.h"
#include "agent/localization/localization_log.h"
#include "agent/representations/vision.h"
#include "agent/world_model/ball_filter.h"
#include "agent/world_model/game_state_tracker.h"
#include "agent/world_model/obstacle_tracker.h"
#include "agent/world_model/team_message_codec.h"
#include "agent/world_model/team_receiver.h"
#include "referee/protocol/game_control_data.h"
#include "robots/config/config.h"
#include "robots/field/field_spec.h"
#include "robots/io/time.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace agent {

struct SoccerAgentParams {
  int team_number = 1;
  int player_number = 1;
  /// "force_field" (seed paper §5) or "baseline" (chase and kick).
  std::string behaviour = "force_field";
  /// A teammate's ball counts for the localization's symmetry prior when its report is this
  /// young (s) and both its ball and its pose are this confident.
  double teammate_ball_max_age_s = 0.5;
  double teammate_ball_min_confidence = 0.5;
  FieldLocalizationParams localization;
  BallFilterParams ball;
  ObstacleTrackerParams obstacles;
  GameStateTrackerParams game_state;
  TeamSenderParams team_sender;
  TeamReceiverParams team_receiver;
  BehaviourParams force_field;
  BaselineParams baseline;

  template <class V>
  void visit(V& v) {
    v("team_number", team_number, config::Range{0, 255});
    v("player_number", player_number, config::Range{1, 11});
    v("behaviour", behaviour, config::Choices{{"force_field", "baseline"}});
    v("teammate_ball_max_age_s", teammate_ball_max_age_s, config::Range{0.0, 10.0});
    v("teammate_ball_min_confidence", teammate_ball_min_confidence, config::Range{0.0, 1.0});
    v("localization", localization);
    v("ball", ball);
    v("obstacles", obstacles);
    v("game_state", game_state);
    v("team_sender", team_sender);
    v("team_receiver", team_receiver);
    v("force_field", force_field);
    v("baseline", baseline);
  }
};

/// What the agent gets per tick.
struct SoccerAgentInput {
  robots::TimeUs now_us = 0;
  /// X_PrevNow: the robot frame now in the robot frame of the previous tick (odometry).
  Eigen::Isometry2d odometry_delta = Eigen::Isometry2d::Identity();
  /// The latest camera frame's percepts; a frame is new when its stamp changes (null: none yet).
  const VisionPercepts* percepts = nullptr;
  /// The latest GameController packet, decoded by the caller (null: none received yet).
  const referee::GameControlData* game_control = nullptr;
  /// Team message bytes received since the last tick, in arrival order.
  std::span<const std::vector<std::uint8_t>> team_messages;
  /// The robot is falling or lying (FallState is not upright).
  bool fallen = false;
};

/// What the agent provides per tick.
struct SoccerAgentOutput {
  GaitCommand gait;
  KickRequest kick;
  HeadRequest head;
  /// Bytes to broadcast to the team now, when the rate limit allows a message.
  std::optional<std::vector<std::uint8_t>> team_message;
  /// The representations of this tick, for diagnostics.
  RobotPose pose;
  BallModel ball;
  ObstacleModel obstacles;
  TeamModel team;
  GameInfo game;
  BehaviourOutput behaviour;
};

/// Whether the rules hold the robot in its own half now, the localization's symmetry prior:
/// INITIAL and SET (after READY the referee moves whoever is elsewhere) and while penalised (it
/// re-enters there). Not READY: it may start anywhere, e.g. near the opponent goal after a goal,
/// and the prior would then pull the estimate to the mirror image.
bool rules_keep_in_own_half(const GameInfo& game);

class SoccerAgent {
 public:
  /// `match_seed` seeds the localization (with a stable name from the team and player numbers);
  /// `convert` maps walking velocities to the gait's normalised command (optional).
  SoccerAgent(const robots::FieldSpec& field, const SoccerAgentParams& params, std::uint64_t match_seed,
              VelocityToCommand convert = {});

  void tick(const SoccerAgentInput& input, SoccerAgentOutput* output);

  const FieldLocalization& localization() const { return localization_; }
  const SoccerAgentParams& params() const { return params_; }

  /// From now on writes the localization's inputs to `file` (localization_log.h); before the
  /// first tick only, so that a replay starts where the agent did.
  void log_localization(const std::filesystem::path& file);
  /// The open localization log, if any (the simulator adds its truth samples to it).
  LocalizationLogWriter* localization_log() { return localization_log_.get(); }

 private:
  /// The best teammate ball for the localization context (unset when none qualifies).
  void teammate_ball(LocalizationContext* context) const;
  LocalizationContext localization_context(const GameInfo& game) const;
  /// Where the ball is for the re-entry hypotheses: a teammate's, else the own ball if the
  /// robot knows the field's ends.
  std::optional<Eigen::Vector2d> reentry_ball_m() const;
  TeamMessage team_message(robots::TimeUs now_us, bool fallen) const;

  SoccerAgentParams params_;
  std::uint64_t match_seed_;
  FieldLocalization localization_;
  std::unique_ptr<LocalizationLogWriter> localization_log_;
  BallFilter ball_filter_;
  ObstacleTracker obstacle_tracker_;
  GameStateTracker game_state_;
  TeamReceiver team_receiver_;
  TeamSender team_sender_;
  std::unique_ptr<Behaviour> behaviour_;

  std::optional<robots::TimeUs> last_tick_us_;
  bool was_fallen_ = false;
  bool was_penalised_ = false;
  std::optional<GameInfo::State> last_state_;
  // the representations, kept between ticks
  RobotPose pose_;
  BallModel ball_;
  ObstacleModel obstacles_;
  TeamModel team_;
  GameInfo game_;
  BehaviourOutput behaviour_output_;
};

}  // namespace agent
