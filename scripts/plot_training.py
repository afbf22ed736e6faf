#!/usr/bin/env python3
"""Training curves of carrot runs: episode reward and success rate against episodes.

usage: python3 scripts/plot_training.py RUN_DIR [RUN_DIR ...] --out curves.png
Each RUN_DIR holds the episodes.jsonl that `carrot train` writes; the label is the run's algo.
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(run):
    path = os.path.join(run, "episodes.jsonl")
    if not os.path.isfile(path):
        sys.exit(f"plot_training: {path}: no such file")
    rows = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                rows.append(json.loads(line))
            except json.JSONDecodeError:
                sys.exit(f"plot_training: {path}:{number}: not a JSON line")
    label = os.path.basename(os.path.normpath(run))
    config = os.path.join(run, "config.json")
    if os.path.isfile(config):
        with open(config) as f:
            label = json.load(f).get("algo", label)
    return label, rows


def moving_mean(values, window):
    out, total = [], 0.0
    for i, v in enumerate(values):
        total += v
        if i >= window:
            total -= values[i - window]
        out.append(total / min(i + 1, window))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--out", required=True)
    parser.add_argument("--window", type=int, default=100, help="moving-average window, episodes")
    args = parser.parse_args()

    fig, (ax_reward, ax_success) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True)
    for run in args.runs:
        label, rows = load(run)
        episodes = [r["episode"] for r in rows]
        rewards = [r["reward"] for r in rows]
        success = [1.0 if r["outcome"] == "success" else 0.0 for r in rows]
        line, = ax_reward.plot(episodes, moving_mean(rewards, args.window), label=label)
        ax_reward.plot(episodes, rewards, color=line.get_color(), alpha=0.12, linewidth=0.5)
        ax_success.plot(episodes, [100 * s for s in moving_mean(success, args.window)], label=label,
                        color=line.get_color())
    ax_reward.set_ylabel("accumulated reward per episode")
    ax_reward.set_title(f"training curves (lines: mean over {args.window} episodes)")
    ax_reward.legend()
    ax_reward.grid(alpha=0.3)
    ax_success.set_ylabel(f"success rate over {args.window} episodes (%)")
    ax_success.set_xlabel("episode")
    ax_success.set_ylim(-2, 102)
    ax_success.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"plot_training: wrote {args.out}")


if __name__ == "__main__":
    main()
