"""Steps/s of carrot's env from Python against the same loop run inside C++, side by side.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_env_bench.py [--steps N] [--envs N] [--json]

Both loops step the same env with the same actions from the same seed (same episodes, same
resets), so the difference is the cost of crossing into Python: building the observation
arrays and the info dicts. Each pair runs twice and the faster of each is kept.
"""
import argparse
import json
import time

import numpy as np

import carrot


def single(steps, suite, seed):
    actions = np.random.default_rng(seed).uniform([0.0, -0.785], [3.0, 0.785], size=(steps, 2))
    env = carrot.NavigationEnv(suite=suite, seed=seed)
    best_cpp, best_python = float("inf"), float("inf")
    for _ in range(2):
        env.reset(seed=seed)
        best_cpp = min(best_cpp, env._env.step_loop(actions))
        env.reset(seed=seed)
        start = time.perf_counter()
        for action in actions:
            _, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                env.reset()
        best_python = min(best_python, time.perf_counter() - start)
    return steps / best_cpp, steps / best_python


def vector(steps, envs, suite, seed, threads):
    actions = np.random.default_rng(seed).uniform([0.0, -0.785], [3.0, 0.785], size=(steps, envs, 2))
    env = carrot.VectorEnv(envs, suite=suite, seed=seed, threads=threads)
    best_cpp, best_python = float("inf"), float("inf")
    for _ in range(2):
        env.reset(seed=seed)
        best_cpp = min(best_cpp, env._env.step_loop(actions))
        env.reset(seed=seed)
        start = time.perf_counter()
        for batch in actions:
            env.step(batch)
        best_python = min(best_python, time.perf_counter() - start)
    return steps * envs / best_cpp, steps * envs / best_python


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000, help="env steps of the single-env loops")
    parser.add_argument("--vector-steps", type=int, default=400, help="batched steps of the VectorEnv loops")
    parser.add_argument("--envs", type=int, default=8, help="envs of the VectorEnv")
    parser.add_argument("--threads", type=int, default=0, help="VectorEnv threads (0: one per core)")
    parser.add_argument("--suite", default="unseen")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args()
    cpp, python = single(args.steps, args.suite, args.seed)
    vcpp, vpython = vector(args.vector_steps, args.envs, args.suite, args.seed, args.threads)
    result = {
        "env_steps_per_s": {"cpp": cpp, "python": python, "ratio": python / cpp},
        "vector_env_steps_per_s": {"envs": args.envs, "cpp": vcpp, "python": vpython, "ratio": vpython / vcpp},
        "steps": args.steps, "vector_steps": args.vector_steps, "suite": args.suite,
    }
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(f"one env      C++ {cpp:8.0f} steps/s   Python {python:8.0f} steps/s   {100 * python / cpp:5.1f} %")
        print(f"VectorEnv({args.envs}) C++ {vcpp:8.0f} steps/s   Python {vpython:8.0f} steps/s   {100 * vpython / vcpp:5.1f} %")


if __name__ == "__main__":
    main()
