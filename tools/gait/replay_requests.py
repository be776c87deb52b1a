#!/usr/bin/env python3
"""Writes a scenario that plays a game robot's motion requests to a lone robot.

Reads the telemetry.csv of a soccer player (`build/bin/match MATCH --set telemetry.enabled=true
--set telemetry.robot=N`) and takes the gait commands and in-walk kick requests of a time window,
e.g. the seconds before a fall. The scenario starts the robot walking with the window's first
command, then replays the window's requests at the times they were made (commands every
`--every` ticks, kicks when the behaviour raised the request). Playing it asks whether the
requests alone make the gait fall, without the other robots, the ball or the referee:

  tools/gait/replay_requests.py OUT/telemetry.csv --until 351.5 --window 8 > /tmp/replay.yaml
  build/bin/match /tmp/replay.yaml --set telemetry.enabled=true
"""
import argparse
import csv
import sys

LEAD_S = 2.0  # walking with the first command before the window starts
TAIL_S = 2.0  # observed after the window's last request


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("telemetry", help="telemetry.csv of a soccer player")
    ap.add_argument("--until", type=float, required=True, help="end of the window (game time, s)")
    ap.add_argument("--window", type=float, default=8.0, help="length of the window (s)")
    ap.add_argument("--every", type=int, default=2, help="take a command every this many ticks")
    args = ap.parse_args()

    try:
        with open(args.telemetry, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"{args.telemetry}: {e.strerror}")
    needed = ("t_s", "command_x", "command_y", "command_turn", "walk", "kick_request", "kick_direction_rad",
              "kick_strength", "kick_ball_x_m", "kick_ball_y_m")
    if not rows:
        sys.exit(f"{args.telemetry}: no rows")
    missing = [k for k in needed if k not in rows[0]]
    if missing:
        sys.exit(f"{args.telemetry}: no column {', '.join(missing)} (telemetry of a soccer player is needed)")

    start = args.until - args.window
    window = [r for r in rows if start <= float(r["t_s"]) <= args.until]
    if not window:
        sys.exit(f"{args.telemetry}: no rows between {start:.2f} and {args.until:.2f} s")
    t0 = float(window[0]["t_s"])

    def command(r):
        return [max(-1.0, min(1.0, round(float(r[k]), 4))) for k in ("command_x", "command_y", "command_turn")]

    def walk(r):
        return "true" if float(r["walk"]) > 0.5 else "false"

    steps = [f"            - {{at_s: 0.5, walk: {walk(window[0])}, velocity: {command(window[0])}}}"]
    previous = None
    kick_sequence = float(window[0]["kick_request"])
    for i, r in enumerate(window):
        at = LEAD_S + float(r["t_s"]) - t0
        kick = float(r["kick_request"]) != kick_sequence
        kick_sequence = float(r["kick_request"])
        if kick:
            steps.append(
                f"            - {{at_s: {at:.3f}, walk: {walk(r)}, velocity: {command(r)}, kick: true, "
                f"kick_direction_rad: {float(r['kick_direction_rad']):.4f}, kick_strength: {float(r['kick_strength']):.4f}, "
                f"kick_ball_m: [{float(r['kick_ball_x_m']):.4f}, {float(r['kick_ball_y_m']):.4f}]}}")
            previous = (walk(r), command(r))
        elif i % args.every == 0 and (walk(r), command(r)) != previous:
            steps.append(f"            - {{at_s: {at:.3f}, walk: {walk(r)}, velocity: {command(r)}}}")
            previous = (walk(r), command(r))

    duration = LEAD_S + float(window[-1]["t_s"]) - t0 + TAIL_S
    print(f"# requests of {args.telemetry}, {start:.2f}-{args.until:.2f} s, played to a lone robot")
    print("name: replay_requests")
    print(f"duration_s: {duration:.2f}")
    print("seed: 1")
    print("ball:\n  position: {x_m: 4.0, y_m: 4.0}")
    print("teams:\n  - number: 1\n    colour: blue\n    players:\n      - number: 1\n        controller: motion")
    print("        pose: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}\n        script:\n          steps:")
    print("\n".join(steps))
    print("  - number: 2\n    colour: red\n    players: []")


if __name__ == "__main__":
    main()
