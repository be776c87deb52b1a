// The world's fixed description: physics settings, turf, ball and goals. The changing state
// lives in World (Bullet) and is read out as GroundTruth.
#pragma once

#include "robots/field/field_spec.h"

namespace world {

struct PhysicsParams {
  int step_us = 1000;          ///< fixed physics step
  int solver_iterations = 12;  ///< sequential-impulse iterations per step
  double erp = 0.2;            ///< contact and joint error reduction per step
  double gravity_mps2 = 9.81;

  template <class V>
  void visit(V& v) {
    v("step_us", step_us, {100, 10000});
    v("solver_iterations", solver_iterations, {1, 200});
    v("erp", erp, {0.0, 1.0});
    v("gravity_mps2", gravity_mps2, {0.0, 30.0});
  }
};

/// Artificial turf, about 30 mm pile. Contact values are given per pair of materials.
struct TurfParams {
  double foot_friction = 1.0;     ///< rubber studs on artificial grass
  double body_friction = 0.5;     ///< anything else of a robot that lands on the turf
  double ball_friction = 0.6;
  /// Coefficient of restitution of a ball dropped on the turf (FIFA rebound test, docs/physics.md).
  double ball_restitution = 0.63;
  /// Rolling resistance: the torque opposing rolling is this times the normal force (m).
  double ball_rolling_resistance_m = 0.0185;
  double ball_spinning_resistance_m = 0.01;

  template <class V>
  void visit(V& v) {
    v("foot_friction", foot_friction, {0.0, 3.0});
    v("body_friction", body_friction, {0.0, 3.0});
    v("ball_friction", ball_friction, {0.0, 3.0});
    v("ball_restitution", ball_restitution, {0.0, 1.0});
    v("ball_rolling_resistance_m", ball_rolling_resistance_m, {0.0, 0.2});
    v("ball_spinning_resistance_m", ball_spinning_resistance_m, {0.0, 0.2});
  }
};

/// FIFA size 5 ball.
struct BallParams {
  double radius_m = 0.1125;
  double mass_kg = 0.43;
  double robot_restitution = 0.85;    ///< ball on a robot's hard shell: the FIFA steel-plate rebound
  double robot_friction = 0.5;
  double drag_coefficient = 0.25;    ///< quadratic air drag, typical of a football at these speeds
  double air_density_kgpm3 = 1.2;
  template <class V>
  void visit(V& v) {
    v("radius_m", radius_m, {0.05, 0.2});
    v("mass_kg", mass_kg, {0.41, 0.45});
    v("robot_restitution", robot_restitution, {0.0, 1.0});
    v("robot_friction", robot_friction, {0.0, 3.0});
    v("drag_coefficient", drag_coefficient, {0.0, 1.0});
    v("air_density_kgpm3", air_density_kgpm3, {0.0, 2.0});
  }
};

struct GoalParams {
  double post_restitution = 0.5;   ///< aluminium posts deflect the ball
  double post_friction = 0.3;
  double net_restitution = 0.05;   ///< the net swallows the ball's energy
  double net_friction = 1.0;
  template <class V>
  void visit(V& v) {
    v("post_restitution", post_restitution, {0.0, 1.0});
    v("post_friction", post_friction, {0.0, 3.0});
    v("net_restitution", net_restitution, {0.0, 1.0});
    v("net_friction", net_friction, {0.0, 3.0});
  }
};

/// Contacts between robots (feet, legs, arms, trunks: aluminium frames and plastic covers).
struct RobotContactParams {
  double friction = 0.5;  ///< a middle value for plastic and aluminium on each other, not measured
  template <class V>
  void visit(V& v) {
    v("friction", friction, {0.0, 3.0});
  }
};

struct WorldSpec {
  robots::FieldSpec field;
  PhysicsParams physics;
  TurfParams turf;
  BallParams ball;
  GoalParams goals;
  RobotContactParams robot_contact;

  template <class V>
  void visit(V& v) {
    v("field", field);
    v("physics", physics);
    v("turf", turf);
    v("ball", ball);
    v("goals", goals);
    v("robot_contact", robot_contact);
  }
};

}  // namespace world
