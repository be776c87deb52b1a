# One robot walks for 10 minutes under random omnidirectional commands over the full range
# ([-1, 1] on each axis), a new one every 2 s; result.json counts its falls. The seed
# (--seed N) picks the commands and the sensor noise. script.random.range scales each axis's
# range (forward, left, turn), e.g. --set teams[0].players[0].script.random.range=[1,1,0]
# for no turning.
name: walk_random
duration_s: 600
measure_from_s: 0
seed: 1
ball:
  position: {x_m: 6.0, y_m: 4.0}
teams:
  - number: 1
    colour: blue
    players:
      - number: 1
        controller: motion
        pose: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}
        script:
          random: {enabled: true, start_s: 1.0, period_s: 2.0}
  - number: 2
    colour: red
    players: []
