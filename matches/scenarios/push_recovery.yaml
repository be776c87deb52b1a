# Push recovery (technical challenge A): the robot walks on the spot with its Capture Step
# balance layer; a pendulum on a 1.75 m rope hits it at CoM height, three pushes in a row from
# the front and from the back, with 3 kg and with 5 kg, at growing retractions (0.3 to 1.2 m).
# A robot that falls is stood up and restarted before the next push, so every push meets a robot
# walking on the spot. push_recovery_open_loop.yaml is the same with the balance layer off.
name: push_recovery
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
        pose: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}
        script:
          steps:
            - {at_s: 1.0, walk: true, velocity: [0.0, 0.0, 0.0]}
  - number: 2
    colour: red
    players: []
