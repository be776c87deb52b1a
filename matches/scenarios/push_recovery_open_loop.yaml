# Push recovery (technical challenge A) with the Capture Step balance layer off, for the
# comparison with push_recovery.yaml: the same robot, pendulum and push series (3 and 5 kg, front
# and back, 0.3 to 1.2 m retraction) on the open-loop gait.
name: push_recovery_open_loop
duration_s: 3600   # a cap; the scenario ends after the last push
seed: 1
ball:
  position: {x_m: 5.0, y_m: 4.0}
push_recovery:
  enabled: true
  robot: 0
  rope_length_m: 1.75
  pushes:
    - {mass_kg: 3.0, retraction_m: 0.3, direction: front}
    - {mass_kg: 3.0, retraction_m: 0.3, direction: front}
    - {mass_kg: 3.0, retraction_m: 0.3, direction: front}
    - {mass_kg: 3.0, retraction_m: 0.3, direction: back}
    - {mass_kg: 3.0, retraction_m: 0.3, direction: back}
    - {mass_kg: 3.0, retraction_m: 0.3, direction: back}
    - {mass_kg: 3.0, retraction_m: 0.6, direction: front}
    - {mass_kg: 3.0, retraction_m: 0.6, direction: front}
    - {mass_kg: 3.0, retraction_m: 0.6, direction: front}
    - {mass_kg: 3.0, retraction_m: 0.6, direction: back}
    - {mass_kg: 3.0, retraction_m: 0.6, direction: back}
    - {mass_kg: 3.0, retraction_m: 0.6, direction: back}
    - {mass_kg: 3.0, retraction_m: 0.9, direction: front}
    - {mass_kg: 3.0, retraction_m: 0.9, direction: front}
    - {mass_kg: 3.0, retraction_m: 0.9, direction: front}
    - {mass_kg: 3.0, retraction_m: 0.9, direction: back}
    - {mass_kg: 3.0, retraction_m: 0.9, direction: back}
    - {mass_kg: 3.0, retraction_m: 0.9, direction: back}
    - {mass_kg: 3.0, retraction_m: 1.2, direction: front}
    - {mass_kg: 3.0, retraction_m: 1.2, direction: front}
    - {mass_kg: 3.0, retraction_m: 1.2, direction: front}
    - {mass_kg: 3.0, retraction_m: 1.2, direction: back}
    - {mass_kg: 3.0, retraction_m: 1.2, direction: back}
    - {mass_kg: 3.0, retraction_m: 1.2, direction: back}
    - {mass_kg: 5.0, retraction_m: 0.3, direction: front}
    - {mass_kg: 5.0, retraction_m: 0.3, direction: front}
    - {mass_kg: 5.0, retraction_m: 0.3, direction: front}
    - {mass_kg: 5.0, retraction_m: 0.3, direction: back}
    - {mass_kg: 5.0, retraction_m: 0.3, direction: back}
    - {mass_kg: 5.0, retraction_m: 0.3, direction: back}
    - {mass_kg: 5.0, retraction_m: 0.6, direction: front}
    - {mass_kg: 5.0, retraction_m: 0.6, direction: front}
    - {mass_kg: 5.0, retraction_m: 0.6, direction: front}
    - {mass_kg: 5.0, retraction_m: 0.6, direction: back}
    - {mass_kg: 5.0, retraction_m: 0.6, direction: back}
    - {mass_kg: 5.0, retraction_m: 0.6, direction: back}
    - {mass_kg: 5.0, retraction_m: 0.9, direction: front}
    - {mass_kg: 5.0, retraction_m: 0.9, direction: front}
    - {mass_kg: 5.0, retraction_m: 0.9, direction: front}
    - {mass_kg: 5.0, retraction_m: 0.9, direction: back}
    - {mass_kg: 5.0, retraction_m: 0.9, direction: back}
    - {mass_kg: 5.0, retraction_m: 0.9, direction: back}
    - {mass_kg: 5.0, retraction_m: 1.2, direction: front}
    - {mass_kg: 5.0, retraction_m: 1.2, direction: front}
    - {mass_kg: 5.0, retraction_m: 1.2, direction: front}
    - {mass_kg: 5.0, retraction_m: 1.2, direction: back}
    - {mass_kg: 5.0, retraction_m: 1.2, direction: back}
    - {mass_kg: 5.0, retraction_m: 1.2, direction: back}
teams:
  - number: 1
    colour: blue
    players:
      - number: 1
        controller: motion
        motion:
          capture_step: {enabled: false}
        pose: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}
        script:
          steps:
            - {at_s: 1.0, walk: true, velocity: [0.0, 0.0, 0.0]}
  - number: 2
    colour: red
    players: []
