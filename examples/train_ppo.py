"""A short PPO training loop in PyTorch on carrot.VectorEnv (docs/python.md, "Examples").

    PYTHONPATH=build/python /usr/bin/python3 examples/train_ppo.py [--steps 20000] [--envs 8]

The network reads the normalised scalars and the occupancy grid pooled to 16 x 16; PPO's
clipped objective with GAE. It is a starting point to change, not carrot's trainer (carrot
train --algo ppo is the paper's baseline). It prints one line per update and the wall time.
"""
import argparse
import time

import numpy as np
import torch
from torch import nn

import carrot

LOW = torch.tensor(carrot.action_space().low, dtype=torch.float32)
HIGH = torch.tensor(carrot.action_space().high, dtype=torch.float32)


class ActorCritic(nn.Module):
    def __init__(self, scalars):
        super().__init__()
        self.grid = nn.Sequential(nn.AvgPool2d(4), nn.Flatten(), nn.Linear(256, 64), nn.Tanh())
        self.body = nn.Sequential(nn.Linear(64 + scalars, 128), nn.Tanh(), nn.Linear(128, 128), nn.Tanh())
        self.mean = nn.Linear(128, 2)
        self.log_std = nn.Parameter(torch.full((2,), -0.5))
        self.value = nn.Linear(128, 1)

    def forward(self, grid, scalars):
        h = self.body(torch.cat([self.grid(grid), scalars], 1))
        return self.mean(h), self.log_std.expand(len(h), 2), self.value(h).squeeze(1)


def tensors(obs):
    grid = torch.from_numpy(obs["grid"]).float().unsqueeze(1)
    scalars = torch.from_numpy(carrot.normalise_scalars(obs["scalars"]))
    return grid, scalars


def to_action(u):
    """Actions in [-1, 1]^2 (clipped) to (d_c, phi_c)."""
    return LOW + (u.clamp(-1, 1) + 1) * 0.5 * (HIGH - LOW)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000, help="env steps in all")
    parser.add_argument("--envs", type=int, default=8)
    parser.add_argument("--rollout", type=int, default=128, help="steps per env per update")
    parser.add_argument("--suite", default="train")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    torch.manual_seed(args.seed)
    torch.set_num_threads(1)
    envs = carrot.VectorEnv(args.envs, suite=args.suite, seed=args.seed)
    net = ActorCritic(len(carrot.SCALAR_NAMES))
    optimiser = torch.optim.Adam(net.parameters(), lr=3e-4)
    gamma, lam, clip = 0.99, 0.95, 0.2
    obs, _ = envs.reset(seed=args.seed)
    start, steps, returns, running = time.perf_counter(), 0, [], np.zeros(args.envs)
    successes = []
    while steps < args.steps:
        batch = {k: [] for k in ("grid", "scalars", "u", "logp", "value", "reward", "done")}
        for _ in range(args.rollout):
            grid, scalars = tensors(obs)
            with torch.no_grad():
                mean, log_std, value = net(grid, scalars)
                dist = torch.distributions.Normal(mean, log_std.exp())
                u = dist.sample()
            obs, reward, terminated, truncated, infos = envs.step(to_action(u).numpy())
            done = terminated | truncated
            running += reward
            for i in np.flatnonzero(done):
                returns.append(running[i])
                successes.append(infos["final_info"][i]["outcome"] == "success")
                running[i] = 0.0
            for k, v in (("grid", grid), ("scalars", scalars), ("u", u), ("logp", dist.log_prob(u).sum(1)),
                         ("value", value), ("reward", torch.tensor(reward, dtype=torch.float32)),
                         ("done", torch.tensor(terminated, dtype=torch.float32))):
                batch[k].append(v)
            steps += args.envs
        # GAE over the rollout (time-outs bootstrap from the next state's value, as an approximation).
        with torch.no_grad():
            _, _, last_value = net(*tensors(obs))
        values = torch.stack(batch["value"] + [last_value])
        advantages = torch.zeros(args.rollout, args.envs)
        gae = torch.zeros(args.envs)
        for t in reversed(range(args.rollout)):
            not_done = 1.0 - batch["done"][t]
            delta = batch["reward"][t] + gamma * values[t + 1] * not_done - values[t]
            gae = delta + gamma * lam * not_done * gae
            advantages[t] = gae
        targets = (advantages + values[:-1]).flatten()
        flat = {k: torch.cat(batch[k]) for k in ("grid", "scalars", "u", "logp")}
        adv = advantages.flatten()
        adv = (adv - adv.mean()) / (adv.std() + 1e-8)
        for _ in range(4):
            for index in torch.randperm(len(adv)).split(256):
                mean, log_std, value = net(flat["grid"][index], flat["scalars"][index])
                logp = torch.distributions.Normal(mean, log_std.exp()).log_prob(flat["u"][index]).sum(1)
                ratio = (logp - flat["logp"][index]).exp()
                policy_loss = -torch.min(ratio * adv[index], ratio.clamp(1 - clip, 1 + clip) * adv[index]).mean()
                loss = policy_loss + 0.5 * (value - targets[index]).pow(2).mean()
                optimiser.zero_grad()
                loss.backward()
                optimiser.step()
        recent = returns[-50:]
        rate = 100 * np.mean(successes[-50:]) if successes else 0.0
        print(f"steps {steps:6d}  episodes {len(returns):4d}  mean return (last 50) "
              f"{np.mean(recent) if recent else float('nan'):7.2f}  success {rate:5.1f} %  "
              f"{steps / (time.perf_counter() - start):6.0f} env steps/s", flush=True)
    print(f"done: {steps} env steps in {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main()
