"""The expert with its turn command scaled: how much of a policy's gain on it one fixed gain gives.

    PYTHONPATH=build/python /usr/bin/python3 examples/turn_gain.py [--suites train,unseen,stress]
        [--views global,memory] [--gains 1,0.75,0.5] [--seed 1]

Each scenario is walked once (the env reset with --seed) by the RRT-LMPC expert with each view,
its subgoal direction phi_c multiplied by each gain before it reaches the LMPC (its distance d_c
unchanged). View global is the expert of SPEC 9 (`carrot.make_planner("rrt-lmpc")`); local,
memory and seen are the guides of guided policies (an env with that `guide_view`, walked with
the zero correction and the gain applied to the guide's phi_c). The table gives, per suite, view
and gain, the successes and the time over the same view at gain 1 over the scenarios both
solved. The maneuverability bound lowers the LMPC's speed bound by (alpha / pi) |omega|, so a
smaller turn is faster where the path allows it (docs/training.md, "What a planner with the
whole map can gain").
"""
import argparse
import statistics

import numpy as np

import carrot

PHI_GUIDE = carrot.SCALAR_NAMES.index("phi_c_guide")


def walk_global(suite, index, seed, gain):
    env = carrot.NavigationEnv(suite=suite, walker="lip", seed=seed)
    expert = carrot.make_planner("rrt-lmpc")
    env.reset(seed=seed, options={"scenario": index})
    while True:
        command = expert.plan(env)
        action = command if gain == 1.0 else np.array([command.action[0], gain * command.action[1]])
        _, _, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            return env.episode_result()


def walk_guide(env, index, seed, gain):
    """The env's guide alone, its phi_c scaled: the correction (1.5 m, (gain - 1) phi_guide)."""
    obs, _ = env.reset(seed=seed, options={"scenario": index})
    while True:
        action = np.array([1.5, (gain - 1.0) * obs["scalars"][PHI_GUIDE]])
        obs, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            return env.episode_result()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--suites", default="train,unseen,stress")
    parser.add_argument("--views", default="global,memory", help="global, local, memory or seen, comma-separated")
    parser.add_argument("--gains", default="1,0.75,0.5", help="factors on the expert's phi_c, comma-separated")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    try:
        gains = [float(g) for g in args.gains.split(",")]
        suites = {name: carrot.load_suite(name) for name in args.suites.split(",")}
        views = args.views.split(",")
        for view in views:
            if view != "global" and view not in ("local", "memory", "seen"):
                raise ValueError(f"--views: unknown view '{view}' (global, local, memory or seen)")
    except (ValueError, OSError) as error:
        raise SystemExit(f"turn_gain.py: {error}")
    if 1.0 not in gains:
        gains = [1.0] + gains
    print("| suite | view | gain on phi_c | successes | T / T_gain 1 (pairs) | path / straight line, mean | "
          "mean abs d omega (rad/s) |")
    print("|---|---|---|---|---|---|---|")
    for name, suite in suites.items():
        for view in views:
            env = None if view == "global" else carrot.NavigationEnv(suite=suite, walker="lip", seed=args.seed,
                                                                      guide_view=view)
            episodes = {}
            for gain in gains:
                if env is None:
                    episodes[gain] = [walk_global(suite, i, args.seed, gain) for i in range(len(suite))]
                else:
                    episodes[gain] = [walk_guide(env, i, args.seed, gain) for i in range(len(suite))]
            ok = lambda e: e["outcome"] == "success"
            for gain in gains:
                pairs = [e["time_s"] / b["time_s"] for e, b in zip(episodes[gain], episodes[1.0]) if ok(e) and ok(b)]
                solved = [e for e in episodes[gain] if ok(e)]
                path = statistics.mean(e["path_length_m"] / e["straight_line_m"] for e in solved) if solved else float("nan")
                changes = sum(e["steering_changes"] for e in solved)
                steering = sum(e["turn_rate_change_sum"] for e in solved) / changes if changes else float("nan")
                ratio = f"{statistics.mean(pairs):.3f} ({len(pairs)})" if pairs else "- (0)"
                print(f"| {name} | {view} | {gain:g} | {len(solved)}/{len(suite)} | {ratio} | {path:.3f} | "
                      f"{steering:.3f} |", flush=True)


if __name__ == "__main__":
    main()
