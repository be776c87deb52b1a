// The referee: a GameController state machine plus an automatic referee for the HL AdultSize
// rules, working on ground-truth snapshots.
//
// It never touches physics. Each tick the match runner calls step() with the world's ground
// truth and applies the returned Commands before the next world step, in order:
//
//   PlaceBall   put the ball at rest with its centre at position_m (z is the ball radius);
//   RemoveRobot take the robot out of the game (park it off the turf); while it is penalised
//               the referee ignores its snapshot entirely;
//   PlaceRobot  stand the robot upright, at rest, with its trunk over (x_m, y_m) and heading
//               yaw_rad (field frame); used for returns after a penalty, for relocating
//               illegally positioned robots at SET, for clearing a placed ball and for the
//               shoot-out set-up.
//
// Robots are identified by their index in GroundTruth::robots; the first snapshot fixes that
// roster (team 0/1, player number) and later snapshots must keep it. Time comes only from
// GroundTruth::time_us. Field frame as in robots/field/field_spec.h; team 0 attacks +x in the
// first half (and the first extra-time half) and -x in the second; the shoot-out uses the +x goal.
//
// The runner sends next_packet() at 2 Hz (directly or through GcUdp) and hands every received
// return packet to receive_return_packet(). Malformed return packets are counted and dropped.
//
// Everything it decides is an Event (events(), write_events_jsonl()); results_json() gives the
// score, per-robot penalties and per-kind event counts for result.json.
//
// Internal inconsistency (a changed roster, time running backwards, non-finite positions, a
// contact naming a robot that does not exist) throws Fault; the referee never guesses on.
#pragma once

#include "referee/events.h"
#include "referee/protocol/game_control_data.h"
#include "referee/referee_config.h"
#include "robots/field/field_spec.h"
#include "world/ground_truth.h"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace referee {

/// An internal inconsistency the referee cannot decide on; the message says what and where.
class Fault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Put the ball at rest with its centre at `position_m` (field frame; z is the ball radius).
struct PlaceBall {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
};

/// Take robot `robot_index` out of the game (park it off the turf) until a PlaceRobot returns it.
struct RemoveRobot {
  int robot_index = 0;
};

/// Stand robot `robot_index` upright, at rest, trunk over (x_m, y_m), heading `yaw_rad`.
struct PlaceRobot {
  int robot_index = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

using Command = std::variant<PlaceBall, RemoveRobot, PlaceRobot>;

/// A team as the GameController knows it.
struct TeamSetup {
  std::uint8_t team_number = 0;
  TeamColour colour = TeamColour::kBlue;
  int goalkeeper_player = 1;  ///< player number of the goalkeeper; return packets may change it
};

/// The teams of one game, given at construction.
struct MatchSetup {
  std::array<TeamSetup, 2> teams;  ///< index 0 and 1, as GroundTruthRobot::team
  int players_per_team = 2;        ///< players numbered 1 .. players_per_team (at most 11)
};

/// What the referee keeps about one robot, for result.json and tests.
struct RobotRecord {
  int team = 0;
  int player = 0;
  Penalty penalty = Penalty::kNone;  ///< current penalty
  int secs_till_unpenalised = 0;
  bool sent_off = false;             ///< red card: out for the rest of the game
  int penalties = 0;                 ///< removal penalties received
  robots::TimeUs penalised_us = 0;   ///< time spent removed
  int warnings = 0;
  int yellow_cards = 0;
  int red_cards = 0;
  int goals = 0;                     ///< goals scored (last touch of the scoring team)
  int ball_touches = 0;              ///< touches begun
  int return_packets = 0;            ///< well-formed return packets from this robot
  std::optional<ReturnMessage> last_message;
};

/// Counts of received return packets.
struct ReturnPacketCounts {
  std::int64_t accepted = 0;
  std::int64_t malformed = 0;       ///< failed to decode
  std::int64_t unknown_sender = 0;  ///< decoded, but no such team number or player in this game
};

class Referee {
 public:
  /// Validates `config` and `setup` (throws config::Error naming the key, or Fault).
  Referee(RefereeConfig config, robots::FieldSpec field, MatchSetup setup);
  ~Referee();
  Referee(Referee&&) noexcept;
  Referee& operator=(Referee&&) noexcept;
  Referee(const Referee&) = delete;
  Referee& operator=(const Referee&) = delete;

  /// Advances the game to `truth.time_us` and judges the snapshot; returns the commands to apply
  /// before the next world step. After the game is over it returns nothing.
  std::vector<Command> step(const world::GroundTruth& truth);

  /// The current GameController data (the packet number is that of the last packet sent).
  GameControlData game_control_data() const;
  /// The next packet to send: increments the packet number and encodes the current data.
  std::array<std::uint8_t, kGameControlDataSize> next_packet();

  /// Takes a return packet's bytes; returns true when it was well formed and from a known robot.
  /// Before the first step() no robot is known yet, so every packet counts as an unknown sender.
  bool receive_return_packet(std::span<const std::uint8_t> bytes);
  const ReturnPacketCounts& return_packets() const;

  bool finished() const;
  /// Whether robot `robot` (index as in GroundTruth::robots) is in the game: not penalised and
  /// not sent off. Every robot is before the first step().
  bool in_play(int robot) const;
  Period period() const;
  GameState state() const;
  SecondaryState secondary_state() const;
  /// Goals in regulation and extra time.
  int score(int team) const;
  /// Goals in the penalty shoot-out.
  int shootout_score(int team) const;
  /// The winning team index once finished; nullopt for a draw or while the game runs.
  std::optional<int> winner() const;
  bool ball_in_play() const;
  /// Index of the robot that touched the ball last, or -1.
  int last_touch_robot() const;
  /// Team that touched the ball last, or -1.
  int last_touch_team() const;
  /// +1 when `team` attacks the +x goal in the current period, -1 otherwise.
  int attack_sign(int team) const;

  const std::vector<Event>& events() const;
  /// Number of events of each kind, by to_string(EventKind); sorted, so deterministic.
  std::map<std::string, int> event_counts() const;
  /// One record per robot of the roster (empty before the first step).
  std::vector<RobotRecord> robot_records() const;
  /// Score, winner, per-team and per-robot statistics and event counts, for result.json.
  nlohmann::json results_json() const;

  const RefereeConfig& config() const;
  const robots::FieldSpec& field() const;
  const MatchSetup& setup() const;


 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace referee
