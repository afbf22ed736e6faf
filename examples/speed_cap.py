"""How much of the policy's slower walk is its lower speed bound? Reads an evaluation's trial-0 traces.

    python3 examples/speed_cap.py EVALUATION_DIR [--method sac-demo] [--reference rrt-lmpc]
        [--suites train,unseen,stress]

The LMPC's maneuverability bound caps the forward velocity of a step at
0.8 - (3.6 / pi) |omega| m/s (SPEC 5), so every turn lowers the speed a step may walk. For the
scenarios both methods solved in trial 0 (`carrot evaluate --out DIR` keeps those traces in
DIR/traces/METHOD/SUITE/), this prints, per method, the mean of that bound over all steps (from
each step's turn_rate), the mean forward CoM velocity at the step starts (along the heading),
the mean |omega|, and how much of the gap in forward velocity the gap in the bound accounts for. It is an
accounting, not an intervention: a step below its bound is slow for another reason (a near
subgoal, the sway, an obstacle constraint).
"""
import argparse
import glob
import json
import math
import os
import statistics

ALPHA_OVER_PI = 3.6 / math.pi
V_MAX = 0.8


def successes(folder, method, suite):
    """Trial-0 traces of `method` on `suite` that succeeded, by scenario name."""
    found = {}
    for path in glob.glob(os.path.join(folder, "traces", method, suite, "*-trial0.json")):
        with open(path) as f:
            trace = json.load(f)
        if trace["outcome"] == "success":
            found[trace["scenario"]] = trace
    return found


def bound_and_speed(traces):
    """Mean speed bound, forward velocity and |omega| over every step after the first."""
    bounds, speeds, turns = [], [], []
    for trace in traces:
        for step in trace["steps_detail"][1:]:
            heading, velocity = step["heading"], step["velocity"]
            bounds.append(V_MAX - ALPHA_OVER_PI * abs(step["turn_rate"]))
            turns.append(abs(step["turn_rate"]))
            speeds.append(velocity[0] * math.cos(heading) + velocity[1] * math.sin(heading))
    return statistics.mean(bounds), statistics.mean(speeds), statistics.mean(turns), len(bounds)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", help="an evaluation folder (carrot evaluate --out)")
    parser.add_argument("--method", default="sac-demo")
    parser.add_argument("--reference", default="rrt-lmpc")
    parser.add_argument("--suites", default="train,unseen,stress")
    args = parser.parse_args()
    if not os.path.isdir(os.path.join(args.folder, "traces")):
        parser.error(f"{args.folder}: no traces/ folder (not an evaluation folder written by carrot evaluate --out)")
    print("| suite | scenarios | method | mean abs omega, rad/s | mean speed bound, m/s | mean forward velocity, m/s | below the bound, m/s |")
    print("|---|---|---|---|---|---|---|")
    shares = []
    for suite in args.suites.split(","):
        mine, theirs = successes(args.folder, args.method, suite), successes(args.folder, args.reference, suite)
        common = sorted(set(mine) & set(theirs))
        if not common:
            parser.error(f"{args.folder}: no scenario of suite '{suite}' that both {args.method} and {args.reference} solved in trial 0")
        rows = {}
        for name, traces in ((args.method, mine), (args.reference, theirs)):
            bound, speed, turn, steps = bound_and_speed([traces[s] for s in common])
            rows[name] = (bound, speed)
            print(f"| {suite} | {len(common)} | {name} ({steps} steps) | {turn:.3f} | {bound:.3f} | {speed:.3f} | {bound - speed:.3f} |")
        bound_gap = rows[args.reference][0] - rows[args.method][0]
        speed_gap = rows[args.reference][1] - rows[args.method][1]
        shares.append((suite, speed_gap, bound_gap))
    print()
    for suite, speed_gap, bound_gap in shares:
        share = f"{100 * bound_gap / speed_gap:.0f} %" if speed_gap > 0 else "-"
        print(f"- {suite}: {args.reference} walks {speed_gap:.3f} m/s faster; its higher bound accounts for {bound_gap:.3f} m/s ({share}).")


if __name__ == "__main__":
    main()
