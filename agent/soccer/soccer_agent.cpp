#include "agent/soccer/soccer_agent.h"

#include <algorithm>

namespace agent {

namespace {

std::string random_stream_name(const SoccerAgentParams& p) {
  return "soccer_agent/team" + std::to_string(p.team_number) + "/player" + std::to_string(p.player_number) + "/localization";
}

}  // namespace

SoccerAgent::SoccerAgent(const robots::FieldSpec& field, const SoccerAgentParams& params, std::uint64_t match_seed,
                         VelocityToCommand convert)
    : params_(params),
      match_seed_(match_seed),
      localization_(field, params.localization, robots::Random(match_seed, random_stream_name(params))),
      ball_filter_(params.ball),
      obstacle_tracker_(params.obstacles),
      game_state_(static_cast<std::uint8_t>(params.team_number), static_cast<std::uint8_t>(params.player_number), params.game_state),
      team_receiver_(static_cast<std::uint8_t>(params.team_number), static_cast<std::uint8_t>(params.player_number),
                     params.team_receiver),
      team_sender_(params.team_sender) {
  if (params.behaviour == "baseline") {
    behaviour_ = std::make_unique<BaselineBehaviour>(field, params.baseline, std::move(convert));
  } else {
    behaviour_ = std::make_unique<ForceFieldBehaviour>(field, params.force_field, std::move(convert));
  }
  pose_ = localization_.pose();
}

bool rules_keep_in_own_half(const GameInfo& game) {
  return game.from_game_controller &&
         (game.state == GameInfo::State::initial || game.state == GameInfo::State::set || game.penalised);
}

void SoccerAgent::teammate_ball(LocalizationContext* c) const {
  // the freshest confident teammate ball; one from a teammate that knows the field's ends
  // (anchored) first: an unanchored one may be the mirrored robot
  double best_age_s = params_.teammate_ball_max_age_s;
  for (const auto& t : team_.teammates) {
    const TeamMessage& m = t.message;
    if (!m.ball_valid || !m.pose_valid || m.penalised || m.fallen || m.ball_confidence < params_.teammate_ball_min_confidence ||
        m.pose_confidence < params_.teammate_ball_min_confidence || m.ball_age_s > params_.teammate_ball_max_age_s)
      continue;
    if (c->teammate_ball_anchored && !m.pose_anchored) continue;
    if (m.ball_age_s <= best_age_s || (m.pose_anchored && !c->teammate_ball_anchored)) {
      best_age_s = m.ball_age_s;
      c->teammate_ball_m = m.ball_m;
      c->teammate_ball_anchored = m.pose_anchored;
    }
  }
}

LocalizationContext SoccerAgent::localization_context(const GameInfo& game) const {
  LocalizationContext c;
  c.own_half = rules_keep_in_own_half(game);
  // in play, the teammate ball tells the field's ends apart
  if (game.state == GameInfo::State::playing) teammate_ball(&c);
  return c;
}

std::optional<Eigen::Vector2d> SoccerAgent::reentry_ball_m() const {
  LocalizationContext c;
  teammate_ball(&c);
  if (c.teammate_ball_m) return c.teammate_ball_m;
  if (ball_.valid && pose_.symmetry_anchored) return ball_.position_field_m;
  return std::nullopt;
}

TeamMessage SoccerAgent::team_message(robots::TimeUs now_us, bool fallen) const {
  TeamMessage m;
  m.team_number = static_cast<std::uint8_t>(params_.team_number);
  m.player_number = static_cast<std::uint8_t>(params_.player_number);
  m.time_ms = static_cast<std::uint32_t>((now_us / 1000) & 0xFFFFFFFF);
  m.fallen = fallen;
  m.penalised = game_.penalised;
  m.pose_valid = pose_.valid;
  m.x_m = pose_.X_FieldRobot.x();
  m.y_m = pose_.X_FieldRobot.y();
  m.theta_rad = pose_.X_FieldRobot.rotation_rad;
  m.pose_confidence = pose_.confidence;
  m.pose_anchored = pose_.symmetry_anchored;
  // only the robot's own sightings: a relayed ball would echo between teammates
  m.ball_valid = ball_.valid && !ball_.from_teammate;
  if (m.ball_valid) {
    m.ball_m = ball_.position_field_m;
    m.ball_velocity_mps = ball_.velocity_field_mps;
    m.ball_age_s = ball_.age_s;
    m.ball_confidence = std::clamp(pose_.confidence * (1.0 - ball_.age_s / params_.ball.lost_after_s), 0.0, 1.0);
  }
  m.role = behaviour_output_.role;
  m.time_to_ball_s = behaviour_output_.time_to_ball_s;
  return m;
}

void SoccerAgent::log_localization(const std::filesystem::path& file) {
  if (last_tick_us_) throw std::logic_error("SoccerAgent::log_localization after the first tick");
  localization_log_ = std::make_unique<LocalizationLogWriter>(
      file, LocalizationLogHeader{match_seed_, random_stream_name(params_), localization_.field(), localization_.params()});
}

void SoccerAgent::tick(const SoccerAgentInput& in, SoccerAgentOutput* out) {
  const double dt_s = last_tick_us_ ? std::max(0.0, robots::to_seconds(in.now_us - *last_tick_us_)) : 0.0;
  last_tick_us_ = in.now_us;
  const Pose2 odometry = Pose2::from_isometry(in.odometry_delta);

  for (const auto& bytes : in.team_messages) team_receiver_.receive(bytes, in.now_us);
  team_receiver_.update(in.now_us, &team_);
  game_state_.update(in.now_us, in.game_control, ball_, &game_);

  // events: a new half, a penalty, a fall
  // each localization call goes to the log first, when there is one
  LocalizationLogWriter* const log = localization_log_.get();
  if (game_.from_game_controller && game_.state == GameInfo::State::initial && last_state_ && *last_state_ != GameInfo::State::initial) {
    if (log) log->initial_placement();
    localization_.reset_to_initial_placement();
  }
  if (game_.from_game_controller) last_state_ = game_.state;
  if (game_.penalised != was_penalised_) {
    // the referee puts the robot back on the touch line away from the ball
    const std::optional<Eigen::Vector2d> ball_m = reentry_ball_m();
    if (log) log->penalty_reentry(ball_m);
    localization_.reset_to_penalty_reentry(ball_m);
    ball_filter_.reset();
    obstacle_tracker_.reset();
    was_penalised_ = game_.penalised;
  }
  if (in.fallen != was_fallen_) {
    if (log) log->fall();
    localization_.spread_after_fall();
    was_fallen_ = in.fallen;
  }

  // localization, ball and obstacles; the carried robot's odometry and the lying robot's eyes lie
  const Pose2 motion = game_.penalised ? Pose2() : odometry;
  const bool see = in.percepts && in.percepts->valid && !in.fallen;
  if (log) log->predict(motion, in.now_us);
  localization_.predict(motion, in.now_us);
  if (see) {
    const LocalizationContext context = localization_context(game_);
    if (log) log->update(*in.percepts, context);
    localization_.update(*in.percepts, context);
  }
  pose_ = localization_.pose();
  ball_filter_.predict(dt_s, motion);
  if (see) ball_filter_.update(*in.percepts);
  ball_filter_.provide(in.now_us, pose_, team_, &ball_);
  obstacle_tracker_.predict(dt_s, motion, in.now_us);
  if (see) obstacle_tracker_.update(*in.percepts);
  obstacle_tracker_.provide(pose_, team_, &obstacles_);

  BehaviourInput b;
  b.now_us = in.now_us;
  b.player_number = static_cast<std::uint8_t>(params_.player_number);
  b.fallen = in.fallen;
  b.pose = pose_;
  b.ball = ball_;
  b.obstacles = obstacles_;
  b.team = team_;
  b.game = game_;
  behaviour_->update(b, &behaviour_output_);

  out->gait = behaviour_output_.gait;
  out->kick = behaviour_output_.kick;
  out->head = behaviour_output_.head;
  out->team_message = team_sender_.send(in.now_us, team_message(in.now_us, in.fallen));
  out->pose = pose_;
  out->ball = ball_;
  out->obstacles = obstacles_;
  out->team = team_;
  out->game = game_;
  out->behaviour = behaviour_output_;
}

}  // namespace agent
