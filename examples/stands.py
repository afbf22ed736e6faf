"""How do a method's failures end? Reads an evaluation's trial-0 traces.

    python3 examples/stands.py EVALUATION_DIR --methods cql[,sac,...] [--suites train,unseen,stress,walls]
        [--window 50] [--moved 0.05] [--near 0.32]

For each method and suite, the trial-0 episodes that did not succeed (`carrot evaluate --out DIR`
keeps their traces in DIR/traces/METHOD/SUITE/), and how many of them end standing: the CoM
moved at most `--moved` m from its final position over the last `--window` steps, and the
obstacle distance d_o at the last step's start is at most `--near` m (the footstep
controller's CBF holds the CoM 0.30 m from an obstacle). Each failure is listed with its outcome,
steps, the largest distance moved over the window and the last d_o.
"""
import argparse
import glob
import json
import math
import os
import sys


def failures(folder, method, suite, window):
    """(scenario, outcome, steps, moved, last d_o) of every failed trial-0 trace, by scenario."""
    found = []
    for path in sorted(glob.glob(os.path.join(folder, "traces", method, suite, "*-trial0.json"))):
        with open(path) as f:
            trace = json.load(f)
        if trace["outcome"] == "success":
            continue
        steps = trace["steps_detail"]
        end = steps[-1]["com"]
        moved = max(math.dist(step["com"], end) for step in steps[-window:])
        found.append((trace["scenario"], trace["outcome"], len(steps), moved, steps[-1]["d_o"]))
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("folder")
    parser.add_argument("--methods", required=True)
    parser.add_argument("--suites", default="train,unseen,stress,walls")
    parser.add_argument("--window", type=int, default=50, help="steps at the end of an episode")
    parser.add_argument("--moved", type=float, default=0.05, help="a stand's largest movement over the window, m")
    parser.add_argument("--near", type=float, default=0.32, help="a stand's largest last obstacle distance, m")
    args = parser.parse_args()
    if not os.path.isdir(os.path.join(args.folder, "traces")):
        sys.exit(f"stands.py: {args.folder}: no traces/ folder (run carrot evaluate with --out)")
    print("| method | suite | trial-0 failures | of them standing | failures: scenario (outcome, steps, moved m, last d_o m) |")
    print("|---|---|---|---|---|")
    for method in args.methods.split(","):
        if not os.path.isdir(os.path.join(args.folder, "traces", method)):
            sys.exit(f"stands.py: {args.folder}: no traces of method {method}")
        for suite in args.suites.split(","):
            found = failures(args.folder, method, suite, args.window)
            standing = sum(1 for f in found if f[3] <= args.moved and f[4] <= args.near)
            listed = ", ".join(f"{s} ({o}, {n}, {m:.3f}, {d:.3f})" for s, o, n, m, d in found) or "-"
            print(f"| {method} | {suite} | {len(found)} | {standing} | {listed} |")


if __name__ == "__main__":
    main()
