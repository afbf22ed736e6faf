"""How much faster than the expert can a subgoal planner walk with the whole map? A rollout over the expert.

    PYTHONPATH=build/python /usr/bin/python3 examples/rollout_headroom.py [--suites train,unseen]
        [--seeds 1] [--processes 2] [--free] [--distances 3,2.5,2] [--turns 0,0.1,0.2,0.4] [--json OUT.json]
        [--against-free FREE.json] [--base-gain 1]

The rollout planner knows everything the expert knows (the whole map) and more: it tries each
candidate subgoal in the exact simulator. At every step it walks each candidate for one step,
lets the expert (rrt-lmpc, view global) walk the rest of the episode from there, and keeps the
candidate whose episode reaches the goal soonest (ties: the higher discounted return at gamma
0.99, then the expert's own command). The candidates are the expert's own command and the polar
actions d_c in {3.0, 2.5, 2.0} m by phi_c in the expert's phi_c plus {0, +-0.1, +-0.2, +-0.4} rad
(--distances, --turns: phi_c is clipped to the action bounds). With --base-gain K the base
planner (the first candidate, the centre of the grid and the walk after the step) is the expert
with its phi_c multiplied by K; the expert row stays the expert.
Since the expert's command is always a candidate and the env is deterministic, the rollout
walks each episode at least as fast as the expert (one-step policy improvement); how much faster
is a lower bound on what any subgoal planner could gain on the expert here, with full
information. The env has no state copy, so each candidate replays the episode's prefix from its
reset (the expert planning beside it, so its path is the one it would hold).

With --free every scenario is walked with its obstacles removed (the same start, heading and
goal), which tests how close the expert's free walk is to the fastest this LMPC and walker allow.

With --against-free (the --json of a --free run), a second table gives each method's time over
the rollout's free walk of the same scenario: if no planner can walk a scenario faster than the
fastest walk without its obstacles, its mean bounds the issue's time ratio of any planner.

Tables per suite: success and mean time of the expert, the goal-direct lmpc and the rollout, and
the issue's time ratios (method time / rollout time over the pairs both solved). Deterministic:
the same seeds give the same tables on every machine.
"""
import argparse
import json
import os
import multiprocessing
import statistics
import sys

import numpy as np

import carrot

GAMMA = 0.99
PHI_MAX = np.pi / 4


def based(command, gain):
    """The base planner's action: the expert's command, its phi_c times `gain` (--base-gain)."""
    return command if gain == 1.0 else np.array([command.action[0], gain * command.action[1]])


def candidates(expert_command, distances, turns, gain):
    """The base planner's action first, then the polar grid around its direction."""
    first = based(expert_command, gain)
    phi = gain * expert_command.action[1]
    grid = [np.array([d, float(np.clip(phi + t, -PHI_MAX, PHI_MAX))]) for d in distances for t in turns]
    return [first] + grid


def finish(env, expert, prefix, first, gain):
    """Replays `prefix` from the env's reset, walks `first`, then the base planner to the end.

    Returns (time_s or None when not a success, discounted return, steps, whether the episode
    ended with `first`)."""
    episode_return, discount = 0.0, 1.0
    info, terminated, truncated = None, False, False
    for action in prefix + [first]:
        expert.plan(env)  # the expert's path is kept as if it were walking
        _, reward, terminated, truncated, info = env.step(action)
        episode_return += discount * reward
        discount *= GAMMA
        if terminated or truncated:
            break
    ended = terminated or truncated
    while not (terminated or truncated):
        _, reward, terminated, truncated, info = env.step(based(expert.plan(env), gain))
        episode_return += discount * reward
        discount *= GAMMA
    episode = info["episode"]
    time_s = episode["time_s"] if episode["outcome"] == "success" else None
    return time_s, episode_return, episode["steps"], ended


def walk(planner_name, suite, index, seed, gain=1.0):
    """One episode of a planner (with gain < 1, the expert's phi_c scaled); its time, None if it failed."""
    env = carrot.NavigationEnv(suite=suite, walker="lip", seed=seed)
    planner = carrot.make_planner(planner_name)
    env.reset(seed=seed, options={"scenario": index})
    while True:
        _, _, terminated, truncated, info = env.step(based(planner.plan(env), gain))
        if terminated or truncated:
            episode = info["episode"]
            return episode["time_s"] if episode["outcome"] == "success" else None


def rollout(suite, index, seed, distances, turns, gain):
    """One episode of the rollout planner. Returns its time (None if it failed) and steps."""
    env = carrot.NavigationEnv(suite=suite, walker="lip", seed=seed)
    expert = carrot.make_planner("rrt-lmpc")
    prefix = []
    while True:
        # The state at this step: replay the prefix with the expert beside it.
        env.reset(seed=seed, options={"scenario": index})
        for action in prefix:
            expert.plan(env)
            env.step(action)
        options = candidates(expert.plan(env), distances, turns, gain)
        best, best_key, best_walk = None, None, None
        for order, action in enumerate(options):
            env.reset(seed=seed, options={"scenario": index})
            walked = finish(env, expert, prefix, action, gain)
            time_s, episode_return = walked[0], walked[1]
            key = (time_s is None, time_s if time_s is not None else 0.0, -episode_return, order)
            if best_key is None or key < best_key:
                best, best_key, best_walk = action, key, walked
        prefix.append(best)
        time_s, _, steps, ended = best_walk
        if ended:  # the chosen step ended the episode (the env is deterministic: no need to walk it again)
            return time_s, steps


def job(args):
    suite_name, index, seed, free, distances, turns, gain = args
    suite = carrot.load_suite(suite_name)
    if free:
        suite = [dict(s, obstacles=[]) for s in suite]
    expert = walk("rrt-lmpc", suite, index, seed)
    lmpc = walk("lmpc", suite, index, seed)
    base = expert if gain == 1.0 else walk("rrt-lmpc", suite, index, seed, gain)
    time_s, steps = rollout(suite, index, seed, distances, turns, gain)
    return {"suite": suite_name, "scenario": suite[index]["name"], "seed": seed, "base_gain": gain,
            "rrt-lmpc": expert, "lmpc": lmpc, "base": base, "rollout": time_s, "rollout_steps": steps}


def ratio(rows, method):
    pairs = [r for r in rows if r[method] is not None and r["rollout"] is not None]
    if not pairs:
        return float("nan"), 0
    return statistics.mean(r[method] / r["rollout"] for r in pairs), len(pairs)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suites", default="train,unseen", help="suite names or scenario files, comma-separated")
    parser.add_argument("--seeds", default="1", help="comma-separated episode seeds (one trial each)")
    parser.add_argument("--processes", type=int, default=2)
    parser.add_argument("--free", action="store_true", help="remove every obstacle from the scenarios")
    parser.add_argument("--distances", default="3,2.5,2", help="candidate d_c, m")
    parser.add_argument("--turns", default="0,0.1,0.2,0.4",
                        help="candidate phi_c offsets from the expert's, rad (each is tried with both signs)")
    parser.add_argument("--base-gain", type=float, default=1.0,
                        help="the rollout's base planner: the expert with its phi_c times this (1: the expert)")
    parser.add_argument("--json", help="write every episode's times here")
    parser.add_argument("--rows", metavar="ROWS.json", help="print the tables of an earlier --json instead of walking")
    parser.add_argument("--against-free", metavar="FREE.json",
                        help="the --json of a --free run of the same suites and seeds: adds the free-walk bound table")
    args = parser.parse_args()
    free_rows = load_rows(args.against_free) if args.against_free else None
    if args.rows:
        rows = load_rows(args.rows)
    else:
        rows = walk_all(args)
    print(summary_table(rows))
    if free_rows is not None:
        print()
        print(free_bound_table(rows, free_rows))


def walk_all(args):
    try:
        seeds = [int(s) for s in args.seeds.split(",")]
        distances = [float(d) for d in args.distances.split(",")]
        turns = sorted({float(t) * sign for t in args.turns.split(",") for sign in (1, -1)}, key=lambda t: (abs(t), t))
        if not 0.0 < args.base_gain <= 1.0:
            raise ValueError(f"--base-gain {args.base_gain}: must lie in (0, 1]")
        if any(not 0.0 <= d <= 3.0 for d in distances):
            raise ValueError(f"--distances {args.distances}: d_c must lie in [0, 3] m")
        sizes = {name: len(carrot.load_suite(name)) for name in args.suites.split(",")}
    except (ValueError, OSError) as error:
        raise SystemExit(f"rollout_headroom.py: {error}")
    jobs = [(name, i, seed, args.free, distances, turns, args.base_gain) for name in args.suites.split(",") for seed in seeds
            for i in range(sizes[name])]
    rows = []
    with multiprocessing.Pool(args.processes) as pool:
        for row in pool.imap(job, jobs, chunksize=1):
            rows.append(row)
            if len(rows) % 10 == 0 or len(rows) == len(jobs):
                print(f"{len(rows)}/{len(jobs)} episodes", file=sys.stderr, flush=True)
    if args.json:
        temporary = args.json + ".tmp"
        with open(temporary, "w") as out:
            json.dump(rows, out, indent=1)
        os.replace(temporary, args.json)
    return rows


def summary_table(rows):
    lines = ["| suite | episodes | success rrt-lmpc / lmpc / rollout | mean time s, rrt-lmpc / rollout (pairs) | "
             "T_rrt-lmpc / T_rollout | T_lmpc / T_rollout | episodes the rollout is faster | "
             "T_base / T_rollout (base gain) |",
             "|---|---|---|---|---|---|---|---|"]
    for name in dict.fromkeys(r["suite"] for r in rows):
        part = [r for r in rows if r["suite"] == name]
        ok = lambda m: sum(r[m] is not None for r in part)
        both = [r for r in part if r["rrt-lmpc"] is not None and r["rollout"] is not None]
        expert_ratio, _ = ratio(part, "rrt-lmpc")
        lmpc_ratio, lmpc_pairs = ratio(part, "lmpc")
        faster = sum(r["rollout"] < r["rrt-lmpc"] - 1e-9 for r in both)
        gains = {r.get("base_gain", 1.0) for r in part}
        if all("base" in r for r in part) and len(gains) == 1:
            base_ratio, _ = ratio(part, "base")
            base = f"{base_ratio:.3f} ({gains.pop():g})"
        else:
            base = "-"
        lines.append(f"| {name} | {len(part)} | {ok('rrt-lmpc')} / {ok('lmpc')} / {ok('rollout')} | "
                     f"{statistics.mean(r['rrt-lmpc'] for r in both):.2f} / "
                     f"{statistics.mean(r['rollout'] for r in both):.2f} ({len(both)}) | {expert_ratio:.3f} | "
                     f"{lmpc_ratio:.3f} ({lmpc_pairs} pairs) | {faster} | {base} |")
    return "\n".join(lines)


def load_rows(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as error:
        raise SystemExit(f"rollout_headroom.py: {path}: {error}")


def free_bound_table(rows, free_rows):
    """Each method's time over the rollout's free walk of the same scenario and seed.

    If no planner walks a scenario faster than the fastest walk without its obstacles, the mean of
    T_method / T_free bounds the issue's ratio T_method / T_planner of every planner from above."""
    free = {(r["scenario"], r["seed"]): r["rollout"] for r in free_rows if r["rollout"] is not None}
    lines = ["| suite | method | episodes | T / T_free rollout, mean (median): the bound on T_method / T_planner |",
             "|---|---|---|---|"]
    for name in dict.fromkeys(r["suite"] for r in rows):
        part = [r for r in rows if r["suite"] == name]
        for method in ("rrt-lmpc", "lmpc", "rollout"):
            values = [r[method] / free[(r["scenario"], r["seed"])] for r in part
                      if r[method] is not None and (r["scenario"], r["seed"]) in free]
            if not values:
                raise SystemExit(f"rollout_headroom.py: {name}: no episode of {method} has a free walk in the --against-free file")
            lines.append(f"| {name} | {method} | {len(values)} | {statistics.mean(values):.3f} "
                         f"({statistics.median(values):.3f}) |")
    return "\n".join(lines)


if __name__ == "__main__":
    main()
