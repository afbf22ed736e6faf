"""Run a policy over a suite with some of its scalar inputs held fixed (an input ablation).

    PYTHONPATH=build/python /usr/bin/python3 examples/ablate_inputs.py --policy FILE_OR_NAME
        [--suite stress] [--hold stall_steps,d_g_retreat,steps] [--value 0]

Each scenario runs once (seed 1, the deterministic action), first as the env observes it, then
with the named scalars (carrot.SCALAR_NAMES) replaced by --value before the policy sees them.
The walker, the LMPC and the reward always see the true state. If success stays the same with
an input held, the policy's success does not rest on that input (docs/training.md, "A memory of
progress").
"""
import argparse

import numpy as np

import carrot


def run(env, policy, scenario, held, value):
    obs, _ = env.reset(seed=1, options={"scenario": scenario})
    while True:
        seen = {"grid": obs["grid"], "scalars": obs["scalars"].copy()}
        seen["scalars"][held] = value
        obs, _, terminated, truncated, info = env.step(np.asarray(policy.act(seen)))
        if terminated or truncated:
            return info["episode"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--policy", default="sac-demo", help="committed policy name or policy file")
    parser.add_argument("--suite", default="stress")
    parser.add_argument("--hold", default="stall_steps,d_g_retreat,steps", help="comma-separated scalar names")
    parser.add_argument("--value", type=float, default=0.0, help="the value the held scalars take")
    args = parser.parse_args()
    names = list(carrot.SCALAR_NAMES)
    held_names = [n for n in args.hold.split(",") if n]
    unknown = [n for n in held_names if n not in names]
    if unknown:
        parser.error(f"--hold: unknown scalar {', '.join(unknown)} (known: {', '.join(names)})")
    held = [names.index(n) for n in held_names]
    policy = carrot.load_policy(args.policy)
    env = carrot.NavigationEnv(suite=args.suite, seed=1)
    for label, indices in (("as observed", []), (f"holding {','.join(held_names)} at {args.value:g}", held)):
        episodes = {name: run(env, policy, name, indices, args.value) for name in env.scenario_names}
        solved = [e for e in episodes.values() if e["outcome"] == "success"]
        failed = [name for name, e in episodes.items() if e["outcome"] != "success"]
        steps = np.mean([e["steps"] for e in solved]) if solved else float("nan")
        print(f"{args.suite}, {label}: {len(solved)}/{len(episodes)} successes, {steps:.1f} mean steps of the "
              f"successes, failed: {', '.join(failed) or 'none'}")


if __name__ == "__main__":
    main()
