"""Compare `carrot run --json` outputs with a reference run, pair by pair.

    python3 examples/compare_runs.py REFERENCE.json RUN.json [RUN.json ...] [--name-from-file]

Every file is the JSON object `carrot run --json` prints (or the runs/METHOD-SUITE.json files of
an evaluation folder). Runs are matched to the reference by (scenario, trial), so they must walk
the same suite with the same --trials and --seed. For each run this prints its success rate, its
time ratio T_run / T_reference (the mean over the pairs both solved, the definition of
`carrot evaluate`'s time-ratio column, so a ratio below 1 means the run arrives sooner), mean
steps, path over straight line, mean |d omega| between steps, mean discounted return and
collisions.
"""
import argparse
import json
import os
import statistics


def load(path):
    with open(path) as f:
        run = json.load(f)
    if "episodes" not in run:
        raise SystemExit(f"{path}: no 'episodes' (not a carrot run JSON)")
    return run, {(e["scenario"], e["trial"]): e for e in run["episodes"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("reference")
    parser.add_argument("runs", nargs="+")
    args = parser.parse_args()
    _, reference = load(args.reference)
    print(f"Reference: {os.path.basename(args.reference)}.")
    print()
    print("| run | success % | time ratio (pairs) | mean steps | path / straight line | mean abs d omega, rad/s | discounted return | collisions |")
    print("|---|---|---|---|---|---|---|---|")
    for path in args.runs:
        run, episodes = load(path)
        missing = sorted(set(episodes) - set(reference))
        if missing:
            raise SystemExit(f"{path}: episode {missing[0]} is not in {args.reference} (another suite, trials or seed?)")
        solved = [k for k, e in episodes.items() if e["outcome"] == "success"]
        ratios = [episodes[k]["time_s"] / reference[k]["time_s"] for k in solved if reference[k]["outcome"] == "success"]
        ratio = f"{statistics.mean(ratios):.3f} ({len(ratios)})" if ratios else "- (0)"
        diagnostics = run["diagnostics"]
        print(f"| {os.path.basename(path)} | {100 * len(solved) / len(episodes):.1f} | {ratio} | {run['mean_steps']:.1f} | "
              f"{diagnostics['path_ratio']:.3f} | {diagnostics['turn_rate_change_mean']:.3f} | "
              f"{diagnostics['discounted_return']:.2f} | {run['collisions']} |")


if __name__ == "__main__":
    main()
