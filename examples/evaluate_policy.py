"""Evaluate a committed policy from Python and plot one episode (docs/python.md, "Examples").

    PYTHONPATH=build/python /usr/bin/python3 examples/evaluate_policy.py [--policy sac-demo]
        [--suite unseen] [--scenario unseen-02] [--out episode.png]

Prints the policy's success over the suite (one pass, from Python), then draws the chosen
scenario's episode: the top-down map from env.render() and the commanded d_c and phi_c per step.
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import carrot  # noqa: E402


def episode(env, policy, scenario):
    obs, _ = env.reset(options={"scenario": scenario})
    actions = []
    while True:
        action = policy.act(obs)
        actions.append(action)
        obs, _, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            return np.array(actions), info


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--policy", default="sac-demo", help="committed policy name or policy file")
    parser.add_argument("--suite", default="unseen")
    parser.add_argument("--scenario", default=None, help="scenario to plot (default: the suite's first)")
    parser.add_argument("--out", default="episode.png")
    args = parser.parse_args()
    policy = carrot.load_policy(args.policy)
    env = carrot.NavigationEnv(suite=args.suite, seed=1)
    outcomes = [episode(env, policy, name)[1]["outcome"] for name in env.scenario_names]
    print(f"{args.policy} on {args.suite}: {outcomes.count('success')}/{len(outcomes)} successes "
          f"({', '.join(f'{o} {outcomes.count(o)}' for o in sorted(set(outcomes)) if o != 'success') or 'no failures'})")

    scenario = args.scenario or env.scenario_names[0]
    actions, info = episode(env, policy, scenario)
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(6, 8), gridspec_kw={"height_ratios": [3, 1]})
    top.imshow(env.render())
    top.set_title(f"{scenario}: {info['outcome']} after {info['step']} steps, reward {info['episode']['reward']:.1f}")
    top.axis("off")
    steps = np.arange(1, len(actions) + 1)
    bottom.plot(steps, actions[:, 0], label="d_c (m)")
    bottom.plot(steps, actions[:, 1], label="phi_c (rad)")
    bottom.set_xlabel("walking step")
    bottom.legend()
    figure.tight_layout()
    figure.savefig(args.out, dpi=100)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
