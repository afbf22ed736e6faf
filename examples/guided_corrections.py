"""What a guided policy changes about its guide: its corrections, step by step, and what they cost in time.

    PYTHONPATH=build/python /usr/bin/python3 examples/guided_corrections.py POLICY [POLICY ...]
        [--suites train,unseen] [--seed 1]

Each guided (observation version 4) policy walks every scenario of each suite once (the env
reset with --seed) in an env that runs its guide, and so does the guide alone (the zero
correction, d_c = 1.5 m and phi_c = 0, walks the guide's action unchanged). Per suite and policy,
over the policy's steps: the guide's subgoal distance and |direction| and those of the walked
subgoal, the mean change of each, the share of steps where the walked d_c is shorter than the
guide's by more than 0.1 m, and the share where |phi_c| is larger than the guide's by more than
0.05 rad; the least-squares line of the walked phi_c on the guide's; then the policy's time over
the guide's over the scenarios both solved, as trained and walked twice more with its corrections
changed before they reach the env: its mean phi_c correction over the suite subtracted from every
step ("offset removed"), and its phi_c correction set to 0 (only d_c corrected). The
maneuverability bound lowers the LMPC's speed bound with the turning rate, so a larger turn or a
nearer subgoal is where a correction can cost time (docs/training.md, "Every baseline with the
guide").
"""
import argparse
import statistics

import numpy as np

import carrot

D_GUIDE, PHI_GUIDE = carrot.SCALAR_NAMES.index("d_c_guide"), carrot.SCALAR_NAMES.index("phi_c_guide")
ZERO_CORRECTION = np.array([1.5, 0.0])
D_MAX, PHI_MAX = 3.0, np.pi / 4


def walked(guide, action, share):
    """The subgoal an env with a guide walks for a correction (docs/python.md, "Guided policies")."""
    return (float(np.clip(guide[0] + share * (action[0] - 1.5), 0.0, D_MAX)),
            float(np.clip(guide[1] + share * action[1], -PHI_MAX, PHI_MAX)))


def walk(env, index, seed, act):
    """One episode; returns (time_s or None when not a success, [(guide d, guide phi, walked d, walked phi)])."""
    obs, _ = env.reset(seed=seed, options={"scenario": index})
    steps = []
    while True:
        action = np.asarray(act(obs), dtype=float)
        steps.append((obs["scalars"][D_GUIDE], obs["scalars"][PHI_GUIDE], action))
        obs, _, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            episode = info["episode"]
            return (episode["time_s"] if episode["outcome"] == "success" else None), steps


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("policies", nargs="+", help="guided policy files or committed names")
    parser.add_argument("--suites", default="train,unseen")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    try:
        policies = [carrot.load_policy(p) for p in args.policies]
        suites = {name: carrot.load_suite(name) for name in args.suites.split(",")}
    except (ValueError, OSError) as error:
        raise SystemExit(f"guided_corrections.py: {error}")
    for path, policy in zip(args.policies, policies):
        if not policy.guided:
            raise SystemExit(f"guided_corrections.py: {path}: not a guided policy (observation version 4)")
    print("| policy | suite | steps | guide d_c / walked d_c (m) | guide abs phi_c / walked abs phi_c (rad) | "
          "mean walked - guide d_c (m) | mean walked - guide phi_c (rad) | d_c shorter by > 0.1 m | "
          "abs phi_c larger by > 0.05 rad | walked phi_c = a guide phi_c + b | T / T_guide as trained (pairs) | "
          "offset removed | phi_c correction 0 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for path, policy in zip(args.policies, policies):
        share = policy.guide_correction
        for name, suite in suites.items():
            env = carrot.NavigationEnv(suite=suite, walker="lip", seed=args.seed, guide_view=policy.guide_view,
                                       guide_correction=share)
            walks = [walk(env, index, args.seed, policy.act) for index in range(len(suite))]
            rows = [(d, p) + walked((d, p), a, share) for _, steps in walks for d, p, a in steps]
            offset = float(np.mean([a[1] for _, steps in walks for _, _, a in steps]))
            unbiased = lambda obs: np.asarray(policy.act(obs), dtype=float) - np.array([0.0, offset])
            straight = lambda obs: np.array([policy.act(obs)[0], 0.0])
            guide = [walk(env, index, args.seed, lambda obs: ZERO_CORRECTION)[0] for index in range(len(suite))]
            times = {"as trained": [time_s for time_s, _ in walks]}
            for label, act in (("offset removed", unbiased), ("straight", straight)):
                times[label] = [walk(env, index, args.seed, act)[0] for index in range(len(suite))]
            ratio = {}
            for label, values in times.items():
                pairs = [t / g for t, g in zip(values, guide) if t is not None and g is not None]
                ratio[label] = f"{statistics.mean(pairs):.3f} ({len(pairs)})" if pairs else "- (0)"
            gd, gp, wd, wp = (np.array(c) for c in zip(*rows))
            slope, intercept = np.polyfit(gp, wp, 1)
            print(f"| {path} | {name} | {len(rows)} | {gd.mean():.2f} / {wd.mean():.2f} | "
                  f"{np.abs(gp).mean():.3f} / {np.abs(wp).mean():.3f} | {(wd - gd).mean():+.3f} | "
                  f"{(wp - gp).mean():+.3f} | {100 * np.mean(wd < gd - 0.1):.1f} % | "
                  f"{100 * np.mean(np.abs(wp) > np.abs(gp) + 0.05):.1f} % | {slope:.2f} x {intercept:+.3f} | "
                  f"{ratio['as trained']} | {ratio['offset removed']} | {ratio['straight']} |", flush=True)


if __name__ == "__main__":
    main()
