#!/usr/bin/python3
"""The ball presets of `midair balls` placed on the accuracy atlas (docs/atlas.md): p = k V0^2
at a typical speed of play, and each approximation's worst error on L, x_a, H, T, t_a, theta_d
against the exact solution at 20, 45 and 70 degrees (`midair compare`, `midair solve`; argument vectors, no shell).

Usage: /usr/bin/python3 scripts/atlas_balls.py build/midair > table.md
"""
import json
import subprocess
import sys

# typical speeds of play, m/s: rounded orders of magnitude for a launch (a hit, throw, kick,
# serve or shot), to place each ball on the map, not measurements
SPEEDS = {"baseball-mlb": 45, "softball": 30, "cricket": 35, "tennis-itf": 50, "table-tennis": 15, "shuttlecock-bwf": 60,
          "golf": 70, "soccer": 30, "basketball": 8, "volleyball": 20, "handball": 25, "rugby": 25, "american-football": 25,
          "shot-put": 14, "hammer": 29, "cannonball-12lb": 150}
# the six characteristics both approximations have (chudinov2014 gives no asymptote x_as)
KEYS = ["range", "apex_x", "max_height", "flight_time", "ascent_time", "impact_angle"]


def run(midair, *args):
    p = subprocess.run([midair, *args, "--format", "json"], capture_output=True, text=True, check=True)
    return json.loads(p.stdout)


def worst(midair, model, v0, angle, k):
    a = run(midair, "solve", "--v0", str(v0), "--angle", str(angle), "--k", repr(k), "--model", model)
    e = run(midair, "solve", "--v0", str(v0), "--angle", str(angle), "--k", repr(k), "--model", "exact")
    return max(abs(a[q] - e[q]) / abs(e[q]) for q in KEYS)


def main():
    midair = sys.argv[1]
    balls = {b["name"]: b for b in run(midair, "balls")["balls"]}
    print("| ball | V0, m/s | p = kV0² | analytic, worst of 6 at 20° / 45° / 70° | chudinov2014, worst of 6 at 20° / 45° / 70° |")
    print("|---|---:|---:|---|---|")
    for name, v0 in SPEEDS.items():
        k = balls[name]["k"]
        cells = []
        for model in ("analytic", "chudinov2014"):
            cells.append(" / ".join(f"{100 * worst(midair, model, v0, a, k):.2f} %" for a in (20, 45, 70)))
        print(f"| {name} | {v0} | {k * v0 * v0:.3g} | {cells[0]} | {cells[1]} |")


if __name__ == "__main__":
    main()
