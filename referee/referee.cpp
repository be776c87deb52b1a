#include "referee/referee.h"

#include "referee/geometry.h"
#include "referee/referee_impl.h"

#include <algorithm>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

namespace referee {

int ceil_seconds(TimeUs t_us) {
  if (t_us >= 0) return static_cast<int>((t_us + robots::kUsPerSecond - 1) / robots::kUsPerSecond);
  return -static_cast<int>((-t_us) / robots::kUsPerSecond);
}

std::string fixed(double value, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << value;
  return s.str();
}

Durations::Durations(const RefereeConfig& c)
    : initial(robots::from_seconds(c.initial_duration_s)),
      ready(robots::from_seconds(c.ready_duration_s)),
      set(robots::from_seconds(c.set_duration_s)),
      half(robots::from_seconds(c.half_duration_s)),
      half_time_break(robots::from_seconds(c.half_time_break_s)),
      extra_half(robots::from_seconds(c.extra_half_duration_s)),
      shootout_trial(robots::from_seconds(c.shootout_trial_s)),
      shootout_set(robots::from_seconds(c.shootout_set_s)),
      shootout_ball_rest(robots::from_seconds(c.shootout_ball_rest_s)),
      in_play_timeout(robots::from_seconds(c.ball_in_play_timeout_s)),
      placement(robots::from_seconds(c.placement_s)),
      positioning(robots::from_seconds(c.positioning_s)),
      removal(robots::from_seconds(c.removal_s)),
      penalty(robots::from_seconds(c.penalty_duration_s)),
      fallen(robots::from_seconds(c.fallen_timeout_s)),
      off_turf(robots::from_seconds(c.off_turf_timeout_s)),
      holding(robots::from_seconds(c.ball_holding_timeout_s)),
      pushing_contact(robots::from_seconds(c.pushing_contact_s)),
      pushing_window(robots::from_seconds(c.pushing_window_s)),
      foul_immunity(robots::from_seconds(c.foul_immunity_s)),
      stuck(robots::from_seconds(c.stuck_timeout_s)),
      charging_velocity_window(robots::from_seconds(c.charging_velocity_window_s)) {}

void validate(const RefereeConfig& c, const std::string& path) {
  auto key = [&](const char* name) { return path.empty() ? std::string(name) : path + "." + name; };
  if (c.pushing_contact_s >= c.pushing_window_s)
    throw config::Error(key("pushing_contact_s") + ": " + fixed(c.pushing_contact_s) +
                        " must be less than pushing_window_s (" + fixed(c.pushing_window_s) + ")");
  if (c.foul_ball_distance_m > c.pushing_ball_vicinity_m)
    throw config::Error(key("foul_ball_distance_m") + ": " + fixed(c.foul_ball_distance_m) +
                        " must not exceed pushing_ball_vicinity_m (" + fixed(c.pushing_ball_vicinity_m) + ")");
  if (c.goal_kick_spot != "centre_line" && c.goal_kick_spot != "goal_area")
    throw config::Error(key("goal_kick_spot") + ": '" + c.goal_kick_spot + "' is not one of: centre_line, goal_area");
}

Referee::Impl::Impl(RefereeConfig c, robots::FieldSpec f, MatchSetup s)
    : config(std::move(c)), field(f), setup(s), dur(config) {
  validate(config);
  robots::validate(field);
  if (setup.players_per_team < 1 || setup.players_per_team > static_cast<int>(kMaxPlayers))
    throw Fault("referee: players_per_team " + std::to_string(setup.players_per_team) + " is not in 1.." +
                std::to_string(kMaxPlayers));
  for (int t = 0; t < 2; ++t) {
    const TeamSetup& team = setup.teams[t];
    const std::string name = "referee: team " + std::to_string(t);
    if (team.team_number == kDroppedBallTeam)
      throw Fault(name + ": team number " + std::to_string(kDroppedBallTeam) + " is reserved for a dropped ball");
    if (!is_valid(team.colour)) throw Fault(name + ": colour " + to_string(team.colour) + " is not defined");
    if (team.goalkeeper_player < 1 || team.goalkeeper_player > setup.players_per_team)
      throw Fault(name + ": goalkeeper_player " + std::to_string(team.goalkeeper_player) + " is not in 1.." +
                  std::to_string(setup.players_per_team));
  }
  if (setup.teams[0].team_number == setup.teams[1].team_number)
    throw Fault("referee: both teams have team number " + std::to_string(setup.teams[0].team_number));
  if (setup.teams[0].colour == setup.teams[1].colour)
    throw Fault("referee: both teams wear " + to_string(setup.teams[0].colour));
  clock_left_us = dur.half;
  state_left_us = dur.initial;
  kick_off_team = config.first_kick_off_team;
}

void Referee::Impl::check_snapshot(const world::GroundTruth& s) {
  const auto finite = [](const auto& v) { return v.allFinite(); };
  if (!started) {
    // built aside and kept only when the whole roster is valid
    std::vector<RobotState> roster;
    std::set<std::pair<int, int>> seen;
    for (std::size_t i = 0; i < s.robots.size(); ++i) {
      const world::GroundTruthRobot& r = s.robots[i];
      const std::string who = "referee: robot " + std::to_string(i);
      if (r.team != 0 && r.team != 1) throw Fault(who + " has team " + std::to_string(r.team) + " (expected 0 or 1)");
      if (r.player < 1 || r.player > setup.players_per_team)
        throw Fault(who + " has player number " + std::to_string(r.player) + " (expected 1.." +
                    std::to_string(setup.players_per_team) + ")");
      if (!seen.insert({r.team, r.player}).second)
        throw Fault(who + ": team " + std::to_string(r.team) + " has two robots with player number " +
                    std::to_string(r.player));
      RobotState entry;
      entry.record.team = r.team;
      entry.record.player = r.player;
      roster.push_back(entry);
    }
    robots = std::move(roster);
  } else {
    if (s.time_us < now_us)
      throw Fault("referee: time went backwards from " + std::to_string(now_us) + " us to " +
                  std::to_string(s.time_us) + " us");
    if (s.robots.size() != robots.size())
      throw Fault("referee: the snapshot has " + std::to_string(s.robots.size()) + " robots, the game " +
                  std::to_string(robots.size()));
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (s.robots[i].team != robots[i].record.team || s.robots[i].player != robots[i].record.player)
        throw Fault("referee: robot " + std::to_string(i) + " was team " + std::to_string(robots[i].record.team) +
                    " player " + std::to_string(robots[i].record.player) + ", the snapshot says team " +
                    std::to_string(s.robots[i].team) + " player " + std::to_string(s.robots[i].player));
    }
  }
  if (!finite(s.ball.position_m) || !finite(s.ball.velocity_mps))
    throw Fault("referee: the ball's position or velocity is not finite at " + std::to_string(s.time_us) + " us");
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const world::GroundTruthRobot& r = s.robots[i];
    if (!finite(r.X_FieldTrunk.matrix()) || !finite(r.trunk_velocity_mps))
      throw Fault("referee: robot " + std::to_string(i) + "'s trunk pose or velocity is not finite at " +
                  std::to_string(s.time_us) + " us");
    for (const auto& X : r.X_FieldLink)
      if (!finite(X.translation()))
        throw Fault("referee: robot " + std::to_string(i) + " has a non-finite link position at " +
                    std::to_string(s.time_us) + " us");
  }
  for (const world::GroundTruthRobotContact& c : s.robot_contacts) {
    const int n = static_cast<int>(s.robots.size());
    if (c.robot_a < 0 || c.robot_a >= n || c.robot_b < 0 || c.robot_b >= n || c.robot_a == c.robot_b)
      throw Fault("referee: a robot contact names robots " + std::to_string(c.robot_a) + " and " +
                  std::to_string(c.robot_b) + " of " + std::to_string(n));
  }
}

std::vector<Command> Referee::Impl::step(const world::GroundTruth& s) {
  check_snapshot(s);
  commands.clear();
  truth = &s;
  const bool first = !started;
  const TimeUs dt = first ? 0 : s.time_us - now_us;
  now_us = s.time_us;
  record_velocities();
  if (first) {
    started = true;
    last_ball_inside_m = s.ball.position_m;
    record(EventKind::kPeriod, -1, -1, "first half");
    enter_initial();
  } else if (period != Period::kGameOver) {
    advance_clocks(dt);
    update_touches();
    if (rules_apply()) {
      check_incapable(dt);
      check_pushing(dt);
    }
    if (state == GameState::kPlaying && in_regular_period() && !interruption) {
      check_ball();
      if (state == GameState::kPlaying && !interruption) check_stuck(dt);
      if (state == GameState::kPlaying && !interruption) check_ball_holding(dt);
    }
    if (state == GameState::kPlaying && period == Period::kPenaltyShootout) check_shootout_ball(dt);
    run_timers();
  }
  truth = nullptr;
  return std::move(commands);
}

Eigen::Vector2d Referee::Impl::trunk_xy(int robot) const {
  return truth->robots[robot].X_FieldTrunk.translation().head<2>();
}

double Referee::Impl::trunk_yaw(int robot) const { return yaw_of(truth->robots[robot].X_FieldTrunk); }

void Referee::Impl::record_velocities() {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    auto& recent = robots[i].recent_velocities_mps;
    recent.emplace_back(now_us, truth->robots[i].trunk_velocity_mps.head<2>());
    while (recent.size() > 1 && recent.front().first <= now_us - dur.charging_velocity_window) recent.pop_front();
  }
}

Eigen::Vector2d Referee::Impl::walking_velocity_xy(int robot) const {
  const auto& recent = robots[robot].recent_velocities_mps;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const auto& [t, v] : recent) sum += v;
  return recent.empty() ? sum : sum / static_cast<double>(recent.size());
}

bool Referee::Impl::is_goalkeeper(int robot) const {
  return robots[robot].record.player == setup.teams[team_of(robot)].goalkeeper_player;
}

int Referee::Impl::secs_remaining() const { return ceil_seconds(clock_left_us); }

void Referee::Impl::record(EventKind kind, int team, int robot, std::string reason) {
  Event e;
  e.time_us = now_us;
  e.secs_remaining = secs_remaining();
  e.period = period;
  e.state = state;
  e.kind = kind;
  e.team = team;
  e.robot = robot;
  e.player = robot >= 0 ? robots[robot].record.player : 0;
  e.reason = std::move(reason);
  events.push_back(std::move(e));
}

GameControlData Referee::Impl::data() const {
  auto clamp16 = [](int v) {
    return static_cast<std::int16_t>(std::clamp(v, static_cast<int>(std::numeric_limits<std::int16_t>::min()),
                                                static_cast<int>(std::numeric_limits<std::int16_t>::max())));
  };
  auto clamp8 = [](int v) { return static_cast<std::uint8_t>(std::clamp(v, 0, 255)); };
  GameControlData d;
  d.packet_number = packet_number;
  d.players_per_team = static_cast<std::uint8_t>(setup.players_per_team);
  d.game_type = config.knock_out ? GameType::kPlayoff : GameType::kRoundRobin;
  d.state = state;
  d.first_half = period == Period::kFirstHalf || period == Period::kExtraFirstHalf;
  d.kick_off_team = kick_off_team < 0 ? kDroppedBallTeam : setup.teams[kick_off_team].team_number;
  d.secondary_state = interruption ? interruption->kind : base_secondary();
  if (interruption) {
    d.secondary_state_info[0] = setup.teams[interruption->team].team_number;
    d.secondary_state_info[1] = static_cast<std::uint8_t>(interruption->phase);
  }
  d.drop_in_team = drop_in_team < 0 ? 0 : setup.teams[drop_in_team].team_number;
  d.drop_in_time = since_drop_in_us < 0
                       ? kNoDropInTime
                       : static_cast<std::uint16_t>(std::min<TimeUs>(since_drop_in_us / robots::kUsPerSecond, 0xFFFE));
  d.secs_remaining = clamp16(secs_remaining());
  // the secondary clock shows whatever the game waits for: a state's end, a phase's end, the ball in play
  int secondary_s = 0;
  if (state != GameState::kPlaying && period != Period::kGameOver) {
    secondary_s = ceil_seconds(state_left_us);
  } else if (interruption) {
    secondary_s = ceil_seconds(interruption->phase_left_us);
  } else if (restart != Restart::kNone && period != Period::kPenaltyShootout) {
    secondary_s = ceil_seconds(in_play_left_us);
  }
  d.secondary_time = clamp16(secondary_s);
  for (int t = 0; t < 2; ++t) {
    TeamInfo& info = d.teams[t];
    info.team_number = setup.teams[t].team_number;
    info.team_colour = setup.teams[t].colour;
    info.score = clamp8(goals[t] + shootout.goals[t]);
    info.penalty_shot = clamp8(shootout.shots[t]);
    info.single_shots = shootout.single_shots[t];
  }
  for (const RobotState& r : robots) {
    RobotInfo& info = d.teams[r.record.team].players[r.record.player - 1];
    info.penalty = r.record.penalty;
    info.secs_till_unpenalised = r.record.sent_off || r.benched ? 0 : clamp8(ceil_seconds(r.penalty_left_us));
    info.number_of_warnings = clamp8(r.record.warnings);
    info.yellow_card_count = clamp8(r.record.yellow_cards);
    info.red_card_count = clamp8(r.record.red_cards);
    info.goal_keeper = r.record.player == setup.teams[r.record.team].goalkeeper_player;
  }
  return d;
}

bool Referee::Impl::receive(std::span<const std::uint8_t> bytes) {
  const Decoded<ReturnData> packet = decode_return_data(bytes);
  if (!packet.ok) {
    ++returns.malformed;
    return false;
  }
  int robot = -1;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotState& r = robots[i];
    if (setup.teams[r.record.team].team_number == packet.value.team && r.record.player == packet.value.player)
      robot = static_cast<int>(i);
  }
  if (robot < 0) {
    ++returns.unknown_sender;
    return false;
  }
  ++returns.accepted;
  RobotRecord& rec = robots[robot].record;
  ++rec.return_packets;
  rec.last_message = packet.value.message;
  if (packet.value.message == ReturnMessage::kGoalkeeper && setup.teams[rec.team].goalkeeper_player != rec.player) {
    setup.teams[rec.team].goalkeeper_player = rec.player;
    record(EventKind::kGoalkeeper, rec.team, robot, "the robot announced itself as goalkeeper");
  }
  return true;
}

// ---- public API -------------------------------------------------------------------------

Referee::Referee(RefereeConfig config, robots::FieldSpec field, MatchSetup setup)
    : impl_(std::make_unique<Impl>(std::move(config), field, setup)) {}
Referee::~Referee() = default;
Referee::Referee(Referee&&) noexcept = default;
Referee& Referee::operator=(Referee&&) noexcept = default;

std::vector<Command> Referee::step(const world::GroundTruth& truth) { return impl_->step(truth); }

GameControlData Referee::game_control_data() const { return impl_->data(); }

std::array<std::uint8_t, kGameControlDataSize> Referee::next_packet() {
  ++impl_->packet_number;
  return encode(impl_->data());
}

bool Referee::receive_return_packet(std::span<const std::uint8_t> bytes) { return impl_->receive(bytes); }
const ReturnPacketCounts& Referee::return_packets() const { return impl_->returns; }

bool Referee::finished() const { return impl_->period == Period::kGameOver; }

bool Referee::in_play(int robot) const {
  if (robot < 0 || robot >= static_cast<int>(impl_->robots.size())) return true;
  const RobotRecord& r = impl_->robots[robot].record;
  return r.penalty == Penalty::kNone && !r.sent_off;
}
Period Referee::period() const { return impl_->period; }
GameState Referee::state() const { return impl_->state; }
SecondaryState Referee::secondary_state() const {
  return impl_->interruption ? impl_->interruption->kind : impl_->base_secondary();
}
int Referee::score(int team) const { return impl_->goals.at(team); }
int Referee::shootout_score(int team) const { return impl_->shootout.goals.at(team); }

std::optional<int> Referee::winner() const {
  if (!finished()) return std::nullopt;
  const auto& g = impl_->goals;
  const auto& s = impl_->shootout.goals;
  if (g[0] != g[1]) return g[0] > g[1] ? 0 : 1;
  if (s[0] != s[1]) return s[0] > s[1] ? 0 : 1;
  return std::nullopt;
}

bool Referee::ball_in_play() const { return impl_->ball_in_play; }
int Referee::last_touch_robot() const { return impl_->last_touch_robot; }
int Referee::last_touch_team() const { return impl_->last_touch_team; }
int Referee::attack_sign(int team) const { return impl_->attack_sign(team); }
const std::vector<Event>& Referee::events() const { return impl_->events; }

std::map<std::string, int> Referee::event_counts() const {
  std::map<std::string, int> counts;
  for (const Event& e : impl_->events) ++counts[to_string(e.kind)];
  return counts;
}

std::vector<RobotRecord> Referee::robot_records() const {
  std::vector<RobotRecord> out;
  for (const RobotState& r : impl_->robots) {
    RobotRecord rec = r.record;
    rec.secs_till_unpenalised = r.record.sent_off || r.benched ? 0 : std::max(0, ceil_seconds(r.penalty_left_us));
    out.push_back(rec);
  }
  return out;
}

nlohmann::json Referee::results_json() const {
  const Impl& m = *impl_;
  nlohmann::json j;
  j["finished"] = finished();
  j["period"] = to_string(m.period);
  j["score"] = {m.goals[0], m.goals[1]};
  const bool shootout = m.shootout.shots[0] + m.shootout.shots[1] > 0;
  j["shootout_score"] = shootout ? nlohmann::json{m.shootout.goals[0], m.shootout.goals[1]} : nlohmann::json();
  const std::optional<int> w = winner();
  j["winner"] = w ? nlohmann::json(*w) : nlohmann::json();
  const std::vector<RobotRecord> records = robot_records();
  nlohmann::json teams = nlohmann::json::array();
  for (int t = 0; t < 2; ++t) {
    int penalties = 0, warnings = 0, yellow = 0, red = 0;
    for (const RobotRecord& r : records) {
      if (r.team != t) continue;
      penalties += r.penalties;
      warnings += r.warnings;
      yellow += r.yellow_cards;
      red += r.red_cards;
    }
    teams.push_back({{"team_number", m.setup.teams[t].team_number},
                     {"colour", to_string(m.setup.teams[t].colour)},
                     {"goals", m.goals[t]},
                     {"shootout_goals", m.shootout.goals[t]},
                     {"shootout_shots", m.shootout.shots[t]},
                     {"penalties", penalties},
                     {"warnings", warnings},
                     {"yellow_cards", yellow},
                     {"red_cards", red}});
  }
  j["teams"] = teams;
  nlohmann::json robots = nlohmann::json::array();
  for (std::size_t i = 0; i < records.size(); ++i) {
    const RobotRecord& r = records[i];
    robots.push_back({{"index", i},
                      {"team", r.team},
                      {"player", r.player},
                      {"penalty", to_string(r.penalty)},
                      {"penalties", r.penalties},
                      {"penalised_s", robots::to_seconds(r.penalised_us)},
                      {"warnings", r.warnings},
                      {"yellow_cards", r.yellow_cards},
                      {"red_cards", r.red_cards},
                      {"sent_off", r.sent_off},
                      {"goals", r.goals},
                      {"ball_touches", r.ball_touches},
                      {"return_packets", r.return_packets}});
  }
  j["robots"] = robots;
  j["event_counts"] = event_counts();
  j["return_packets"] = {{"accepted", m.returns.accepted},
                         {"malformed", m.returns.malformed},
                         {"unknown_sender", m.returns.unknown_sender}};
  return j;
}

const RefereeConfig& Referee::config() const { return impl_->config; }
const robots::FieldSpec& Referee::field() const { return impl_->field; }
const MatchSetup& Referee::setup() const { return impl_->setup; }

}  // namespace referee
