"""How much faster than the expert could any planner be? Walks on each suite with and without its obstacles.

    PYTHONPATH=build/python /usr/bin/python3 examples/time_headroom.py [--suites train,unseen,stress]
        [--policy sac-demo] [--threads 1]

Each scenario runs once (seed 1) as it is and again with its obstacles removed ("free": the same
start, heading and goal). In free space the fastest of rrt-lmpc, lmpc and the policy sets the
reference for that scenario. The tables give, over each method's successful episodes, its steps
over that reference: the share of its time that the obstacles (and its own way of walking) add.
What the expert spends above 1.0 is the most a faster planner could gain on it with this LMPC
and walker. Last, the policy walks the suites again with two of its commands changed
before they reach the LMPC: d_c set to 3 m, and |phi_c| < 0.05 rad set to 0 (no turn), to show
what its free-space speed rests on (docs/training.md, "How much faster than its teacher").
"""
import argparse
import statistics

import numpy as np

import carrot


def episodes(planner, suite, policy, threads):
    result = carrot.run(planner, suite=suite, trials=1, seed=1, policy=policy, threads=threads)
    return {e["scenario"]: e for e in result["episodes"]}


def without_obstacles(suite):
    """The same scenarios (start, heading, goal) with every obstacle removed."""
    return [dict(s, obstacles=[]) for s in suite]


def walk_changed(policy, suite, set_distance, drop_small_turns):
    """Steps of each scenario (None where it failed) with the policy's commands changed."""
    env = carrot.NavigationEnv(suite=suite, walker="lip", seed=1)
    steps = {}
    for index, scenario in enumerate(suite):
        obs, _ = env.reset(seed=1, options={"scenario": index})
        while True:
            action = np.asarray(policy.act(obs), dtype=float)
            if set_distance:
                action[0] = 3.0
            if drop_small_turns and abs(action[1]) < 0.05:
                action[1] = 0.0
            obs, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                episode = info["episode"]
                steps[scenario["name"]] = episode["steps"] if episode["outcome"] == "success" else None
                break
    return steps


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suites", default="train,unseen,stress")
    parser.add_argument("--policy", default="sac-demo", help="committed policy name or policy file")
    parser.add_argument("--threads", type=int, default=0, help="worker threads of each run (0: all cores)")
    args = parser.parse_args()
    policy = carrot.load_policy(args.policy)
    methods = ("rrt-lmpc", "lmpc", "policy")
    print("| suite | method | free: success | free: steps / fastest free | with obstacles: success | "
          "with obstacles: steps / fastest free, mean (median) |")
    print("|---|---|---|---|---|---|")
    for name in args.suites.split(","):
        real = carrot.load_suite(name)
        free = without_obstacles(real)
        runs = {}
        for method in methods:
            file = policy.path if method == "policy" else None
            runs[method] = (episodes(method, free, file, args.threads), episodes(method, real, file, args.threads))
        ok = lambda e: e["outcome"] == "success"
        fastest = {s["name"]: min(runs[m][0][s["name"]]["steps"] for m in methods if ok(runs[m][0][s["name"]]))
                   for s in real}
        for method in methods:
            free_runs, real_runs = runs[method]
            free_ratio = [e["steps"] / fastest[k] for k, e in free_runs.items() if ok(e)]
            real_ratio = [e["steps"] / fastest[k] for k, e in real_runs.items() if ok(e)]
            print(f"| {name} | {method} | {len(free_ratio)}/{len(real)} | {statistics.mean(free_ratio):.3f} | "
                  f"{len(real_ratio)}/{len(real)} | {statistics.mean(real_ratio):.3f} "
                  f"({statistics.median(real_ratio):.3f}) |", flush=True)
    print()
    print("| suite | obstacles | policy as trained: mean steps | d_c = 3 | small turns dropped | both | pairs |")
    print("|---|---|---|---|---|---|---|")
    for name in args.suites.split(","):
        real = carrot.load_suite(name)
        for label, suite in (("none", without_obstacles(real)), ("as drawn", real)):
            variants = [walk_changed(policy, suite, d, t) for d, t in ((False, False), (True, False), (False, True), (True, True))]
            pairs = [k for k in variants[0] if all(v[k] is not None for v in variants)]
            means = [statistics.mean(v[k] for k in pairs) for v in variants]
            print(f"| {name} | {label} | {means[0]:.2f} | {means[1]:.2f} | {means[2]:.2f} | {means[3]:.2f} | "
                  f"{len(pairs)}/{len(real)} |", flush=True)


if __name__ == "__main__":
    main()
