# A refereed 1 vs 1 game (2 x 10 min, HL AdultSize rules) between two force-field strikers with
# oracle perception: the contested-ball play of matches/2v2_oracle.yaml (both robots at the ball,
# kicks against each other) at about twice its speed, for tuning how robots fight for the ball
# and how often they fall doing it.
name: 1v1_oracle
duration_s: 7200   # a cap; the game ends when the referee says FINISHED
seed: 1
referee:
  enabled: true
ball:
  position: {x_m: 0.0, y_m: 0.0}
teams:
  - number: 1
    colour: blue
    players:
      - {number: 1, controller: soccer, perception: oracle, behaviour: force_field, pose: {x_m: -1.0, y_m: 4.5, yaw_rad: -1.5707963}}
  - number: 2
    colour: red
    players:
      - {number: 1, controller: soccer, perception: oracle, behaviour: force_field, pose: {x_m: 1.0, y_m: -4.5, yaw_rad: 1.5707963}}
