// A match file: the world, the teams and their robots, the duration and the seed.
// Loaded as layers (the file, then --set assignments) and validated before anything runs.
#pragma once

#include "agent/motion/motion_control.h"
#include "agent/soccer/head_control.h"
#include "agent/soccer/soccer_agent.h"
#include "agent/vision/vision.h"
#include "matches/motion_script.h"
#include "matches/getup_trials.h"
#include "matches/kick_trials.h"
#include "matches/oracle_perception.h"
#include "matches/push_recovery.h"
#include "referee/gc_udp.h"
#include "referee/referee_config.h"
#include "render/render_config.h"
#include "robots/config/config.h"
#include "world/world_spec.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace matches {

struct PoseConfig {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  template <class V>
  void visit(V& v) {
    v("x_m", x_m, {-20.0, 20.0});
    v("y_m", y_m, {-20.0, 20.0});
    v("yaw_rad", yaw_rad, {-7.0, 7.0});
  }
};

/// Vision perception of a soccer player: its head camera rendered from the world (at the camera's
/// rate and size from the robot description) through the robot software's vision (agent::Vision:
/// the network, heatmap peaks, segmentation, projection with the robot's own camera pose). The
/// agent's vision parameters sit at this level (`network.model_file`, `ball.threshold`, ...).
struct VisionPerceptionConfig {
  /// Exposure to percepts in the robot's control loop (us): the frame's way from a USB camera of
  /// this class into memory (~30 ms) and the network's run on the robot's computer (~10 ms).
  int latency_us = 40000;
  /// The simulated image sensor: exposure, white balance, vignetting, noise.
  render::CameraConfig sensor;
  agent::VisionParams agent;

  template <class V>
  void visit(V& v) {
    v("latency_us", latency_us, {0, 1000000});
    v("sensor", sensor);
    agent.visit(v);
  }
};

struct PlayerConfig {
  int number = 1;                    ///< player number, from 1
  std::string type = "nimbro_op2x";  ///< a folder under robots/ with a robot.yaml
  /// What drives the robot: "stand" holds the standing pose (no robot software); "motion"
  /// runs the robot software's motion layer on the robot's sensors, driven by `script`;
  /// "soccer" runs the whole soccer software (perception, localization, world model,
  /// behaviour, head control, motion).
  std::string controller = "stand";
  PoseConfig pose;
  double drop_height_m = 0.0;
  agent::MotionControlParams motion;
  MotionScript script;
  /// Soccer players: where the percepts come from. "vision": the rendered head camera through
  /// the robot's vision network (`vision`); "oracle": ground truth with a noise model
  /// (OraclePerception, `oracle`).
  std::string perception = "vision";
  /// Soccer players: "force_field" (seed paper section 5) or "baseline" (chase and kick).
  std::string behaviour = "force_field";
  OraclePerceptionParams oracle;
  VisionPerceptionConfig vision;
  /// The soccer agent's modules; its team_number, player_number and behaviour come from the
  /// team and the player and may only repeat them.
  agent::SoccerAgentParams soccer;
  agent::HeadControlParams head;
  template <class V>
  void visit(V& v) {
    v("number", number, {1, 11});
    v("type", type);
    v("controller", controller, config::Choices{{"stand", "motion", "soccer"}});
    v("pose", pose);
    v("drop_height_m", drop_height_m, {0.0, 1.0});
    v("motion", motion);
    v("script", script);
    v("perception", perception, config::Choices{{"vision", "oracle"}});
    v("behaviour", behaviour, config::Choices{{"force_field", "baseline"}});
    v("oracle", oracle);
    v("vision", vision);
    v("soccer", soccer);
    v("head", head);
  }
};

struct TeamConfig {
  int number = 1;             ///< GameController team number
  std::string colour = "blue";
  std::vector<PlayerConfig> players;
  template <class V>
  void visit(V& v) {
    v("number", number, {0, 255});
    v("colour", colour,
      config::Choices{{"blue", "red", "yellow", "black", "white", "green", "orange", "purple", "brown", "gray"}});
    v("players", players);
  }
};

struct BallConfig {
  PoseConfig position;  ///< yaw unused
  template <class V>
  void visit(V& v) {
    v("position", position);
  }
};

/// The GameController referee; without it the match is an unrefereed scenario.
struct RefereeSection {
  bool enabled = false;
  referee::RefereeConfig rules;
  /// Also send every GameController packet over UDP and listen for return packets.
  bool gc_udp = false;
  referee::GcUdpConfig udp;
  /// Agents hear the GameController this often (HL: twice a second).
  int packet_period_us = 500000;
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("rules", rules);
    v("gc_udp", gc_udp);
    v("udp", udp);
    v("packet_period_us", packet_period_us, {10000, 10000000});
  }
};

/// The team's wireless channel between teammates, with the limits the HL rules put on it: a
/// message larger than the limit or over a robot's rate budget is dropped; the rest arrive
/// after the latency, at the receivers' next control tick.
struct TeamChannelConfig {
  int max_message_bytes = 128;
  double max_rate_hz = 2.0;  ///< messages per second per robot
  int latency_us = 20000;
  template <class V>
  void visit(V& v) {
    v("max_message_bytes", max_message_bytes, {1, 65507});
    v("max_rate_hz", max_rate_hz, {0.1, 100.0});
    v("latency_us", latency_us, {0, 10000000});
  }
};

/// A per-tick CSV log of one robot: ground truth and the robot software's internal signals.
struct TelemetryConfig {
  bool enabled = false;
  int robot = 0;
  /// Every soccer robot writes localization_<robot id>.log into the output folder: its
  /// localization's inputs and the truth at each sample, for build/bin/localization_replay.
  bool localization_logs = false;
  template <class V>
  void visit(V& v) {
    v("enabled", enabled);
    v("robot", robot, {0, 21});
    v("localization_logs", localization_logs);
  }
};

struct MatchConfig {
  std::string name = "match";
  double duration_s = 60.0;
  std::int64_t seed = 1;
  int agent_period_us = 10000;  ///< the robot control loop (100 Hz)
  /// Per-robot mean velocities in result.json are measured from this time to the end.
  double measure_from_s = 0.0;
  world::WorldSpec world;
  BallConfig ball;
  std::vector<TeamConfig> teams;
  RefereeSection referee;
  PushRecoveryConfig push_recovery;
  GetupConfig getup;
  KickTrialsConfig kick_trials;
  TelemetryConfig telemetry;
  TeamChannelConfig team_channel;
  /// How the world looks to the cameras (turf, lines, goals, ball design, hall, lighting).
  render::RenderConfig render;
  /// The overview camera of `--video`: fixed 8 m up, 11 m out from the centre on the -y side,
  /// the whole field in view; 10 frames per second are enough to follow a game.
  render::OverviewCameraConfig video{.rate_hz = 10.0};

  template <class V>
  void visit(V& v) {
    v("name", name);
    v("duration_s", duration_s, {0.0, 24.0 * 3600.0});
    v("seed", seed, {0.0, 9.0e15});
    v("agent_period_us", agent_period_us, {1000, 100000});
    v("measure_from_s", measure_from_s, {0.0, 24.0 * 3600.0});
    v("world", world);
    v("ball", ball);
    v("teams", teams);
    v("referee", referee);
    v("push_recovery", push_recovery);
    v("getup", getup);
    v("kick_trials", kick_trials);
    v("telemetry", telemetry);
    v("team_channel", team_channel);
    v("render", render);
    v("video", video);
  }
};

/// Command-line overrides, applied after the file (later wins).
struct Overrides {
  std::vector<std::string> set;     ///< "key.path=value"
  std::optional<std::int64_t> seed;
  std::optional<double> duration_s;
  bool gc_udp = false;  ///< --gc-udp: send the GameController packets over UDP too
};

/// Loads, merges and validates; throws config::Error naming the file or --set and the key.
MatchConfig load_match(const std::filesystem::path& file, const Overrides& overrides);

/// Checks what the per-field ranges cannot: two teams, distinct numbers, step divides the agent period.
void validate(const MatchConfig& match, const std::string& origin);

}  // namespace matches
